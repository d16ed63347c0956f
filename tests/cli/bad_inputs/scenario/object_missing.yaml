name: s
object: no_such_object.yaml
mode: floating_hand
