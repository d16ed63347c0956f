# a cone, 9 cm across at the base, 12 cm tall. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: cone
mesh: {path: cone.obj, pose: {rpy: [-0.125220345876, 0.032180501728, -0.566828994541]}}
mass: 0.2
friction: 0.5
