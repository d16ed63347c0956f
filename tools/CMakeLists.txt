add_subdirectory(pipeline)

add_executable(graspsim
  graspsim/main.cpp
  graspsim/cmd_quality.cpp
  graspsim/cmd_plan.cpp
  graspsim/cmd_robot.cpp
  graspsim/cmd_validate.cpp
  graspsim/cmd_render.cpp
  graspsim/cmd_run.cpp
)
# `graspsim --version`: the revision is taken when CMake configures ("unknown" outside a git checkout).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE GRASPSIM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE graspsim_git_result ERROR_QUIET)
if(NOT graspsim_git_result EQUAL 0 OR GRASPSIM_GIT_REVISION STREQUAL "")
  set(GRASPSIM_GIT_REVISION "unknown")
endif()
configure_file(graspsim/version_info.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/graspsim_generated/version_info.hpp" @ONLY)
target_include_directories(graspsim PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/graspsim_generated")
target_link_libraries(graspsim PRIVATE graspsim_warnings graspsim::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
# The default robot is found beside the executable (pipeline/default_robot.hpp).
add_dependencies(graspsim graspsim_shipped_robot)
install(TARGETS graspsim RUNTIME DESTINATION bin)
