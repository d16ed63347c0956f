add_library(graspsim_robots
  robot_model.cpp
)
target_include_directories(graspsim_robots PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_robots
  PUBLIC graspsim_objects Eigen3::Eigen
  PRIVATE graspsim_warnings urdfdom::urdfdom_model yaml-cpp)
