# Tests of the taxonomy, the preformed grasps, the planning loop and the `graspsim plan` command.
graspsim_add_test(test_taxonomy SOURCES test_taxonomy.cpp LIBS graspsim_planner)
graspsim_add_test(test_preformed_grasp SOURCES test_preformed_grasp.cpp LIBS graspsim_planner)
graspsim_add_test(test_planning SOURCES test_planning.cpp LIBS graspsim_planner graspsim_objects)
graspsim_add_test(test_cli_plan SOURCES test_cli_plan.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_plan graspsim)
