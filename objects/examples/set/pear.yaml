# a pear, 7 cm across, 8.8 cm tall. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: pear
mesh: {path: pear.obj, pose: {rpy: [0.070066888277, -0.239543072545, -0.121680042603]}}
mass: 0.18
friction: 0.6
