# A mesh object: bottle.obj is in millimetres, so scale 0.001 gives metres. The virtual primitive is fitted
# automatically (the best of box, sphere, cylinder and cone); add `virtual_primitive: cylinder` under mesh to force it.
name: bottle
mesh: {path: bottle.obj, scale: 0.001}
density: 600
friction: 0.5
