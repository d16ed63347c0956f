add_library(graspsim_planner
  contact.cpp
)
# Source lists of the two halves of the planner (wrench-space quality; taxonomy, preformed grasps, planning).
include(${CMAKE_CURRENT_SOURCE_DIR}/quality.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/planning.cmake OPTIONAL)
target_include_directories(graspsim_planner PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_planner
  PUBLIC graspsim_objects Eigen3::Eigen
  PRIVATE graspsim_warnings Qhull::qhull_r yaml-cpp)
