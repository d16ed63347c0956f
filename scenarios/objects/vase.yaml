# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the vase, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_vase
object: ../../objects/examples/set/vase.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run): spherical and palm-supported grasps are found and hold.
expect: {found: [spherical, palm_supported_pinch], min_j: 10.0, held: {spherical: true, palm_supported_pinch: true}}
