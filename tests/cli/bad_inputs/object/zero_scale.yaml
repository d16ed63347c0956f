name: m
mesh: {path: ../../../../objects/examples/bottle.obj, scale: 0}
