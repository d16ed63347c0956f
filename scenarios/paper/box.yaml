# Paper Fig. 7: a box, pinch and thumb-supported pinch, with the arm; 9 trials of each type (3 of them samples
# the planner rejected), so that the types can be compared as the paper does.
name: paper_box
object: ../../objects/examples/box.yaml
mode: arm
grasps: 9
grasps_per_type: true
seed: 1
types: [pinch, thumb_supported_pinch]
# Regression checks (graspsim run): both of Fig. 7's types are found.
expect: {found: [pinch, thumb_supported_pinch], min_j: 2.0}
