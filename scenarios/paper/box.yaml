# Paper Fig. 7: a box, pinch and thumb-supported pinch, with the arm.
name: paper_box
object: ../../objects/examples/box.yaml
mode: arm
grasps: 12
seed: 1
types: [pinch, thumb_supported_pinch]
