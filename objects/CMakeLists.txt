add_library(graspsim_objects
  grasp.cpp
  primitive.cpp
  mesh.cpp
  ray_caster.cpp
  fit.cpp
  object_model.cpp
  solid_inertia.cpp
  yaml_reader.cpp
  signed_distance.cpp
  scene.cpp
)
add_library(graspsim::objects ALIAS graspsim_objects)
target_include_directories(graspsim_objects PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_objects
  PUBLIC Eigen3::Eigen
  PRIVATE graspsim_warnings assimp::assimp embree Qhull::qhull_r yaml-cpp)
