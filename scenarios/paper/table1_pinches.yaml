# Paper Table 1: three pinch grasps given as fixed contacts on the box (object frame: the box centre; half extents
# 3.5 x 8 x 10 cm), the thumb on the +x face, F1 and F2 on the -x face, all at mid-height. No planning and no
# physics: force closure and J come from the planner's functions with its wrench settings for the box (centre,
# torque scale |half extents|), mu = 0.5, 8 cone edges. The paper: the crisscrossed pinch is not force closure
# (J undefined); the marginal one is force closure with a small J (0.1154); the balanced one has the largest J (3.0).
name: paper_table1_pinches
object: ../../objects/examples/box.yaml
friction: 0.5
contact_sets:
  # F1 and F2 side by side on one half of their face, the thumb opposite the other half: their lines of action
  # cross past each other, and no squeeze balances the turning moment.
  - name: crisscrossed
    contacts:
      - {position: [0.035, -0.06, 0.0], normal: [-1, 0, 0]}
      - {position: [-0.035, 0.03, 0.0], normal: [1, 0, 0]}
      - {position: [-0.035, 0.07, 0.0], normal: [1, 0, 0]}
  # The thumb 2.2 cm past F1, outside the span of F1 and F2: only friction balances the turning moment, so the
  # grasp is force closure, but only just (placed to be marginal: its J is a design choice, not a finding).
  - name: marginal
    contacts:
      - {position: [0.035, 0.072, 0.0], normal: [-1, 0, 0]}
      - {position: [-0.035, 0.05, 0.0], normal: [1, 0, 0]}
      - {position: [-0.035, -0.05, 0.0], normal: [1, 0, 0]}
  # The thumb midway between F1 and F2: the most balanced pinch.
  - name: balanced
    contacts:
      - {position: [0.035, 0.0, 0.0], normal: [-1, 0, 0]}
      - {position: [-0.035, 0.05, 0.0], normal: [1, 0, 0]}
      - {position: [-0.035, -0.05, 0.0], normal: [1, 0, 0]}
expect:
  force_closure: {crisscrossed: false, marginal: true, balanced: true}
  j_order: [marginal, balanced]
