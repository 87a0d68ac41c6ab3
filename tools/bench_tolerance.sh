#!/usr/bin/env bash
# Cost of accuracy on request (issue 10): unknowns and whole-process time of `--tol 1e-6` and
# `--tol 1e-8` on the half-full sphere, and of a full LWT LO2 table sweep at `--tol 1e-6`.
# Times by /usr/bin/time (median of several runs, tools/measure.sh); unknowns from the commands'
# own output.
# Usage: tools/bench_tolerance.sh [runs] [build dir]   (from the top of the tree, after building)
set -euo pipefail
runs=${1:-3}
build=${2:-build}
slosh="$build/slosh"
[ -x "$slosh" ] || { echo "bench_tolerance: $slosh not found; build first" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/slosh-bench-tolerance.XXXXXX")
trap 'rm -rf "$work"' EXIT
# shellcheck source=tools/measure.sh
. "$(dirname "$0")/measure.sh"
echo "slosh whole-process figures, $(date -u '+%Y-%m-%d %H:%M UTC'), host $(hostname), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg), $runs runs each (median wall, largest peak RSS)"
for tol in 1e-6 1e-8; do
  echo "== half-full sphere (cases/sphere.toml, fill 0 m), --tol $tol"
  "$slosh" modes --case cases/sphere.toml --fill "0 m" --modes 3 --tol "$tol" | grep -E 'unknowns|tolerance'
  measure "modes half-full sphere, 3 modes, --tol $tol" - \
    "$slosh" modes --case cases/sphere.toml --fill "0 m" --modes 3 --tol "$tol"
done
echo "== LWT LO2 full table sweep (cases/et-lwt-lo2.toml --table-rows), --tol 1e-6"
"$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows --modes 3 --tol 1e-6 -q --columns surface_height_in,unknowns |
  awk -F, 'NR > 1 { n++; s += $2; if ($2 > m) m = $2 } END { printf "%d fills, unknowns per fill: mean %.0f, largest %d\n", n, s / n, m }'
measure "sweep LWT LO2, every table row, --tol 1e-6, -j 2" - \
  "$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows --modes 3 --tol 1e-6 -j 2 -q -o "$work/out.csv"
