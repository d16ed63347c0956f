# a ball, 7 cm across. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: ball
mesh: {path: ball.obj, pose: {rpy: [0.145954579606, 0.140571296254, 0.443670416576]}}
mass: 0.06
friction: 0.6
