# The default taxonomy (taxonomy.yaml) is compiled into the library, so the executable needs no data file at run
# time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/taxonomy.yaml GRASPSIM_TAXONOMY_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/taxonomy.yaml)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/taxonomy_default.cpp
  CONTENT "// Generated from planner/taxonomy.yaml by planner/CMakeLists.txt: do not edit.\nnamespace graspsim {\nextern const char* const kDefaultTaxonomyYaml;\nconst char* const kDefaultTaxonomyYaml = R\"taxonomy_yaml(@GRASPSIM_TAXONOMY_YAML@)taxonomy_yaml\";\n}  // namespace graspsim\n"
  @ONLY)

add_library(graspsim_planner
  # wrench-space quality: contact models, ray shooting, hulls, force closure and quality
  contact.cpp
  quality.cpp
  ray_shooting.cpp
  hull.cpp
  fast_hull.cpp
  force_limited.cpp
  # taxonomy, preformed grasps and the planning loop (paper section 3)
  taxonomy.cpp
  preformed_grasp.cpp
  edge_reach.cpp
  planning.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/taxonomy_default.cpp
)
add_library(graspsim::planner ALIAS graspsim_planner)
target_include_directories(graspsim_planner PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_planner
  PUBLIC graspsim_objects Eigen3::Eigen
  PRIVATE graspsim_warnings Qhull::qhull_r yaml-cpp ${GLPK_LIBRARY})
target_include_directories(graspsim_planner SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
