graspsim_add_test(test_sim_world SOURCES test_world.cpp LIBS graspsim_sim)
graspsim_add_test(test_sim_trial SOURCES test_trial.cpp LIBS graspsim_sim)
graspsim_add_test(test_sim_robots SOURCES test_robots.cpp LIBS graspsim_sim)
graspsim_add_test(test_sim_grip SOURCES test_grip.cpp LIBS graspsim_sim)
