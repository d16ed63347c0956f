# Tests of the command line, run as a user would (tests/support/command.hpp): statuses, JSON keys, messages.
graspsim_add_test(test_cli_plan SOURCES test_cli_plan.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_quality SOURCES test_cli_quality.cpp LIBS graspsim_planner nlohmann_json::nlohmann_json)
graspsim_add_test(test_cmd_robot SOURCES test_cmd_robot.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_validate SOURCES test_validate.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_validate_ycb SOURCES test_validate_ycb.cpp LIBS nlohmann_json::nlohmann_json)
foreach(test test_cli_plan test_cli_quality test_cmd_robot test_cli_validate test_cli_validate_ycb)
  add_dependencies(${test} graspsim)
endforeach()
