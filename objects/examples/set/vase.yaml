# a vase of revolution, 8.4 cm at the belly, 16 cm tall. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: vase
mesh: {path: vase.obj, pose: {rpy: [0.223897080322, -0.373846644339, 0.290755494111]}}
mass: 0.3
friction: 0.5
