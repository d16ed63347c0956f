# Fuzz targets, one per parser (see tests/README.md). With GRASPSIM_FUZZ=ON (clang only) each is a libFuzzer
# executable; otherwise each is a corpus replay (fuzz_replay.cpp feeds every file of corpus/<target>/ to the same
# entry point, and the bad-input battery's files of its format), registered with ctest as fuzz_replay_<target>.
set(GRASPSIM_FUZZ_TARGETS quality_json object_yaml mesh_obj mesh_stl mesh_ply robot_yaml urdf scenario_yaml
    results_jsonl)
if(NOT GRASPSIM_FUZZ)
  # The replay driver, compiled once for every target.
  add_library(graspsim_fuzz_replay OBJECT fuzz_replay.cpp)
  target_link_libraries(graspsim_fuzz_replay PRIVATE graspsim_warnings graspsim_objects)
  target_include_directories(graspsim_fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
foreach(target IN LISTS GRASPSIM_FUZZ_TARGETS)
  set(source fuzz_${target}.cpp)
  if(target MATCHES "^mesh_(.*)$")
    set(source fuzz_mesh.cpp)
    set(extension ".${CMAKE_MATCH_1}")
  endif()
  if(GRASPSIM_FUZZ)
    add_executable(fuzz_${target} ${source})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} ${source} $<TARGET_OBJECTS:graspsim_fuzz_replay>)
    # The seeds and crash regressions, and the bad-input battery's files of the same format.
    string(REGEX REPLACE "_(json|jsonl|yaml|obj|stl|ply)$" "" format ${target})
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${PROJECT_SOURCE_DIR}/tests/cli/bad_inputs/${format})
    if(GRASPSIM_SANITIZE)
      # Leaks inside third-party libraries on malformed input (assimp's) are not ours.
      set_tests_properties(fuzz_replay_${target} PROPERTIES
        ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan_suppressions.txt")
    endif()
  endif()
  # The smallest library that holds the parser (a fuzz build compiles only what its targets need).
  if(target MATCHES "^(mesh_|object_)")
    set(library graspsim_objects)
  elseif(target MATCHES "^(urdf|robot_)")
    set(library graspsim_robots)
  elseif(GRASPSIM_FUZZ AND target STREQUAL "results_jsonl")
    # The records reader and export alone (headers of the other layers, none of their code).
    find_package(HDF5 REQUIRED COMPONENTS C)
    set(library nlohmann_json::nlohmann_json Eigen3::Eigen HDF5::HDF5)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tools)
    target_sources(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools/pipeline/results_file.cpp
                   ${PROJECT_SOURCE_DIR}/tools/pipeline/export.cpp ${PROJECT_SOURCE_DIR}/tools/pipeline/json_io.cpp)
  elseif(GRASPSIM_FUZZ)
    # The pipeline's readers alone: the fuzz build then need not compile the simulator.
    set(library graspsim_planner nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
    if(target STREQUAL "quality_json")
      target_sources(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools/pipeline/quality_cases.cpp
                     ${PROJECT_SOURCE_DIR}/tools/pipeline/force_limited_cases.cpp ${PROJECT_SOURCE_DIR}/tools/pipeline/json_io.cpp)
    else()
      target_sources(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools/pipeline/scenario.cpp)
    endif()
  else()
    set(library graspsim_pipeline)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE graspsim_warnings ${library})
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fuzz_${target} PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(target MATCHES "^mesh_")
    target_compile_definitions(fuzz_${target} PRIVATE GRASPSIM_FUZZ_MESH_EXTENSION="${extension}")
  endif()
endforeach()
