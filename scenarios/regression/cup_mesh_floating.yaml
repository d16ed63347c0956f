# Hand only, our cup (objects/examples/set: a concave shell written tilted and off-centre, registered upright by
# mesh.pose; a decomposed collider): placement of a scan-like mesh, and pinches that close on its wall and hold.
name: regression_cup_mesh_floating
object: ../../objects/examples/set/cup.yaml
mode: floating_hand
grasps: 2
seed: 1
rejected_fraction: 0
test: {hold: 0.5, gravity_phase: 0.3}
# Regression checks (graspsim run): pinches are found and both hold.
expect: {found: [pinch], min_j: 1.0, held: {pinch: true}}
