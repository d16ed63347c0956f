# A soup can: a cylinder along z, centred on the origin.
name: can
primitive: {type: cylinder, radius: 0.034, height: 0.102}
mass: 0.35
friction: 0.5
