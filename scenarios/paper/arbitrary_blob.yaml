# Paper Fig. 10: grasp planning over an arbitrary object with re-sampling. The spherical preformed grasp on our
# blob (objects/examples/set, a mesh); a sample that is not force closure or has J below min_j is re-sampled by
# perturbing its angles and depth until it passes. Each record's predicted.resamples says how many re-samples the
# grasp took, predicted.J the J it reached (tools/scripts/paper_claims.py prints them). With the arm.
name: paper_arbitrary_blob
object: ../../objects/examples/set/blob.yaml
mode: arm
types: [spherical]
min_j: 1.0
grasps: 4
rejected_fraction: 0.25
seed: 1
# Regression checks (graspsim run): re-sampled spherical grasps reach J >= 1 (min_j) and hold.
expect: {found: [spherical], min_j: 2.0, held: {spherical: true}}
