; The approach experiment (SPEC §8, issue 6): the robot starts at living_room (bound to its start
; pose, which is also home), approaches p1 there and returns home. The only plan is
; (approach r1 p1 living_room) then (return_home r1 living_room home).
(define (problem experiment_approach)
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
