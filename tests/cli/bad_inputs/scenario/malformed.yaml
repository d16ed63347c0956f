name: s
object: [unclosed
