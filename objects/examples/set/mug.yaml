# a mug with a handle (concave), 8 cm across, 9.5 cm tall. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: mug
mesh: {path: mug.obj, pose: {rpy: [-0.671617821815, 0.248252524531, -0.434676755199]}}
mass: 0.3
friction: 0.5
