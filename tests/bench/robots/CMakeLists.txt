# Arm IK speed and success on random reachable poses (targets: success >= 99.5%, median solve <= 200 us).
graspsim_add_benchmark(bench_robot_ik
  SOURCES bench_ik.cpp
  LIBS graspsim_robots)
