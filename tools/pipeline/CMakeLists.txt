# The pipeline: the only library that sees planner, robots and sim together (see README.md here). Headers are
# included as "pipeline/<file>.hpp".
# HDF5 (Debian's libhdf5-dev, serial) for `graspsim export --format hdf5`.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(graspsim_pipeline
  json_io.cpp
  scenario.cpp
  contact_sets.cpp
  default_robot.cpp
  robot_grasp.cpp
  trial_start.cpp
  grip_plan.cpp
  execution.cpp
  validate_plan.cpp
  trial_runner.cpp
  statistics.cpp
  validate_json.cpp
  validate.cpp
  progress.cpp
  results_file.cpp
  batch.cpp
  export.cpp
  plan.cpp
  type_fallthrough.cpp
  ik_self_test.cpp
  quality_cases.cpp
  force_limited_cases.cpp
  grasp_pictures.cpp
  render_plans.cpp
  trial_snapshots.cpp
  validate_report.cpp
)
add_library(graspsim::pipeline ALIAS graspsim_pipeline)
target_include_directories(graspsim_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/tools ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_pipeline
  PUBLIC graspsim_objects graspsim_planner graspsim_robots graspsim_sim graspsim_render nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE graspsim_warnings yaml-cpp Threads::Threads HDF5::HDF5)

# The shipped robot, copied where default_robot.hpp's rule finds it from an executable in <build>/tools/:
# <build>/share/graspsim/robots/graspsim_arm_hand/ (an install puts it at <prefix>/share/graspsim/robots/).
set(GRASPSIM_ROBOT_SOURCE_DIR ${PROJECT_SOURCE_DIR}/robots/graspsim_arm_hand)
set(GRASPSIM_ROBOT_BUILD_DIR ${PROJECT_BINARY_DIR}/share/graspsim/robots/graspsim_arm_hand)
file(GLOB_RECURSE GRASPSIM_ROBOT_FILES CONFIGURE_DEPENDS RELATIVE ${GRASPSIM_ROBOT_SOURCE_DIR}
  ${GRASPSIM_ROBOT_SOURCE_DIR}/*)
set(GRASPSIM_ROBOT_COPIES)
foreach(file ${GRASPSIM_ROBOT_FILES})
  add_custom_command(OUTPUT ${GRASPSIM_ROBOT_BUILD_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${GRASPSIM_ROBOT_SOURCE_DIR}/${file} ${GRASPSIM_ROBOT_BUILD_DIR}/${file}
    DEPENDS ${GRASPSIM_ROBOT_SOURCE_DIR}/${file}
    COMMENT "Copying robots/graspsim_arm_hand/${file}")
  list(APPEND GRASPSIM_ROBOT_COPIES ${GRASPSIM_ROBOT_BUILD_DIR}/${file})
endforeach()
add_custom_target(graspsim_shipped_robot DEPENDS ${GRASPSIM_ROBOT_COPIES})
install(DIRECTORY ${GRASPSIM_ROBOT_SOURCE_DIR} DESTINATION share/graspsim/robots)
