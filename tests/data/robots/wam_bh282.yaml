# Robot description of the Barrett WAM 7-DOF arm with a BarrettHand BH8-282, from ../shared/testdata (see
# its SOURCE.txt). Every link and joint name begins with "/". The URDF uses package://herb_description/...
# URIs; the package folder is the testdata folder, whose name differs, hence the NAME=DIR entry.
name: wam_bh282
urdf: ../../../../shared/testdata/robots/barrett_wam_bh282/wam_bh282.urdf
package_paths: [herb_description=../../../../shared/testdata/robots/barrett_wam_bh282]
arm: {base_link: /wam_base, tool_link: /hand_base}
palm:
  link: /hand_base
  normal: [0, 0, 1]          # fingers flex toward +z of /hand_base
  approach_offset: 0.0
  patch: {center: [0, 0, 0.06], half_size: [0.03, 0.03]}
fingers:
  - name: F1                 # finger 0: spread /j00 (leader), proximal /j01, distal /j02 (mimics /j01)
    role: finger
    joints: [/j00, /j01, /j02]
    closing: [0, 1, 1]
    tip_link: /finger0_2
    pad: {offset: [0.04, 0.0117, 0], normal: [0, 1, 0]}   # inner face of the distal collision box
  - name: F2                 # finger 1: spread /j10 (mimics /j00), proximal /j11, distal /j12 (mimics /j11)
    role: finger
    joints: [/j10, /j11, /j12]
    closing: [0, 1, 1]
    tip_link: /finger1_2
    pad: {offset: [0.04, 0.0117, 0], normal: [0, 1, 0]}
  - name: T                  # finger 2, the thumb: fixed base, proximal /j21, distal /j22 (mimics /j21)
    role: thumb
    joints: [/j21, /j22]
    closing: [1, 1]
    tip_link: /finger2_2
    pad: {offset: [0.04, 0.0117, 0], normal: [0, 1, 0]}
preshapes:                   # spread /j00: 0 = F1, F2 side by side opposite the thumb; pi/3 = 120 degrees apart
  pinch: {/j00: 0.0}
  spherical: {/j00: 1.0471975511965976}
  thumb_supported_pinch: {/j00: 1.5707963267948966}   # F1 and F2 oppose each other
  palm_supported_pinch: {/j00: 0.0}
effort_overrides:            # the URDF declares effort 0 for every hand joint
  /j00: 1.0
  /j10: 1.0
  /j01: 1.5
  /j02: 1.5
  /j11: 1.5
  /j12: 1.5
  /j21: 1.5
  /j22: 1.5
