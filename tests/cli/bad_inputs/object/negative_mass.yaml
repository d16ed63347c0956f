name: b
primitive: {type: sphere, radius: 0.04}
mass: -1
