# A cereal-box-like box standing upright. Dimensions in metres; the object origin is the box centre.
name: cereal_box
primitive: {type: box, half_extents: [0.035, 0.08, 0.1]}
mass: 0.4
friction: 0.5
