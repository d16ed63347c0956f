# a water bottle, 6.4 cm across, 20 cm tall. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: bottle
mesh: {path: bottle.obj, pose: {rpy: [0.320275981612, 0.375487064586, 0.085986429562]}}
mass: 0.35
friction: 0.5
