# Tests of graspsim's own robot (generated URDFs and descriptions) and of the grasp pose solver.
graspsim_add_test(test_graspsim_robot SOURCES test_graspsim_robot.cpp LIBS graspsim_robots)
graspsim_add_test(test_grasp_pose SOURCES test_grasp_pose.cpp LIBS graspsim_robots)
