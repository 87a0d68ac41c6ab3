#!/usr/bin/env bash
# Whole-process figures for the benchmark of issue 15's acceptance list: a vehicle with 6 tanks,
# 3 slosh modes each, 200 beam elements, by /usr/bin/time over several runs (median wall time,
# largest peak RSS). The vehicle is the illustrative example (cases/vehicles/example.toml) with
# its elements per station interval raised to 16 (S-IC, 5 intervals), 15 (S-II, 4) and 15
# (S-IVB, 4): 200 elements, 6 tanks of 3 modes each.
#
# Then the flight sweep: 50 flight times (an INVENTED profile written here, in the trend of
# cases/vehicles/example-flight-invented.csv: times 0 s to 245 s in steps of 5 s, the axial
# acceleration rising linearly from 1.2 g0 to 3.9 g0, the S-IC tanks draining linearly from 95 %
# to 10 %, the upper stages at 95 %), every time re-solving the six tanks and the coupled system,
# with -j 1 and -j 2, for the coarse and the medium preset.
# Usage: tools/bench_vehicle.sh [runs] [build dir] [preset] [flight presets]   (from the top of
# the tree, after building; preset default medium, the command's default, for the one-time runs;
# flight presets default "coarse medium")
# Environment: WARMUP=0 skips the warm-up run (default 1); FLIGHT_ONLY=1 skips the one-time
# runs; FLIGHT_JOBS the -j values of the flight runs, in order (default "1 2").
set -euo pipefail
runs=${1:-3}
build=${2:-build}
preset=${3:-medium}
flight_presets=${4:-coarse medium}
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
  [ "${FLIGHT_ONLY:-0}" = 1 ] && break
  measure "vehicle, one flight time, --liquid $liquid" - \
    "$slosh" vehicle --model "$work/vehicle.toml" --preset "$preset" --liquid "$liquid" --modes 20
done

# The 50-time profile (invented, see the header), with the example's tank names.
awk 'BEGIN {
  printf "time_s,axial_acceleration_g0,S-IC RP-1:fill_percent,S-IC LOX:fill_percent,"
  print "S-II LOX:fill_percent,S-II LH2:fill_percent,S-IVB LOX:fill_percent,S-IVB LH2:fill_percent"
  for (i = 0; i < 50; i++) {
    f = i / 49
    printf "%d,%.4f,%.3f,%.3f,95,95,95,95\n", 5 * i, 1.2 + 2.7 * f, 95 - 85 * f, 95 - 85 * f
  }
}' >"$work/flight.csv"
times=$(($(wc -l <"$work/flight.csv") - 1))
for p in $flight_presets; do
  for j in ${FLIGHT_JOBS:-1 2}; do
    measure "vehicle, $times flight times, $p, --liquid fem, -j $j" - \
      "$slosh" vehicle --model "$work/vehicle.toml" --profile "$work/flight.csv" --preset "$p" \
      --liquid fem --modes 20 -j "$j"
  done
done
