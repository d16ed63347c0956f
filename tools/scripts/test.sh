#!/usr/bin/env bash
# Installs dependencies, builds graspsim and runs every test (the README's test command). With GRASPSIM_SANITIZE_CI=1
# it then builds again with AddressSanitizer + UndefinedBehaviorSanitizer (GRASPSIM_SANITIZE=ON, build-sanitize/)
# and runs a representative subset there: the bad-input battery, the fuzz corpus replays, the parsers, quality and
# hulls, a few physics tests. That stage is off by default: on 2 cores it took longer than the CI budget leaves
# after the plain build. Idempotent: both build folders are reused.
#   GRASPSIM_SANITIZE_CI=1 tools/scripts/test.sh    also the sanitizer build and subset
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGRASPSIM_WERROR=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600

[ "${GRASPSIM_SANITIZE_CI:-0}" = 1 ] || exit 0
started=$(date +%s)
sanitized_targets=(graspsim test_cli_bad_inputs test_cli_errors test_cli_quality test_quality test_hull
  test_force_limited test_yaml_reader test_mesh test_object_model test_urdf_loader test_hand_description
  test_pipeline_scenario test_sim_world test_sim_trial
  fuzz_quality_json fuzz_object_yaml fuzz_mesh_obj fuzz_mesh_stl fuzz_mesh_ply fuzz_robot_yaml fuzz_urdf
  fuzz_scenario_yaml)
sanitized_tests='^(Files/BadInput|BadInputBattery|fuzz_replay_|CliErrors|CliQuality|Quality|Hull|ForceLimited|YamlReader|Mesh|ObjectModel|UrdfLoader|HandDescription|Scenario|World|Trial)[.]?'
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DGRASPSIM_WERROR=ON -DGRASPSIM_SANITIZE=ON \
  -DGRASPSIM_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j"$(nproc)" --target "${sanitized_targets[@]}"
# halt_on_error: a report fails the test even where the program would go on; leaks are reported too, but for
# those inside third-party libraries (tests/lsan_suppressions.txt: assimp on malformed meshes).
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt" ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" --timeout 900 -R "$sanitized_tests"
echo "sanitizer build and tests: $(( $(date +%s) - started )) s"
