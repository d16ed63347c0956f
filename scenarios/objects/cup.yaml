# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the cup, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_cup
object: ../../objects/examples/set/cup.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run): pinches on the cup's wall are found and hold.
expect: {found: [pinch], min_j: 1.5, held: {pinch: true}}
