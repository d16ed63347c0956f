# Paper Fig. 9: a flask modelled as a cone; spherical and palm-supported pinch (paper Table 2), with the arm.
name: paper_flask
object: ../../objects/examples/cone.yaml
mode: arm
grasps: 12
seed: 1
