# an Erlenmeyer flask, 9 cm across at the base, 14 cm tall (the paper's flask, Fig. 9). Written by tools/objectgen/make_objects.py: edit the generator, not this file.
# The mesh is in a scanner's frame (tilted, off-centre); mesh.pose registers it upright, the object
# frame's origin stays off the object's centre.
name: flask
mesh: {path: flask.obj, pose: {rpy: [-0.194875408037, -0.351357867519, 0.047590622325]}}
mass: 0.25
friction: 0.5
