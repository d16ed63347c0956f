# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the bottle, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_bottle
object: ../../objects/examples/set/bottle.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run). min_j: of the pinches the planner accepts first (J >= 0.1, within the fingertips'
# reach below the shoulder), the best with this seed has J 0.22; later samples reach 9.
expect: {found: [pinch], min_j: 0.2}
