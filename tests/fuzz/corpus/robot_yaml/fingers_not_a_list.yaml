name: r
urdf: robot/graspsim_arm_hand.urdf
arm: {base_link: base_link, tool_link: palm_link}
palm: {link: palm_link, normal: [0, 0, 1]}
fingers: three
