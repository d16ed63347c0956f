# Tests of the taxonomy, the preformed grasps and the planning loop.
graspsim_add_test(test_taxonomy SOURCES test_taxonomy.cpp LIBS graspsim_planner)
graspsim_add_test(test_preformed_grasp SOURCES test_preformed_grasp.cpp LIBS graspsim_planner)
graspsim_add_test(test_planning SOURCES test_planning.cpp LIBS graspsim_planner graspsim_objects)
