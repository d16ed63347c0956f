# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the vase, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_vase
object: ../../objects/examples/set/vase.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run): palm-supported grasps are found. Spherical grasps from the top would reach the
# belly farther below the lip than the fingertips reach past it (the proximal phalanges would rest on the lip):
# the planner leaves them to the palm-supported pinch, of which one of the two holds.
expect: {found: [palm_supported_pinch], min_j: 3.5}
