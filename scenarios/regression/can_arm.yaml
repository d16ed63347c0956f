# Arm and hand, can, few trials: the arm path (joint-space move, Cartesian approach and lift).
name: regression_can_arm
object: ../../objects/examples/can.yaml
mode: arm
grasps: 2
seed: 3
test: {hold: 0.5, gravity_phase: 0.3}
# Regression checks (graspsim run): with the arm, the pinch is found and held; the rejected sample drops.
expect: {found: [pinch], min_j: 1.0, held: {pinch: true}, agreement: 1.0}
