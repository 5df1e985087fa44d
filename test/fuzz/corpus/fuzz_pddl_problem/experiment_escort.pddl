; The escort experiment (issue 6): the robot already stands with p1 (approached) in the living
; room and escorts p1 to the kitchen. The only plan is (escort r1 p1 living_room kitchen).
(define (problem experiment_escort)
  (:domain social_nav)
  (:objects
    r1 - robot
    p1 - person
    living_room kitchen - waypoint)
  (:init
    (robot_at r1 living_room)
    (person_at p1 living_room)
    (approached p1)
    (destination kitchen))
  (:goal (escorted_to p1 kitchen))
)
