name: s
name: t
primitive: {type: sphere, radius: 0.04}
