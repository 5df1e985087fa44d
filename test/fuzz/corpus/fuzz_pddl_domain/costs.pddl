; Roads with action costs: the direct road costs 10, the detour via m costs 3 + 3.
(define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (cost10 ?a ?b - place))
  (:functions (total-cost) - number)
  (:action drive
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 3)))
  (:action drive-highway
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (cost10 ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 10))))
