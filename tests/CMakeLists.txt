find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# graspsim_add_test(NAME SOURCES... LIBS libs...): one GoogleTest executable, registered with ctest.
# Tests find third-party data under GRASPSIM_TESTDATA_DIR and the project's own files under GRASPSIM_SOURCE_DIR.
function(graspsim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graspsim_warnings GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE
    GRASPSIM_TESTDATA_DIR="${GRASPSIM_TESTDATA_DIR}"
    GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASPSIM_BINARY="$<TARGET_FILE:graspsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

function(graspsim_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graspsim_warnings benchmark::benchmark_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    GRASPSIM_TESTDATA_DIR="${GRASPSIM_TESTDATA_DIR}"
    GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(GRASPSIM_BUILD_TESTS)
  add_test(NAME layering_includes
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.cmake)
  add_subdirectory(objects)
  add_subdirectory(planner)
  add_subdirectory(robots)
  add_subdirectory(sim)
  add_subdirectory(pipeline)
  add_subdirectory(cli)
  add_subdirectory(fuzz)
endif()
if(GRASPSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
