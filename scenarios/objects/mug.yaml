# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the mug, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_mug
object: ../../objects/examples/set/mug.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run): pinches no deeper than the fingertips reach below the rim reach J 1.8.
expect: {found: [pinch], min_j: 1.8}
