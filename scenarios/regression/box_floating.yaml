# Hand only, box, few trials, shortened tests: the floating-base path and both sides of the prediction.
name: regression_box_floating
object: ../../objects/examples/box.yaml
mode: floating_hand
grasps: 3
seed: 2
test: {hold: 0.5, gravity_phase: 0.3}
# Regression checks (graspsim run): pinches are found; at least two of the three trials agree.
expect: {found: [pinch], min_j: 0.5, agreement: 0.6}
