# Paper Table 1's three kinds of pinch as fixed contacts, simulated (simulate_contact_sets): the light box's +x and
# -x faces, 3 cm below its top where the hand reaches, F1 and F2 5 cm apart (the hand's own spacing). The
# crisscrossed pinch (the thumb opposite a point outside the fingers' span, the fingers side by side) is not force
# closure and drops; the marginal one (the thumb 1.5 cm past F1) is force closure but asks more of F2's proximal
# joint than it has, so it is reported beyond the hand's strength; the balanced one holds through every phase.
# tests/cli/test_validate_fidelity.cpp checks those outcomes; tools/scripts/paper_claims.py reports them. With the
# arm.
name: paper_table1_pinches_physics
object: ../../objects/examples/light_box.yaml
mode: arm
friction: 0.5
seed: 1
simulate_contact_sets: true
contact_sets:
  - name: crisscrossed
    contacts:
      - {position: [0.035, -0.04, 0.07], normal: [-1, 0, 0]}
      - {position: [-0.035, 0.035, 0.07], normal: [1, 0, 0]}
      - {position: [-0.035, 0.005, 0.07], normal: [1, 0, 0]}
  - name: marginal
    contacts:
      - {position: [0.035, 0.04, 0.07], normal: [-1, 0, 0]}
      - {position: [-0.035, 0.025, 0.07], normal: [1, 0, 0]}
      - {position: [-0.035, -0.025, 0.07], normal: [1, 0, 0]}
  - name: balanced
    contacts:
      - {position: [0.035, 0.0, 0.07], normal: [-1, 0, 0]}
      - {position: [-0.035, 0.025, 0.07], normal: [1, 0, 0]}
      - {position: [-0.035, -0.025, 0.07], normal: [1, 0, 0]}
# Regression checks (graspsim run): force closure and J order of the sets, as the planner scores them.
expect:
  force_closure: {crisscrossed: false, marginal: true, balanced: true}
  j_order: [marginal, balanced]
