# Unit tests of the pipeline library (tools/pipeline/): one file per source file.
graspsim_add_test(test_pipeline_scenario SOURCES test_scenario.cpp LIBS graspsim::pipeline)
graspsim_add_test(test_pipeline_trial_start SOURCES test_trial_start.cpp LIBS graspsim::pipeline)
graspsim_add_test(test_pipeline_statistics SOURCES test_statistics.cpp LIBS graspsim::pipeline)
graspsim_add_test(test_pipeline_default_robot SOURCES test_default_robot.cpp LIBS graspsim::pipeline)
add_dependencies(test_pipeline_default_robot graspsim)
graspsim_add_test(test_pipeline_progress SOURCES test_progress.cpp LIBS graspsim::pipeline)
graspsim_add_test(test_pipeline_results_file SOURCES test_results_file.cpp LIBS graspsim::pipeline)
graspsim_add_test(test_pipeline_validate SOURCES test_validate.cpp LIBS graspsim::pipeline)
