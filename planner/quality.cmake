# Wrench-space quality half of the planner: contact models, ray shooting, hulls, force closure and quality.
target_sources(graspsim_planner PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/quality.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ray_shooting.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hull.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fast_hull.cpp
)
