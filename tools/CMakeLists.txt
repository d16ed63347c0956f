add_subdirectory(pipeline)

add_executable(graspsim
  graspsim/main.cpp
  graspsim/cmd_quality.cpp
  graspsim/cmd_plan.cpp
  graspsim/cmd_robot.cpp
  graspsim/cmd_validate.cpp
)
target_link_libraries(graspsim PRIVATE graspsim_warnings graspsim::pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
# The default robot is found beside the executable (pipeline/default_robot.hpp).
add_dependencies(graspsim graspsim_shipped_robot)
install(TARGETS graspsim RUNTIME DESTINATION bin)
