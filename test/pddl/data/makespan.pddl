; One slow action reaches the goal in 100 s, two quick ones in 2.001 s: fewer actions or least
; makespan, depending on the problem's metric.
(define (domain makespan)
  (:requirements :strips :durative-actions)
  (:predicates (a) (b) (g))
  (:durative-action slow :parameters () :duration (= ?duration 100)
    :condition (at start (a)) :effect (at end (g)))
  (:durative-action f1 :parameters () :duration (= ?duration 1)
    :condition (at start (a)) :effect (at end (b)))
  (:durative-action f2 :parameters () :duration (= ?duration 1)
    :condition (at start (b)) :effect (at end (g))))
