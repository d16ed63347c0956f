# Robot description of the small test robot (test_arm_hand.urdf): 7-DOF arm, 3-finger hand of primitives.
name: test_arm_hand
urdf: test_arm_hand.urdf
package_paths: [test_robot_meshes=meshes]
arm: {base_link: base_link, tool_link: palm_link}
palm:
  link: palm_link
  normal: [0, 0, 1]
  approach_offset: 0.0
  patch: {center: [0, 0, 0.01], half_size: [0.045, 0.045]}
fingers:
  - name: F1
    role: finger
    joints: [f1_spread, f1_proximal_joint, f1_distal_joint]
    closing: [0, 1, 1]
    tip_link: f1_distal
    pad: {offset: [0, 0.009, 0.035], normal: [0, 1, 0]}
  - name: F2
    role: finger
    joints: [f2_spread, f2_proximal_joint, f2_distal_joint]
    closing: [0, 1, 1]
    tip_link: f2_distal
    pad: {offset: [0, 0.009, 0.035], normal: [0, 1, 0]}
  - name: T
    role: thumb
    joints: [t_proximal_joint, t_distal_joint]
    closing: [1, 1]
    tip_link: t_distal
    pad: {offset: [0, -0.009, 0.035], normal: [0, -1, 0]}
preshapes:
  pinch: {f1_spread: 0.0, f2_spread: 0.0}
  spherical: {f1_spread: 1.0471975511965976, f2_spread: 1.0471975511965976}
  thumb_supported_pinch: {f1_spread: 1.5707963267948966, f2_spread: 1.5707963267948966}
  palm_supported_pinch: {f1_spread: 0.0, f2_spread: 0.0}
