; proxnav's social navigation domain: the robot moves between connected waypoints, approaches a
; person it shares a waypoint with, escorts an approached person to a destination, follows an
; approached person, and returns home. Durative (PlanSys2 style); durations in seconds are
; planning estimates, the executor measures the real ones.
(define (domain social_nav)
(:requirements :strips :typing :negative-preconditions :equality :durative-actions)

(:types
  robot person waypoint - object
)

(:predicates
  (robot_at ?r - robot ?wp - waypoint)          ; where the robot is
  (person_at ?p - person ?wp - waypoint)        ; where a person is (as last perceived)
  (connected ?from ?to - waypoint)              ; a navigable link in the waypoint graph
  (home ?r - robot ?wp - waypoint)              ; the robot's home (docking) waypoint
  (destination ?wp - waypoint)                  ; a waypoint people can be escorted to
  (approached ?p - person)                      ; the robot stood in front of ?p
  (accompanied ?p - person)                     ; the robot escorted ?p somewhere
  (escorted_to ?p - person ?wp - waypoint)      ; ... and where
  (followed ?p - person)                        ; the robot followed ?p
)

; Navigate along one link of the waypoint graph.
(:durative-action move
  :parameters (?r - robot ?from ?to - waypoint)
  :duration (= ?duration 10)
  :condition (and
    (at start (robot_at ?r ?from))
    (at start (connected ?from ?to))
    (at start (not (= ?from ?to))))
  :effect (and
    (at start (not (robot_at ?r ?from)))
    (at end (robot_at ?r ?to)))
)

; Approach a person at the robot's waypoint (activity-aware goal selection happens in the skill).
(:durative-action approach
  :parameters (?r - robot ?p - person ?wp - waypoint)
  :duration (= ?duration 5)
  :condition (and
    (at start (robot_at ?r ?wp))
    (at start (person_at ?p ?wp))
    (over all (robot_at ?r ?wp)))
  :effect (and
    (at end (approached ?p)))
)

; Walk beside an approached person to a destination waypoint.
(:durative-action escort
  :parameters (?r - robot ?p - person ?from ?to - waypoint)
  :duration (= ?duration 20)
  :condition (and
    (at start (robot_at ?r ?from))
    (at start (person_at ?p ?from))
    (at start (approached ?p))
    (at start (destination ?to))
    (at start (not (= ?from ?to))))
  :effect (and
    (at start (not (robot_at ?r ?from)))
    (at start (not (person_at ?p ?from)))
    (at end (robot_at ?r ?to))
    (at end (person_at ?p ?to))
    (at end (accompanied ?p))
    (at end (escorted_to ?p ?to)))
)

; Follow an approached person; symbolically the robot ends where it started following.
(:durative-action follow
  :parameters (?r - robot ?p - person ?wp - waypoint)
  :duration (= ?duration 30)
  :condition (and
    (at start (robot_at ?r ?wp))
    (at start (person_at ?p ?wp))
    (at start (approached ?p)))
  :effect (and
    (at end (followed ?p)))
)

; Navigate straight back to the robot's home waypoint (the global planner finds the path).
(:durative-action return_home
  :parameters (?r - robot ?from ?h - waypoint)
  :duration (= ?duration 15)
  :condition (and
    (at start (robot_at ?r ?from))
    (at start (home ?r ?h))
    (at start (not (robot_at ?r ?h))))
  :effect (and
    (at start (not (robot_at ?r ?from)))
    (at end (robot_at ?r ?h)))
)
)
