#!/usr/bin/env bash
# Installs dependencies, builds graspsim and runs every test (the README's test command), then builds again with
# AddressSanitizer + UndefinedBehaviorSanitizer (GRASPSIM_SANITIZE=ON, build-sanitize/) and runs a representative
# subset there: the bad-input battery (every format, through the graspsim executable), the fuzz corpus replays (every
# parser on its seeds, crash regressions and battery files), the command-line error and results-file suites. That
# build is cut to fit the CI budget (30 minutes on 2 cores with the plain stage): -O1, only the targets the subset
# needs. Idempotent: both build folders are reused.
#   GRASPSIM_SANITIZE_CI=0 tools/scripts/test.sh       the plain build and tests only
#   GRASPSIM_SANITIZE_CI=full tools/scripts/test.sh    also the parsers' own suites under the sanitizers
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGRASPSIM_WERROR=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600

[ "${GRASPSIM_SANITIZE_CI:-1}" = 0 ] && exit 0
started=$(date +%s)
# The executable the battery runs, the corpus replays (one per parser), and the suites of the command line's errors
# and of the results-file reader.
sanitized_targets=(graspsim test_cli_bad_inputs test_cli_errors test_pipeline_results_file
  fuzz_quality_json fuzz_object_yaml fuzz_mesh_obj fuzz_mesh_stl fuzz_mesh_ply fuzz_robot_yaml fuzz_urdf
  fuzz_scenario_yaml fuzz_results_jsonl)
sanitized_suites='Files/BadInput|BadInputBattery|BadResultsFile|CliErrors|ResultsFile'
if [ "${GRASPSIM_SANITIZE_CI:-1}" = full ]; then
  sanitized_targets+=(test_yaml_reader test_mesh test_object_model test_urdf_loader test_hand_description
    test_pipeline_scenario)
  sanitized_suites+='|YamlReader|Mesh|ObjectModel|UrdfLoader|UrdfLoaderWam|HandDescription|Scenario'
fi
# -O1: the instrumentation makes -O3 compiles about twice as slow, for the same reports.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DGRASPSIM_WERROR=ON -DGRASPSIM_SANITIZE=ON \
  -DGRASPSIM_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG"
cmake --build build-sanitize -j"$(nproc)" --target "${sanitized_targets[@]}"
# halt_on_error: a report fails the test even where the program would go on; leaks are reported too, but for
# those inside third-party libraries (tests/lsan_suppressions.txt: assimp on malformed meshes).
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt" \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" --timeout 900 \
  -R "^(($sanitized_suites)[.]|fuzz_replay_)"
echo "sanitizer build and tests: $(( $(date +%s) - started )) s"
