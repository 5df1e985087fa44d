(define (domain d) (:types a - b b - a))
