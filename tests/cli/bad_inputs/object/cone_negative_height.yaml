name: c
primitive: {type: cone, radius: 0.03, height: -0.1}
