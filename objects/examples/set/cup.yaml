# a cup: an open shell, 8.4 cm across at the rim, 9.5 cm tall (the paper's cup, Fig. 8). Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: cup
mesh: {path: cup.obj, pose: {rpy: [0.449328681524, -0.196273223042, -0.044080988339]}}
mass: 0.2
friction: 0.5
