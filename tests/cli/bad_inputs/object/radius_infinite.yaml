name: s
primitive: {type: sphere, radius: .inf}
