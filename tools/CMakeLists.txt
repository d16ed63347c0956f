add_executable(graspsim
  graspsim/main.cpp
  graspsim/cli_common.cpp
  graspsim/grasp_feasibility.cpp
  graspsim/cmd_quality.cpp
  graspsim/cmd_plan.cpp
  graspsim/cmd_robot.cpp
  graspsim/cmd_validate.cpp
)
target_link_libraries(graspsim PRIVATE graspsim_warnings graspsim_objects graspsim_planner graspsim_robots
  graspsim_sim CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
# The shipped robots, found by the command line when no --robot is given (GRASPSIM_ROBOT overrides it).
target_compile_definitions(graspsim PRIVATE GRASPSIM_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
