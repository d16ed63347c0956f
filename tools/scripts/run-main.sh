#!/usr/bin/env bash
# The main job: installs dependencies, builds graspsim, plans grasps for every shipped example object and prints
# them (JSON, one plan per object), then validates grasps of each object in Bullet with graspsim's own arm and
# hand (results in out/validate/<object>/results.jsonl and summary.json; the agreement is printed).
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
for object in objects/examples/*.yaml; do
  name=$(basename "$object" .yaml)
  echo "== validate $object"
  build/tools/graspsim validate "$object" --grasps 6 --seed 1 --out "out/validate/$name" || status=$?
  python3 - "out/validate/$name/summary.json" <<'PY' || status=$?
import json, sys
s = json.load(open(sys.argv[1]))
c = s["confusion"]
print(f"  trials {s['trials']}, agreement {s['agreement_rate']}, confusion {c}, infeasible {len(s['infeasible'])}")
PY
done
exit $status
