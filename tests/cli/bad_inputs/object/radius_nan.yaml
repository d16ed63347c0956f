name: s
primitive: {type: sphere, radius: .nan}
