#!/bin/sh
# Cost of accuracy on request (issue 10): unknowns and whole-process time of `--tol 1e-6` and
# `--tol 1e-8` on the half-full sphere, and of a full LWT LO2 table sweep at `--tol 1e-6`.
# Times come from farm-bench (median of several runs); unknowns from the commands' own output.
# Usage: tools/bench_tolerance.sh [runs]   (from the top of the tree, after building)
set -eu
runs=${1:-3}
slosh=./build/slosh
for tol in 1e-6 1e-8; do
    echo "== half-full sphere (cases/sphere.toml, fill 0 m), --tol $tol"
    "$slosh" modes --case cases/sphere.toml --fill "0 m" --modes 3 --tol "$tol" | grep -E 'unknowns|tolerance'
    farm-bench -n "$runs" --timeout 1800 -- "$slosh" modes --case cases/sphere.toml --fill "0 m" --modes 3 --tol "$tol"
done
echo "== LWT LO2 full table sweep (cases/et-lwt-lo2.toml --table-rows), --tol 1e-6"
"$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows --modes 3 --tol 1e-6 -q --columns surface_height_in,unknowns \
    | awk -F, 'NR > 1 { n++; s += $2; if ($2 > m) m = $2 } END { printf "%d fills, unknowns per fill: mean %.0f, largest %d\n", n, s / n, m }'
farm-bench -n "$runs" --timeout 3600 -- "$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows --modes 3 --tol 1e-6 -q -o "${TMPDIR:-/tmp}/slosh-bench-lwt-lo2.csv"
