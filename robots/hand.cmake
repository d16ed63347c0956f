# graspsim's own robot: the grasp pose solver (the robot itself is data under robots/graspsim_arm_hand/).
target_sources(graspsim_robots PRIVATE ${CMAKE_CURRENT_LIST_DIR}/grasp_pose.cpp)
