#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UndefinedBehaviorSanitizer) and runs
# each for SECONDS (default 60) on a copy of its seed corpus in fuzz/corpus, printing executions,
# corpus size and any crash. A benchmark-style script: not part of the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/setup.sh
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || { apt-get update -qq; DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$p" >/dev/null; }
done
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DSLOSH_FUZZ=ON -DSLOSH_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_case_file fuzz_contour_file fuzz_table_csv fuzz_contour_mesh fuzz_shapes_file fuzz_vehicle_file fuzz_profile_csv
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in case_file contour_file table_csv contour_mesh shapes_file vehicle_file profile_csv; do
  corpus="$(mktemp -d)"
  cp fuzz/corpus/$t/* "$corpus"/
  log="build-fuzz/fuzz_$t.log"
  mkdir -p build-fuzz/artifacts/$t
  if ./build-fuzz/fuzz_$t "$corpus" -artifact_prefix=build-fuzz/artifacts/$t/ -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 >"$log" 2>&1; then
    result=ok
  else
    result=FAILED; status=1
  fi
  runs=$(grep -o 'Done [0-9]* runs' "$log" | grep -o '[0-9]*' || echo "?")
  echo "fuzz_$t: $result, $runs executions in ${seconds} s, corpus $(ls "$corpus" | wc -l) files (seed $(ls fuzz/corpus/$t | wc -l)); log $log"
  [ "$result" = ok ] || grep -m5 -E "ERROR|SUMMARY|deadly|crash" "$log" || true
  rm -rf "$corpus"
done
exit $status
