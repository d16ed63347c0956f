# Tests of URDF/description loading, kinematics and IK (robots/ minus the grasp pose solver).
graspsim_add_test(test_robot_kinematics
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/test_urdf_loader.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_hand_description.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_kinematics.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_ik.cpp
  LIBS graspsim_robots)
