; or / exists / forall / imply in preconditions and goals, forall in effects.
(define (domain adl)
  (:requirements :typing :adl)
  (:types light room)
  (:predicates (on ?l - light) (in ?l - light ?r - room) (lit ?r - room) (key) (open))
  (:action switch-on
    :parameters (?l - light)
    :precondition (or (key) (open))
    :effect (on ?l))
  (:action mark-lit
    :parameters (?r - room)
    :precondition (and (exists (?l - light) (and (in ?l ?r) (on ?l)))
                       (imply (open) (key)))
    :effect (lit ?r))
  (:action get-key :parameters () :precondition (and) :effect (key))
  (:action all-off
    :parameters ()
    :precondition (forall (?l - light) (on ?l))
    :effect (forall (?l - light) (not (on ?l)))))
