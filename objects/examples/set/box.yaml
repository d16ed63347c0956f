# a box, 6 x 9 x 13 cm. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: box
mesh: {path: box.obj, pose: {rpy: [0.603463403427, -0.263561566905, -0.609523751134]}}
mass: 0.3
friction: 0.5
