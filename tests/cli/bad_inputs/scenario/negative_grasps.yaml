name: s
object: ../../../../objects/examples/box.yaml
mode: floating_hand
grasps: -3
