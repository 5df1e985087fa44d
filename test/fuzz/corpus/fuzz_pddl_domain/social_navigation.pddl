; Reference-style domain (SPEC §5): the PlanSys2 + popf domain of the original system, reproduced
; in its shape: typed, durative, fixed durations, empty conditions on the social actions.
(define (domain social_navigation)
(:requirements :strips :typing :adl :fluents :durative-actions)

;; Types ;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;
(:types
  robot
  waypoint
  agent_id
)

;; Predicates ;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;
(:predicates
  (robot_at ?r - robot ?wp - waypoint)
  (connected ?wp1 ?wp2 - waypoint)
  (accompanied ?id - agent_id)
  (followed ?id - agent_id)
  (approached ?id - agent_id)
)

;; Actions ;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;
(:durative-action escort
  :parameters (?r - robot ?id - agent_id)
  :duration ( = ?duration 5)
  :condition (and )
  :effect (and
    (at end (accompanied ?id))
  )
)

(:durative-action approach
  :parameters (?r - robot ?id - agent_id)
  :duration ( = ?duration 5)
  :condition (and )
  :effect (and
    (at end (approached ?id))
  )
)

(:durative-action follow
  :parameters (?r - robot ?id - agent_id)
  :duration ( = ?duration 5)
  :condition (and )
  :effect (and
    (at end (followed ?id))
  )
)

(:durative-action move
  :parameters (?r - robot ?wp1 ?wp2 - waypoint)
  :duration ( = ?duration 5)
  :condition (and
    (at start (connected ?wp1 ?wp2))
    (at start (robot_at ?r ?wp1))
  )
  :effect (and
    (at start (not (robot_at ?r ?wp1)))
    (at end (robot_at ?r ?wp2))
  )
)
)
