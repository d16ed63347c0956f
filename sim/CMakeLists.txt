# Bullet is PRIVATE: sim's public headers never include Bullet, so no other target sees its precision macro.
add_library(graspsim_sim
  physics_settings.cpp
  shapes.cpp
  collider.cpp
  world_model.cpp
  world.cpp
  world_contacts.cpp
  separated_pairs.cpp
  warm_gjk.cpp
  flat_patch.cpp
  hull_shape.cpp
  joint_motor.cpp
  trial.cpp
  grip.cpp
)
add_library(graspsim::sim ALIAS graspsim_sim)
target_include_directories(graspsim_sim PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_sim
  PUBLIC graspsim_objects graspsim_robots Eigen3::Eigen
  PRIVATE graspsim_warnings yaml-cpp PkgConfig::BULLET ${BULLET_HACD_LIBRARY} meshoptimizer::meshoptimizer Threads::Threads)
