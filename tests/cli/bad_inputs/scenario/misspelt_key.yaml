name: s
object: ../../../../objects/examples/box.yaml
mode: floating_hand
grasp: 3
