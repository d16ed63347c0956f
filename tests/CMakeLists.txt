find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# graspsim_add_test(NAME SOURCES... LIBS libs...): one GoogleTest executable, registered with ctest.
# Tests find third-party data under GRASPSIM_TESTDATA_DIR and the project's own files under GRASPSIM_SOURCE_DIR.
# With WHOLE, the executable is one ctest test (its fixture, set up once per process, is expensive).
function(graspsim_add_test name)
  cmake_parse_arguments(ARG "WHOLE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graspsim_warnings GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE
    GRASPSIM_TESTDATA_DIR="${GRASPSIM_TESTDATA_DIR}"
    GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASPSIM_BINARY="$<TARGET_FILE:graspsim>")
  set(properties "")
  if(GRASPSIM_SANITIZE)
    # Mesa's OSMesa keeps process-wide state it never frees (lsan_suppressions.txt).
    list(APPEND properties ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan_suppressions.txt")
  endif()
  if(ARG_WHOLE)
    add_test(NAME ${name} COMMAND ${name})
    if(properties)
      set_tests_properties(${name} PROPERTIES ${properties})
    endif()
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties} LABELS "${ARG_LABELS}")
  endif()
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
  # The check itself, on a fixture tree whose includes point the wrong way (render -> sim and Bullet, sim -> render).
  add_test(NAME layering_rejects_render_includes
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/wrong_includes
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.cmake)
  set_tests_properties(layering_rejects_render_includes PROPERTIES PASS_REGULAR_EXPRESSION
    "sim/draws.cpp: #include \"sim/render/renderer.hpp\".*renders_physics.cpp: #include <btBulletDynamicsCommon.h> \\(render must not see Bullet.*renders_physics.cpp: #include \"sim/world.hpp\" \\(render sees objects and robots, never the simulator")
  add_subdirectory(objects)
  add_subdirectory(planner)
  add_subdirectory(robots)
  add_subdirectory(sim)
  add_subdirectory(render)
  add_subdirectory(pipeline)
  add_subdirectory(cli)
  add_subdirectory(fuzz)
endif()
if(GRASPSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
