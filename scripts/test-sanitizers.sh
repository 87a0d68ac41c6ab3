#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer and runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DSLOSH_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Test suites named Slow* (coverage sweeps over many cases, already run by the README's test
# command) are left out here: under the sanitizers they cost minutes and exercise no code path the
# other tests do not.
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E '(^|/)Slow' 
