#!/usr/bin/env bash
# Sets up, builds and runs the main job on the built-in default case: the slosh modes of the
# flat-bottom cylinder, written to out/main-job/modes.txt and shown.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out/main-job
./build/slosh modes --case cases/cylinder-flat.toml --fill "1.0 m" --orders 0,1,2,3 --modes 5 -o out/main-job/modes.txt
cat out/main-job/modes.txt
echo "main job: wrote out/main-job/modes.txt"
