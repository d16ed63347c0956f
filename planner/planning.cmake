# Taxonomy, preformed grasps and the planning loop (paper section 3). The default taxonomy (taxonomy.yaml) is
# compiled into the library, so the executable needs no data file at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/taxonomy.yaml GRASPSIM_TAXONOMY_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/taxonomy.yaml)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/taxonomy_default.cpp
  CONTENT "// Generated from planner/taxonomy.yaml by planner/planning.cmake: do not edit.\nnamespace graspsim {\nextern const char* const kDefaultTaxonomyYaml;\nconst char* const kDefaultTaxonomyYaml = R\"taxonomy_yaml(@GRASPSIM_TAXONOMY_YAML@)taxonomy_yaml\";\n}  // namespace graspsim\n"
  @ONLY)
target_sources(graspsim_planner PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/taxonomy.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preformed_grasp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/taxonomy_default.cpp)
