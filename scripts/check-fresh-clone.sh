#!/usr/bin/env bash
# Clones this repository into a temporary folder and runs the README's first command there, the
# way a new user would; checks that the main job's output exists and is complete.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
git clone -q "$src" "$work/slosh"
cd "$work/slosh"
first=$(grep -m1 -o '^\./scripts/[a-z-]*\.sh' README.md)
[ -n "$first" ] || { echo "check-fresh-clone: no first command found in README.md" >&2; exit 1; }
echo "check-fresh-clone: running $first in $work/slosh"
bash "$first" > "$work/main-job.log" 2>&1 || { tail -30 "$work/main-job.log"; echo "check-fresh-clone: $first failed" >&2; exit 1; }
out=out/main-job/modes.txt
[ -s "$out" ] || { echo "check-fresh-clone: $out missing or empty" >&2; exit 1; }
# Complete: every requested mode (m = 0..3, n = 1..5) has a row, and no value is NaN.
rows=$(grep -cE '^ +[0-3] +[1-5] ' "$out" || true)
[ "$rows" -eq 20 ] || { echo "check-fresh-clone: $out has $rows mode rows, expected 20" >&2; exit 1; }
if grep -qi nan "$out"; then echo "check-fresh-clone: $out contains NaN" >&2; exit 1; fi
echo "check-fresh-clone: main job output complete ($rows mode rows)"
