#!/usr/bin/env bash
# The cost of one LSFE step and the peak memory of a run and of its analysis as the plan
# grows: `starbench run lsfe` on the simulated bench (virtual clock) at each size, timed
# with /usr/bin/time. Prints one row per size: positions, captures, run wall time, wall
# time per step, the closing analysis's wall time, the process's CPU time (user + system,
# run and analysis; on a shared machine the steadier figure) per step, and the peak RSS
# of the run (which includes the closing analysis).
#
# usage: tests/bench/lsfe_scaling.sh [STARBENCH] [SIZES...]
#        (default build/ci/bin/starbench; sizes 5000 20000 80000 200000)
# LSFE_SCALING_KEEP=DIR keeps each session there (lsfe-N.starbench), to time
# `starbench analyze` on it afterwards.
set -euo pipefail
starbench="${1:-build/ci/bin/starbench}"
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(5000 20000 80000 200000)
captures=20
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '%10s %10s %10s %12s %12s %12s %12s\n' positions captures "run s" "ms/step" "analysis s" "CPU ms/step" \
  "peak RSS MB"
for n in "${sizes[@]}"; do
  out="$work/lsfe-$n.starbench"
  /usr/bin/time -f '%e %M %U %S' -o "$work/time" "$starbench" run lsfe --param lsfe.positions="$n" \
    --param lsfe.captures=$captures --out "$out" > "$work/log" 2>&1 || true
  read -r wall_s rss_kb user_s sys_s < "$work/time"
  run_s=$(sed -n 's/.*wall time \([0-9.]*\) s.*/\1/p' "$work/log" | tail -1)
  analysis_s=$(sed -n 's/.*analysis \([0-9.]*\) s).*/\1/p' "$work/log" | tail -1)
  per_step=$(awk -v s="${run_s:-0}" -v n="$n" 'BEGIN { printf "%.3f", 1000 * s / n }')
  cpu_step=$(awk -v u="$user_s" -v s="$sys_s" -v n="$n" 'BEGIN { printf "%.3f", 1000 * (u + s) / n }')
  printf '%10d %10d %10s %12s %12s %12s %12d\n' "$n" "$((n * captures))" "${run_s:-?}" "$per_step" \
    "${analysis_s:-?}" "$cpu_step" "$((rss_kb / 1024))"
  if [ -n "${LSFE_SCALING_KEEP:-}" ]; then
    mkdir -p "$LSFE_SCALING_KEEP"
    mv "$out" "$LSFE_SCALING_KEEP/"
  fi
  rm -f "$out" "$out"-*
done
