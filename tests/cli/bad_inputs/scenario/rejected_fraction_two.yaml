name: s
object: ../../../../objects/examples/box.yaml
mode: floating_hand
rejected_fraction: 2
