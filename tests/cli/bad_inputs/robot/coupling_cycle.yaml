# Bad input: coupling_cycle (from tests/data/robots).
name: arm6_wild_hand
urdf: ../../../data/robots/arm6.urdf
mount: {urdf: ../../../data/robots/wild_hand.urdf, link: arm6_flange, xyz: [0, 0, 0.035], rpy: [0, 0, 0]}
arm: {base_link: arm6_base, tool_link: wh_palm}
palm:
  link: wh_palm
  normal: [0, 0, 1]
  patch: {center: [0, 0, 0.02], half_size: [0.03, 0.03]}
fingers:
  - name: F1
    role: finger
    joints: [f1_spread, f1_proximal, f1_middle, f1_distal]
    closing: [0, 1, 1, 1]
    tip_link: f1_distal_link
    pad: {offset: [0.013, 0, 0.018], normal: [1, 0, 0]}
  - name: F2
    role: finger
    joints: [f2_spread, f2_proximal, f2_middle, f2_distal]
    closing: [0, 1, 1, 1]
    tip_link: f2_distal_link
    pad: {offset: [0.013, 0, 0.018], normal: [1, 0, 0]}
  - name: T
    role: thumb
    joints: [t_proximal, t_middle, t_distal]
    closing: [1, 1, 1]
    tip_link: t_distal_link
    pad: {offset: [0.013, 0, 0.018], normal: [1, 0, 0]}
# The URDF has no mimic tags: the couplings of the real mechanism are declared here.
couplings:
  f2_spread: {leader: f1_spread, ratio: -1}    # scissor: F1 and F2 swing toward each other
  f1_middle: {leader: f1_proximal, ratio: 0.6}
  f2_middle: {leader: f2_proximal, ratio: 0.6}
  f2_proximal: {leader: f2_middle}
  t_middle: {leader: t_proximal, ratio: 0.6}
# The spread is too narrow for spherical and thumb-supported pinches (they are skipped, with why).
preshapes:
  pinch: {f1_spread: 0.0}
  palm_supported_pinch: {f1_spread: 0.0}
