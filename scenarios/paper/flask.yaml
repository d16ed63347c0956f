# Paper Fig. 9: a flask modelled as a cone; spherical and palm-supported pinch (paper Table 2), 9 trials of each
# (3 of them samples the planner rejected), with the arm.
name: paper_flask
object: ../../objects/examples/cone.yaml
mode: arm
grasps: 9
grasps_per_type: true
seed: 1
# Regression checks (graspsim run): spherical grasps are found; on the 20-degree cone at mu 0.5 none holds.
expect: {found: [spherical], min_j: 0.3, held: {spherical: false}}
