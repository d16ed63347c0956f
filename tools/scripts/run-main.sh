#!/usr/bin/env bash
# The main job: installs dependencies, builds graspsim, plans grasps for every shipped example object and prints
# them (JSON, one plan per object).
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)" > /dev/null
status=0
for object in objects/examples/*.yaml; do
  echo "== $object"
  build/tools/graspsim plan "$object" --grasps 3 --seed 1 || status=$?
done
exit $status
