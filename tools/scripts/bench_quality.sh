#!/usr/bin/env bash
# Times `graspsim quality` on a batch of random three-finger cases against the scipy/Qhull reference
# (tools/scripts/quality_reference.py), checks that the results agree, and prints the speed-up.
#   tools/scripts/bench_quality.sh [GRASPSIM_BINARY] [COUNT] [SEED]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
binary="${1:-$here/../../build/tools/graspsim}"
count="${2:-10000}"
seed="${3:-1}"
python=/usr/bin/python3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
"$python" "$here/quality_reference.py" generate --count "$count" --seed "$seed" --out "$work/cases.json"

start=$(now)
"$binary" quality "$work/cases.json" --out "$work/ours.json"
ours=$(echo "$(now) - $start" | bc -l)

start=$(now)
"$python" "$here/quality_reference.py" reference "$work/cases.json" --out "$work/ref.json"
ref=$(echo "$(now) - $start" | bc -l)

"$python" "$here/quality_reference.py" compare "$work/ours.json" "$work/ref.json"
printf 'graspsim quality: %d cases in %.3f s (%.1f us per case, wall, %s cores)\n' "$count" "$ours" \
  "$(echo "1000000 * $ours / $count" | bc -l)" "$(nproc)"
printf 'scipy reference:  %d cases in %.3f s (%.1f us per case, wall)\n' "$count" "$ref" \
  "$(echo "1000000 * $ref / $count" | bc -l)"
printf 'speed-up: %.0fx\n' "$(echo "$ref / $ours" | bc -l)"
