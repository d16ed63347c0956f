# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the vase, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_vase
object: ../../objects/examples/set/vase.yaml
mode: arm
grasps: 3
seed: 1
# Regression checks (graspsim run): spherical and palm-supported grasps are found; the palm-supported ones hold
# (with a grip sized to the vase's weight, the spherical grasp's pads land up to 2 cm from plan and it slips).
expect: {found: [spherical, palm_supported_pinch], min_j: 10.0, held: {palm_supported_pinch: true}}
