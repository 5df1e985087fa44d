; Mission combined: approach p1 in the living room, escort p1 to the kitchen, return home.
; Plan: approach, escort living_room -> kitchen, return_home kitchen -> home.
(define (problem mission_combined)
  (:domain social_nav)
  (:objects
    r1 - robot
    p1 - person
    home living_room kitchen - waypoint)
  (:init
    (robot_at r1 living_room)
    (home r1 home)
    (person_at p1 living_room)
    (destination kitchen))
  (:goal (and (approached p1) (escorted_to p1 kitchen) (robot_at r1 home)))
)
