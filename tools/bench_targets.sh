#!/usr/bin/env bash
# Whole-process figures against the issue 17 acceptance targets, by /usr/bin/time over several
# runs (median wall time, largest peak RSS):
#   - slosh report on LWT LO2 (with its error estimates), -j 2          target: under 10 s
#   - LWT LO2 sweep of every table row, -j 2 (default and coarse preset) target: under 5 s
#   - flat cylinder h/R = 1, first 10 m = 1 modes at 1e-8 (--tol 1e-8, and the fixed P4 mesh
#     that reaches 1e-8 against the exact roots, as scripts/bench-vs-freefem.sh finds it)
#                                                                        target: under 0.15 s
# The targets are for a quiet two-core machine: the load average printed first says how quiet
# this one was.
# Usage: tools/bench_targets.sh [runs] [build dir]   (from the top of the tree, after building)
# Environment: WARMUP=0 skips the warm-up run of each command (default 1); CYLINDER_1E8
# ("order:size ...", default "4:0.02 5:0.045") the fixed cylinder meshes.
set -euo pipefail
runs=${1:-5}
build=${2:-build}
slosh="$build/slosh"
[ -x "$slosh" ] || { echo "bench_targets: $slosh not found; build first" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/slosh-bench-targets.XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "slosh whole-process figures, $(date -u '+%Y-%m-%d %H:%M UTC'), host $(hostname), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg), $runs runs each (median wall, largest peak RSS)"

# shellcheck source=tools/measure.sh
. "$(dirname "$0")/measure.sh"

measure "report LWT LO2, -j 2" 10 "$slosh" report --case cases/et-lwt-lo2.toml -j 2 -q -o "$work/out"
# --table-rows runs the report's preset (coarse: estimates under the table's printed digits)
# unless --preset says otherwise; medium, the default of other sweeps, for comparison.
measure "sweep LWT LO2, every table row, -j 2" 5 \
  "$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows -j 2 -q -o "$work/out.csv"
measure "sweep LWT LO2, every table row, --preset medium, -j 2" 5 \
  "$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows --preset medium -j 2 -q -o "$work/out.csv"
measure "modes cylinder h/R = 1, 10 modes, --tol 1e-8" 0.15 \
  "$slosh" modes --case cases/cylinder-flat.toml --fill "1 m" --orders 1 --modes 10 --tol 1e-8
# The fixed meshes: at these relative surface sizes P4 and P5 are the coarsest of
# scripts/bench-vs-freefem.sh's sequence whose 10 modes are within 1e-8 of the exact roots
# (6.9e-10 and 3.5e-9; see docs/verification.md).
for order_size in ${CYLINDER_1E8:-4:0.02 5:0.045}; do
  order=${order_size%%:*} size=${order_size##*:}
  measure "modes cylinder h/R = 1, 10 modes, P$order size $size" 0.15 \
    "$slosh" modes --case cases/cylinder-flat.toml --fill "1 m" --orders 1 --modes 10 \
    --element-order "$order" --mesh-size "$size"
done
