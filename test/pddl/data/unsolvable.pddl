; Gripper with a ball in a room the robot can never reach.
(define (problem gripper-unsolvable)
  (:domain gripper)
  (:objects a b - room ball1 - ball)
  (:init (at-robby a) (at ball1 a) (free left) (free right))
  (:goal (and (at ball1 b) (at ball1 a) (carry ball1 left))))
