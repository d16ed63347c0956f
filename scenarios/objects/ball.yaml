# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the ball, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_ball
object: ../../objects/examples/set/ball.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run): the spherical grasp is found and every force-closure one holds.
expect: {found: [spherical], min_j: 5.0, held: {spherical: true}}
