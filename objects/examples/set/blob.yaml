# a lumpy blob, about 8 x 7 x 6 cm. Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: blob
mesh: {path: blob.obj, pose: {rpy: [-0.309661343081, -0.117494683756, -0.140657247396]}}
mass: 0.25
friction: 0.6
