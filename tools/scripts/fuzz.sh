#!/usr/bin/env bash
# Runs graspsim's libFuzzer targets (tests/fuzz), each until 1,000,000 executions or a time limit, whichever comes
# first; prints the executions per target. Builds them with clang into build-fuzz/ (GRASPSIM_FUZZ=ON: ASan, UBSan
# and libFuzzer) on first use.
#   tools/scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      (default 600 s; all targets)
#   RUNS=N tools/scripts/fuzz.sh ...                            (another execution count)
#   SANITIZERS=undefined tools/scripts/fuzz.sh ...              (UBSan alone, in build-fuzz-undefined/: several
#                                                                times faster, for the slow parsers' long runs)
# New inputs that reach new code go to build-fuzz/corpus/<target>/ (not the stored seed corpus); a crash is
# written to build-fuzz/crashes/<target>/ and the script ends with status 1: fix it, then add the input to
# tests/fuzz/corpus/<target>/ as a regression file (the ctest fuzz_replay_<target> replays it in CI).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-600}"
shift || true
runs="${RUNS:-1000000}"
all=(quality_json object_yaml mesh_obj mesh_stl mesh_ply robot_yaml urdf scenario_yaml results_jsonl)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

tools/scripts/install-deps.sh --fuzz
sanitizers="${SANITIZERS:-address,undefined}"
build=build-fuzz
[ "$sanitizers" = address,undefined ] || build="build-fuzz-${sanitizers//,/-}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPSIM_FUZZ=ON \
    -DGRASPSIM_FUZZ_SANITIZERS="$sanitizers" -DGRASPSIM_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

status=0
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  log="$build/fuzz_$target.log"
  format=${target%_jsonl}; format=${format%_json}; format=${format%_yaml}; format=${format%_obj}; format=${format%_stl}; format=${format%_ply}
  # Seeds: the stored corpus and the bad-input battery of the same format (libFuzzer adds to the first folder
  # only). Leaks inside third-party libraries are suppressed (tests/lsan_suppressions.txt), ours are findings.
  # assimp leaks on most malformed meshes; with leak checks on, libFuzzer then scans the heap after every such
  # run (suppressed or not), a hundred times slower. Mesh targets run without them (the ASan replay in test.sh
  # still checks for leaks).
  leaks=1
  case "$target" in mesh_*) leaks=0 ;; esac
  [[ "$sanitizers" == *address* ]] || leaks=0
  set +e
  LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt" \
    "$build/tests/fuzz/fuzz_$target" "$corpus" "tests/fuzz/corpus/$target" "tests/cli/bad_inputs/$format" \
    -runs="$runs" -max_total_time="$seconds" -max_len=16384 -detect_leaks="$leaks" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" >"$log" 2>&1
  result=$?
  set -e
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [ "$result" -eq 0 ]; then
    echo "fuzz_$target: ${executions:-?} executions, no crash"
  else
    echo "fuzz_$target: CRASH after ${executions:-?} executions (status $result); input in $crashes/, log $log"
    status=1
  fi
done
exit "$status"
