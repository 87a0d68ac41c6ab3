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
dir=out/lwt-lo2-report
for f in report.html report.md data/sweep.csv data/comparison.csv data/table_rows.csv data/geometry_band.csv data/convergence.csv data/table_findings.csv figures/lambda.png; do
  [ -s "$dir/$f" ] || { echo "check-fresh-clone: $dir/$f missing or empty" >&2; exit 1; }
done
# Complete: one row per fill in the report's table and in the data, every figure inline.
fills=$(($(wc -l < "$dir/data/comparison.csv") - 1))
rows=$(grep -c "^<tr><td>" "$dir/report.html" || true)
images=$(grep -o "data:image/png;base64," "$dir/report.html" | wc -l)
[ "$fills" -ge 100 ] || { echo "check-fresh-clone: only $fills fills in the sweep" >&2; exit 1; }
[ "$images" -eq 13 ] || { echo "check-fresh-clone: $images inline images, expected 13" >&2; exit 1; }
[ "$rows" -ge "$fills" ] || { echo "check-fresh-clone: $rows table rows for $fills fills" >&2; exit 1; }
if grep -q "NaN" "$dir/data/sweep.csv"; then echo "check-fresh-clone: NaN in the sweep data" >&2; exit 1; fi
echo "check-fresh-clone: main job output complete ($fills fills, $images figures)"
