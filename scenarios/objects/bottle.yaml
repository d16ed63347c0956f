# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the bottle, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_bottle
object: ../../objects/examples/set/bottle.yaml
mode: arm
grasps: 3
seed: 1
expect: {found: [pinch], min_j: 2.0}   # regression checks (graspsim run)
