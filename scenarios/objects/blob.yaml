# Our object set (objects/examples/set, tools/objectgen/make_objects.py): the blob, a mesh written tilted and
# off-centre as a scan is, with the arm; the taxonomy's grasp types for its fitted primitive.
name: objects_blob
object: ../../objects/examples/set/blob.yaml
mode: arm
grasps: 3
seed: 1
expect: {found: [spherical], min_j: 1.0}   # regression checks (graspsim run)
