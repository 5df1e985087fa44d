; Typed hierarchy with either: pets and robots.
(define (domain typed)
  (:requirements :typing :negative-preconditions :equality)
  (:types dog cat - animal puppy - dog animal robot - object)
  (:constants rex - puppy)
  (:predicates (fed ?x - (either animal robot)) (charged ?r - robot) (likes ?a ?b - animal))
  (:functions)
  (:action feed
    :parameters (?x - (either dog robot))
    :precondition (not (fed ?x))
    :effect (fed ?x))
  (:action befriend
    :parameters (?a ?b - animal)
    :precondition (and (not (= ?a ?b)) (fed ?a) (fed ?b))
    :effect (likes ?a ?b)))
