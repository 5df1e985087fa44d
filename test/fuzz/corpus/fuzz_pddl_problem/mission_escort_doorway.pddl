; Mission escort_doorway: p1 waits in the living room, already greeted (approached); the robot,
; 1 m behind p1, escorts p1 through the doorway (x = 5) into the kitchen.
; Plan: (escort r1 p1 living_room kitchen).
(define (problem mission_escort_doorway)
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
  (:goal (and (escorted_to p1 kitchen)))
)
