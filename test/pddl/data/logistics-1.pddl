; One package from pos1 (city1) to pos2 (city2): optimal 9 steps.
(define (problem logistics-1)
  (:domain logistics)
  (:objects pkg - package t1 t2 - truck plane - airplane
            pos1 pos2 - location apt1 apt2 - airport c1 c2 - city)
  (:init (in-city pos1 c1) (in-city apt1 c1) (in-city pos2 c2) (in-city apt2 c2)
         (at t1 pos1) (at t2 apt2) (at plane apt1) (at pkg pos1))
  (:goal (at pkg pos2)))
