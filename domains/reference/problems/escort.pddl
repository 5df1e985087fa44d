; Escort in the reference domain.
(define (problem escort)
(:domain social_navigation)
(:objects
  r2d2 - robot
  home - waypoint
  person1 - agent_id
)
(:init
  (robot_at r2d2 home)
)
(:goal (and
  (accompanied person1)
))
)
