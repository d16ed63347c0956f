# Tests of the command line, run as a user would (tests/support/command.hpp): statuses, JSON keys, messages.
graspsim_add_test(test_cli_plan SOURCES test_cli_plan.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_quality SOURCES test_cli_quality.cpp LIBS graspsim_planner nlohmann_json::nlohmann_json)
graspsim_add_test(test_cmd_robot SOURCES test_cmd_robot.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_validate SOURCES test_validate.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_validate_ycb SOURCES test_validate_ycb.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_validate_fidelity SOURCES test_validate_fidelity.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_render SOURCES test_cli_render.cpp LIBS nlohmann_json::nlohmann_json)
find_package(TinyGLTF REQUIRED)
graspsim_add_test(test_cli_validate_report WHOLE SOURCES test_validate_report.cpp
                  LIBS graspsim_render nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
graspsim_add_test(test_cli_run_report WHOLE SOURCES test_run_report.cpp
                  LIBS graspsim_render nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
find_program(GRASPSIM_CHROMIUM NAMES chromium chromium-browser)
if(GRASPSIM_CHROMIUM)
  target_compile_definitions(test_cli_validate_report PRIVATE GRASPSIM_CHROMIUM="${GRASPSIM_CHROMIUM}")
  target_compile_definitions(test_cli_run_report PRIVATE GRASPSIM_CHROMIUM="${GRASPSIM_CHROMIUM}")
endif()
graspsim_add_test(test_cli_validate_ycb_all SOURCES test_validate_ycb_all.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_run SOURCES test_run.cpp LIBS nlohmann_json::nlohmann_json)
graspsim_add_test(test_cli_wild_robots SOURCES test_wild_robots.cpp LIBS nlohmann_json::nlohmann_json)
foreach(test test_cli_plan test_cli_quality test_cmd_robot test_cli_validate test_cli_validate_ycb test_cli_render
        test_cli_validate_report test_cli_validate_fidelity test_cli_validate_ycb_all test_cli_run test_cli_run_report
        test_cli_wild_robots)
  add_dependencies(${test} graspsim)
endforeach()
graspsim_add_test(test_cli_errors SOURCES test_cli_errors.cpp)
target_compile_definitions(test_cli_errors PRIVATE GRASPSIM_TEST_VERSION="${PROJECT_VERSION}")
add_dependencies(test_cli_errors graspsim)

# Force-limited resisted scales against scipy's linprog on 200 random three-finger cases (1e-6 relative).
find_program(GRASPSIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GRASPSIM_PYTHON3)
  set(reference ${PROJECT_SOURCE_DIR}/tools/scripts/quality_reference.py)
  add_test(NAME force_limited_reference
           COMMAND sh -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \"$0\" \"$1\" generate --count 200 --seed 3 --force-limited --out $d/cases.json; \"$2\" quality $d/cases.json --out $d/ours.json; \"$0\" \"$1\" reference $d/cases.json --out $d/ref.json; \"$0\" \"$1\" compare $d/ours.json $d/ref.json"
                   ${GRASPSIM_PYTHON3} ${reference} $<TARGET_FILE:graspsim>)
  # The extended YCB suite's fast part (tools/scripts/ycb_suite.py: the whole suite is `make` without --objects):
  # generated scenarios over two YCB objects, arm and floating hand, through graspsim run; every trial must close
  # the hand on the object without a physics failure. Skipped (77) when the test data is absent.
  set(ycb_suite ${PROJECT_SOURCE_DIR}/tools/scripts/ycb_suite.py)
  add_test(NAME ycb_suite_fast
           COMMAND sh -c "d=$(mktemp -d); trap 'rm -rf $d' EXIT; \"$0\" \"$1\" make \"$2\" $d/suite --quick --objects 005_tomato_soup_can,056_tennis_ball || exit $?; \"$3\" run $d/suite --out $d/run --jobs 2 && \"$0\" \"$1\" check $d/run"
                   ${GRASPSIM_PYTHON3} ${ycb_suite} ${GRASPSIM_TESTDATA_DIR} $<TARGET_FILE:graspsim>)
  set_tests_properties(ycb_suite_fast PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The regression suite (scenarios/regression: short runs with expectations, and Table 1's fixed contact sets,
# scored and simulated) through graspsim run: a change to the planner or the physics that breaks a known outcome
# fails here (status 1 names the scenario and expectation).
add_test(NAME regression_suite
         COMMAND sh -c "d=$(mktemp -d); \"$0\" run \"$1\" \"$2\" \"$3\" --out $d/run; s=$?; rm -rf $d; exit $s"
                 $<TARGET_FILE:graspsim> ${PROJECT_SOURCE_DIR}/scenarios/regression
                 ${PROJECT_SOURCE_DIR}/scenarios/paper/table1_pinches.yaml
                 ${PROJECT_SOURCE_DIR}/scenarios/paper/table1_pinches_physics.yaml)
# The bad-input battery (tests/cli/bad_inputs/<format>/): one test per file, status 2 and the file named.
graspsim_add_test(test_cli_bad_inputs SOURCES test_cli_bad_inputs.cpp)
add_dependencies(test_cli_bad_inputs graspsim)
