; Mission replan_blocked: approach p1 and return home. p1 is not in view when the mission starts,
; so the first approach fails ("person lost"); once p1 appears the executor replans from the
; current knowledge base and the same two steps succeed.
(define (problem mission_replan_blocked)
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
