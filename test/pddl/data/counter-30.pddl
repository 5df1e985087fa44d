(define (problem counter-30) (:domain counter)
  (:objects b0 b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 b15 b16 b17 b18 b19 b20 b21 b22 b23 b24 b25 b26 b27 b28 b29 - bit)
  (:init (off b0) (off b1) (off b2) (off b3) (off b4) (off b5) (off b6) (off b7) (off b8) (off b9) (off b10) (off b11) (off b12) (off b13) (off b14) (off b15) (off b16) (off b17) (off b18) (off b19) (off b20) (off b21) (off b22) (off b23) (off b24) (off b25) (off b26) (off b27) (off b28) (off b29))
  (:goal (done)))
