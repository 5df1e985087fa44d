; Follow p1.
(define (problem follow)
  (:domain social_nav)
  (:objects
    r1 - robot
    p1 - person
    home hall living_room kitchen - waypoint)
  (:init
    (robot_at r1 home)
    (home r1 home)
    (destination kitchen)
    (connected home hall) (connected hall home)
    (connected hall living_room) (connected living_room hall)
    (connected hall kitchen) (connected kitchen hall)
    (person_at p1 living_room))
  (:goal (followed p1))
)
