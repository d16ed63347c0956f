name: b
primitive: {type: box, half_extents: [0.03, 0.02]}
