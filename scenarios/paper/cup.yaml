# Paper Fig. 8: a cup modelled as a cylinder; all four grasp types (the taxonomy's for a cylinder), 9 trials of
# each (3 of them samples the planner rejected), with the arm.
name: paper_cup
object: ../../objects/examples/can.yaml
mode: arm
grasps: 9
grasps_per_type: true
seed: 1
# Regression checks (graspsim run): every type is found; the spherical and palm-supported grasps hold (Fig. 8).
expect: {found: [pinch, thumb_supported_pinch, spherical, palm_supported_pinch], min_j: 5.0,
         held: {spherical: true, palm_supported_pinch: true}}
