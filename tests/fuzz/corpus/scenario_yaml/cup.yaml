# Paper Fig. 8: a cup modelled as a cylinder; all four grasp types (the taxonomy's for a cylinder), 9 trials of
# each (3 of them samples the planner rejected), with the arm.
name: paper_cup
object: ../../objects/examples/can.yaml
mode: arm
grasps: 9
grasps_per_type: true
seed: 1
