# One test executable per source file of robots/ (graspsim's own robot has its own: generated URDFs, descriptions).
graspsim_add_test(test_urdf_loader SOURCES test_urdf_loader.cpp LIBS graspsim::robots)
graspsim_add_test(test_hand_description SOURCES test_hand_description.cpp LIBS graspsim::robots)
graspsim_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS graspsim::robots)
graspsim_add_test(test_ik SOURCES test_ik.cpp LIBS graspsim::robots)
graspsim_add_test(test_link_samples SOURCES test_link_samples.cpp LIBS graspsim::robots)
graspsim_add_test(test_grasp_pose SOURCES test_grasp_pose.cpp LIBS graspsim::robots)
graspsim_add_test(test_graspsim_robot SOURCES test_graspsim_robot.cpp LIBS graspsim::robots)
graspsim_add_test(test_urdf_object SOURCES test_urdf_object.cpp LIBS graspsim::robots)
