; The follow experiment (issue 6): the robot already stands with p1 (approached) in the living
; room and follows p1 until p1 stops. The only plan is (follow r1 p1 living_room).
(define (problem experiment_follow)
  (:domain social_nav)
  (:objects
    r1 - robot
    p1 - person
    living_room - waypoint)
  (:init
    (robot_at r1 living_room)
    (person_at p1 living_room)
    (approached p1))
  (:goal (followed p1))
)
