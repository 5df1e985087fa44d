; Hard and unsolvable for search, easy for the relaxation: 2^n reachable states, and the goal
; needs a bit both on and off. Used to test timeouts.
(define (domain counter)
  (:requirements :strips :typing)
  (:types bit)
  (:predicates (on ?b - bit) (off ?b - bit) (done))
  (:action set :parameters (?b - bit) :precondition (off ?b) :effect (and (on ?b) (not (off ?b))))
  (:action reset :parameters (?b - bit) :precondition (on ?b) :effect (and (off ?b) (not (on ?b))))
  (:action finish :parameters (?b - bit) :precondition (and (on ?b) (off ?b)) :effect (done)))
