# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the cone, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_cone
object: ../../objects/examples/set/cone.yaml
mode: arm
grasps: 3
seed: 1
expect: {found: [spherical], min_j: 0.3}   # regression checks (graspsim run)
