#!/usr/bin/env bash
# Whole-process figures for the benchmark of issue 15's acceptance list: a vehicle with 6 tanks,
# 3 slosh modes each, 200 beam elements, by /usr/bin/time over several runs (median wall time,
# largest peak RSS). The vehicle is the illustrative example (cases/vehicles/example.toml) with
# its elements per station interval raised to 16 (S-IC, 5 intervals), 15 (S-II, 4) and 15
# (S-IVB, 4): 200 elements, 6 tanks of 3 modes each.
#
# One flight time only: `slosh vehicle` has no flight-time (or fill) sweep yet, so the "over 50
# flight times" part of the benchmark cannot be measured; this script says so instead of
# inventing a figure. Each run solves the six tanks' m = 1 problems and the coupled system once.
# Usage: tools/bench_vehicle.sh [runs] [build dir] [preset]   (from the top of the tree, after
# building; preset default medium, the command's default)
# Environment: WARMUP=0 skips the warm-up run (default 1).
set -euo pipefail
runs=${1:-3}
build=${2:-build}
preset=${3:-medium}
slosh="$build/slosh"
[ -x "$slosh" ] || { echo "bench_vehicle: $slosh not found; build first" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/slosh-bench-vehicle.XXXXXX")
trap 'rm -rf "$work"' EXIT
root=$(pwd)

# The example with absolute case paths and the element counts above (its three `elements = 2`
# lines, in beam order).
awk -v root="$root/cases/" '
  /^case = "\.\.\// { sub(/"\.\.\//, "\"" root) }
  /^elements = / { n++; $0 = "elements = " (n == 1 ? 16 : 15) }
  { print }' cases/vehicles/example.toml >"$work/vehicle.toml"
elements=$("$slosh" vehicle --model "$work/vehicle.toml" --preset "$preset" --liquid frozen \
  --modes 1 | sed -n 's/^structure: [0-9]* nodes, \([0-9]*\) elements.*/\1/p')
tanks=$(grep -c '^\[\[tank\]\]' "$work/vehicle.toml")
[ "$elements" = 200 ] || { echo "bench_vehicle: the vehicle has $elements elements, not 200" >&2; exit 1; }

echo "slosh vehicle figures, $(date -u '+%Y-%m-%d %H:%M UTC'), host $(hostname), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg), $runs runs each (median wall, largest peak RSS)"
echo "vehicle: $tanks tanks, 3 slosh modes each, $elements beam elements, preset $preset"

# shellcheck source=tools/measure.sh
. "$(dirname "$0")/measure.sh"
for liquid in fem analog frozen all; do
  measure "vehicle, one flight time, --liquid $liquid" - \
    "$slosh" vehicle --model "$work/vehicle.toml" --preset "$preset" --liquid "$liquid" --modes 20
done
echo "50 flight times: not measured, slosh vehicle has no flight-time sweep yet (issue 15, build" \
     "item 'a fill or flight-time sweep')"
