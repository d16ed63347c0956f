# Paper Fig. 8: a cup modelled as a cylinder; all four grasp types, with the arm.
name: paper_cup
object: ../../objects/examples/can.yaml
mode: arm
grasps: 12
seed: 1
