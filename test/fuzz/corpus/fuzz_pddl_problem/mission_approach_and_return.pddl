; Mission approach_and_return: the robot starts in the living room (waypoint living_room is its
; start pose, next to home), approaches p1 standing there and returns home.
; Plan: (approach r1 p1 living_room) then (return_home r1 living_room home).
(define (problem mission_approach_and_return)
  (:domain social_nav)
  (:objects
    r1 - robot
    p1 - person
    home living_room - waypoint)
  (:init
    (robot_at r1 living_room)
    (home r1 home)
    (person_at p1 living_room))
  (:goal (and (approached p1) (robot_at r1 home)))
)
