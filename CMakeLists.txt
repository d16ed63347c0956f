cmake_minimum_required(VERSION 3.25)
project(graspsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASPSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GRASPSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRASPSIM_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(GRASPSIM_FUZZ "Build the parsers' libFuzzer targets (tests/fuzz; clang, with GRASPSIM_FUZZ_SANITIZERS)" OFF)
set(GRASPSIM_FUZZ_SANITIZERS "address,undefined" CACHE STRING
    "Sanitizers of the fuzz build: address,undefined, or undefined alone (several times faster, for long runs)")
set(GRASPSIM_TESTDATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/testdata"
    CACHE PATH "Third-party test data (robot URDFs, YCB meshes); tests that need it skip when absent")

# Warnings apply to our targets only (not to third-party headers, which are SYSTEM includes).
add_library(graspsim_warnings INTERFACE)
target_compile_options(graspsim_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${GRASPSIM_WERROR}>:-Werror>)
if(GRASPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASPSIM_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for every library; the fuzz executables alone link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link -fsanitize=${GRASPSIM_FUZZ_SANITIZERS} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${GRASPSIM_FUZZ_SANITIZERS})
  if(GRASPSIM_FUZZ_SANITIZERS MATCHES "address")
    set(GRASPSIM_SANITIZE ON)
  endif()
elseif(GRASPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Qhull REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet only: its pkg-config file carries -DBT_USE_DOUBLE_PRECISION, which every
# translation unit that sees a Bullet header must share (float headers + double libraries segfault).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_library(BULLET_HACD_LIBRARY NAMES HACD-float64 REQUIRED)
# meshoptimizer (libmeshoptimizer-dev): decimates scanned meshes before their convex decomposition.
find_package(meshoptimizer REQUIRED)
# GLPK (libglpk-dev) has no CMake or pkg-config file: the planner's force-limited LPs use its C API.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY NAMES glpk REQUIRED)

# Every folder's headers are included as "folder/header.hpp" from the project root.
set(GRASPSIM_INCLUDE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(objects)
add_subdirectory(planner)
add_subdirectory(robots)
add_subdirectory(sim)
add_subdirectory(sim/render)
add_subdirectory(tools)

if(GRASPSIM_BUILD_TESTS OR GRASPSIM_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
