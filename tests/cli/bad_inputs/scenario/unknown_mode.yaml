name: s
object: ../../../../objects/examples/box.yaml
mode: teleport
