#!/usr/bin/env bash
# The main job: installs dependencies, builds graspsim, plans grasps for every shipped example object and prints
# them (JSON, one plan per object), then runs the shipped scenario suite in Bullet with graspsim's own arm and
# hand through `graspsim run` (the report in out/run/index.html: open it in a browser; figures in
# out/run/summary.json, one record per trial in out/run/results.jsonl, pictures in out/run/trials/).
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)" --target graspsim > /dev/null
status=0
for object in objects/examples/*.yaml; do
  echo "== plan $object"
  build/tools/graspsim plan "$object" --grasps 3 --seed 1 || status=$?
done
# The shipped scenario suite (scenarios/: the paper's experiments and the regression runs) as one batch run:
# progress on standard error, a table per scenario on standard output, the report in out/run/index.html.
# --resume continues an interrupted run of the same suite (a fresh run needs an empty out/run).
rm -rf out/run
build/tools/graspsim run scenarios --out out/run || status=$?
echo "== report: open out/run/index.html in a browser (figures: out/run/summary.json; per trial: out/run/results.jsonl;"
echo "   a table: graspsim export out/run --format csv)"
exit $status
