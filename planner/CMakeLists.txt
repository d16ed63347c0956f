add_library(graspsim_planner
  contact.cpp
)
target_include_directories(graspsim_planner PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_planner
  PUBLIC graspsim_objects Eigen3::Eigen
  PRIVATE graspsim_warnings Qhull::qhull_r yaml-cpp)
