name: s
object: ../../../../objects/examples/box.yaml
mode: floating_hand
test: {hold: -1}
