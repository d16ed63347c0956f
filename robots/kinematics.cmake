# URDF and robot description loading, kinematics and IK (the robotkin part of graspsim_robots).
target_sources(graspsim_robots PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/urdf_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hand_description.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ik.cpp
)
