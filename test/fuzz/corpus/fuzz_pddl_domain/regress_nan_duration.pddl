(define (domain d) (:predicates (p))
(:durative-action a :parameters ()
 :duration (= ?duration nan) :effect (at end (p))))
