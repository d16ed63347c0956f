# Tests of the wrench-space quality half of the planner (contact models, ray shooting, hulls, quality).
graspsim_add_test(test_contact SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_contact.cpp LIBS graspsim_planner)
graspsim_add_test(test_hull SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_hull.cpp LIBS graspsim_planner)
graspsim_add_test(test_quality SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_quality.cpp LIBS graspsim_planner)
