; All three social actions, then a move back to the start (uppercase on purpose: PDDL is
; case-insensitive).
(define (PROBLEM approach_escort_follow)
(:DOMAIN social_navigation)
(:objects
  R2D2 - robot
  home corridor kitchen - waypoint
  person1 person2 - agent_id
)
(:init
  (robot_at r2d2 home)
  (connected home corridor) (connected corridor home)
  (connected corridor kitchen) (connected kitchen corridor)
)
(:goal (and
  (approached person1)
  (accompanied person1)
  (followed person2)
  (robot_at r2d2 kitchen)
))
)
