# A tennis-ball-sized sphere.
name: ball
primitive: {type: sphere, radius: 0.033}
mass: 0.058
friction: 0.6
