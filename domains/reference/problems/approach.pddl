; Approach experiment (SPEC §8) in the reference domain: approach the person, then go home.
(define (problem approach)
(:domain social_navigation)
(:objects
  r2d2 - robot
  home person_wp - waypoint
  person1 - agent_id
)
(:init
  (robot_at r2d2 home)
  (connected home person_wp)
  (connected person_wp home)
)
(:goal (and
  (approached person1)
  (robot_at r2d2 home)
))
)
