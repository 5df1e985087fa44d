; Fox & Long's match: mending needs light, which holds only while the match burns, so a plan must
; overlap light-match and mend. Sequential plans (proxnav's planner) cannot.
(define (domain match)
  (:requirements :strips :durative-actions)
  (:predicates (light) (have-match) (mended) (handfree))
  (:durative-action light-match
    :parameters ()
    :duration (= ?duration 5)
    :condition (at start (have-match))
    :effect (and (at start (not (have-match))) (at start (light)) (at end (not (light)))))
  (:durative-action mend
    :parameters ()
    :duration (= ?duration 3)
    :condition (and (over all (light)) (at start (handfree)))
    :effect (at end (mended))))
