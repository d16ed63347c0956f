name: s
object: .
mode: floating_hand
