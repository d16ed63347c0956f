name: t
primitive: {type: torus, radius: 0.05}
