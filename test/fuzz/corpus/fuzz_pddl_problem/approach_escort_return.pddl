; The combined mission: approach p1, escort p1 to the kitchen, return home.
(define (problem approach_escort_return)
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
  (:goal (and (approached p1) (escorted_to p1 kitchen) (robot_at r1 home)))
)
