#!/usr/bin/env bash
# Configures and builds slosh (Release) in ./build: every target, or the targets named as arguments.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# ccache (scripts/setup.sh installs it) with the checkout as its base directory: a second clone
# (scripts/check-fresh-clone.sh) compiles from the cache of the first.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "${launcher[@]}" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j"$(nproc)" "${targets[@]}"
