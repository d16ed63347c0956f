# graspsim_robots: robot models from URDF and description YAML, kinematics and IK, and the grasp pose solver.
add_library(graspsim_robots
  # model, loading and description
  robot_model.cpp
  urdf_loader.cpp
  urdf_object.cpp
  mount.cpp
  hand_description.cpp
  # kinematics and inverse kinematics
  kinematics.cpp
  ik.cpp
  # the grasp pose solver, stage by stage (see grasp_pose.hpp)
  hand_chain.cpp
  link_samples.cpp
  pose_least_squares.cpp
  grasp_seeds.cpp
  grasp_checks.cpp
  grasp_pose.cpp
)
add_library(graspsim::robots ALIAS graspsim_robots)
target_include_directories(graspsim_robots PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_robots
  PUBLIC graspsim_objects Eigen3::Eigen
  PRIVATE graspsim_warnings urdfdom::urdfdom_model yaml-cpp)
