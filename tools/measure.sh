# Sourced by the tools/bench_*.sh scripts: whole-process figures by /usr/bin/time over several
# runs (median wall time, largest peak RSS). Needs $runs and $work set by the caller.
[ -x /usr/bin/time ] || { echo "bench: needs /usr/bin/time (Debian package time)" >&2; exit 2; }

# measure NAME TARGET_S COMMAND...: runs COMMAND `runs` times after one warm-up run; TARGET_S "-"
# for none.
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
  printf '%-52s wall %8.3f s (min %.3f s, max %.3f s), peak %7.1f MiB' \
    "$name" "$median" "$lo" "$hi" "$(echo "$rss" | awk '{ print $1 / 1024 }')"
  if [ "$target" = - ]; then
    printf '\n'
  else
    printf ', target %s s: %s\n' "$target" \
      "$(awk -v a="$median" -v b="$target" 'BEGIN { print (a < b) ? "met" : "not met" }')"
  fi
}

