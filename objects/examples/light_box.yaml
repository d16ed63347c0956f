# A box light enough for the hand to pinch with its safety margin (the cereal box's size, half its mass).
name: light_box
primitive: {type: box, half_extents: [0.035, 0.08, 0.1]}
mass: 0.2
friction: 0.5
