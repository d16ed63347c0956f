name: nothing
mass: 0.3
