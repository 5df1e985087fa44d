; Mission follow_walker: p1 (already greeted) walks off; the robot follows until p1 stops.
; Plan: (follow r1 p1 living_room).
(define (problem mission_follow_walker)
  (:domain social_nav)
  (:objects
    r1 - robot
    p1 - person
    living_room - waypoint)
  (:init
    (robot_at r1 living_room)
    (person_at p1 living_room)
    (approached p1))
  (:goal (and (followed p1)))
)
