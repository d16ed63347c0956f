# Paper Fig. 9: a flask modelled as a cone; spherical and palm-supported pinch (paper Table 2), 9 trials of each
# (3 of them samples the planner rejected), with the arm.
name: paper_flask
object: ../../objects/examples/cone.yaml
mode: arm
grasps: 9
grasps_per_type: true
seed: 1
