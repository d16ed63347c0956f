add_library(graspsim_robots
  robot_model.cpp
)
# Source lists: URDF/description loading and kinematics; our robot's grasp pose solver.
include(${CMAKE_CURRENT_SOURCE_DIR}/kinematics.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/hand.cmake OPTIONAL)
target_include_directories(graspsim_robots PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_robots
  PUBLIC graspsim_objects Eigen3::Eigen
  PRIVATE graspsim_warnings urdfdom::urdfdom_model yaml-cpp)
