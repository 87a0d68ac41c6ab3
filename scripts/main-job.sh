#!/usr/bin/env bash
# Sets up, builds and runs the main job on the built-in default case.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/slosh modes --case cases/cylinder-flat.toml --fill "1.0 m" --orders 0,1,2,3 --modes 5
