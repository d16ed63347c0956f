# Hand only, ball (sphere): spherical grasps, the fingers force-controlled to their targets (fingertips meet the
# sphere at points, where force control delivers its targets).
name: regression_ball_floating
object: ../../objects/examples/ball.yaml
mode: floating_hand
grasps: 2
seed: 4
rejected_fraction: 0.5
test: {hold: 0.5, gravity_phase: 0.3, grip: {force_control: true}}
# Regression checks (graspsim run): the spherical grasp is found, closes and holds; the rejected one drops.
expect: {found: [spherical], min_j: 1.0, held: {spherical: true}, agreement: 1.0}
