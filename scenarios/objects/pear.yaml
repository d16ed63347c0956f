# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the pear, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_pear
object: ../../objects/examples/set/pear.yaml
mode: arm
grasps: 3
seed: 1
expect: {found: [spherical], min_j: 4.0}   # regression checks (graspsim run)
