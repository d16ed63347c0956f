# Hand only, ball (sphere): spherical grasps.
name: regression_ball_floating
object: ../../objects/examples/ball.yaml
mode: floating_hand
grasps: 2
seed: 4
rejected_fraction: 0.5
test: {hold: 0.5, gravity_phase: 0.3}
