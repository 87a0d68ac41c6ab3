#!/usr/bin/env bash
# Whole-process figures against the issue 17 acceptance targets, by /usr/bin/time over several
# runs (median wall time, largest peak RSS):
#   - slosh report on LWT LO2 (with its error estimates), -j 2          target: under 10 s
#   - LWT LO2 sweep of every table row, -j 2                             target: under 5 s
#   - flat cylinder h/R = 1, first 10 m = 1 modes at 1e-8 (--tol 1e-8, and the fixed P4 mesh
#     that reaches 1e-8 against the exact roots, as scripts/bench-vs-freefem.sh finds it)
#                                                                        target: under 0.15 s
# The targets are for a quiet two-core machine: the load average printed first says how quiet
# this one was.
# Usage: tools/bench_targets.sh [runs] [build dir]   (from the top of the tree, after building)
# Environment: WARMUP=0 skips the warm-up run of each command (default 1).
set -euo pipefail
runs=${1:-5}
build=${2:-build}
slosh="$build/slosh"
[ -x "$slosh" ] || { echo "bench_targets: $slosh not found; build first" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench_targets: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/slosh-bench-targets.XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "slosh whole-process figures, $(date -u '+%Y-%m-%d %H:%M UTC'), host $(hostname), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg), $runs runs each (median wall, largest peak RSS)"

# measure NAME TARGET_S COMMAND...: runs COMMAND `runs` times after one warm-up run.
measure() {
  local name=$1 target=$2
  shift 2
  if [ "${WARMUP:-1}" != 0 ]; then
    "$@" >/dev/null 2>&1 || { echo "$name: the command failed: $*" >&2; exit 1; }
  fi
  local walls=() rss=0
  for ((k = 0; k < runs; k++)); do
    rm -rf "$work/out"
    /usr/bin/time -f "%e %M" -o "$work/time" "$@" >/dev/null 2>&1 ||
      { echo "$name: the command failed: $*" >&2; exit 1; }
    read -r w m < <(tail -1 "$work/time")
    walls+=("$w")
    ((m > rss)) && rss=$m
  done
  local median
  median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }')
  local lo hi
  lo=$(printf '%s\n' "${walls[@]}" | sort -g | head -1)
  hi=$(printf '%s\n' "${walls[@]}" | sort -g | tail -1)
  printf '%-52s wall %8.3f s (min %.3f s, max %.3f s), peak %7.1f MiB, target %s s: %s\n' \
    "$name" "$median" "$lo" "$hi" "$(echo "$rss" | awk '{ print $1 / 1024 }')" "$target" \
    "$(awk -v a="$median" -v b="$target" 'BEGIN { print (a < b) ? "met" : "not met" }')"
}

measure "report LWT LO2, -j 2" 10 "$slosh" report --case cases/et-lwt-lo2.toml -j 2 -q -o "$work/out"
measure "sweep LWT LO2, every table row, -j 2" 5 \
  "$slosh" sweep --case cases/et-lwt-lo2.toml --table-rows -j 2 -q -o "$work/out.csv"
measure "modes cylinder h/R = 1, 10 modes, --tol 1e-8" 0.15 \
  "$slosh" modes --case cases/cylinder-flat.toml --fill "1 m" --orders 1 --modes 10 --tol 1e-8
# The fixed mesh: P4 at this relative surface size is the coarsest of scripts/bench-vs-freefem.sh's
# sequence whose 10 modes are within 1e-8 of the exact roots (see docs/verification.md).
cylinder_1e8_size=${CYLINDER_1E8_SIZE:-0.02}
measure "modes cylinder h/R = 1, 10 modes, P4 size $cylinder_1e8_size" 0.15 \
  "$slosh" modes --case cases/cylinder-flat.toml --fill "1 m" --orders 1 --modes 10 \
  --element-order 4 --mesh-size "$cylinder_1e8_size"
