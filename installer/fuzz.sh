#!/usr/bin/env bash
# Fuzzes every parser: builds the libFuzzer targets in the sanitizer build (clang, ASan +
# UBSan; preset "asan", build/asan, target fuzz_targets: only what they link, or nothing
# when the whole asan build is there) and runs each for SECONDS (default 60), $(nproc) at
# a time. Each target starts from its seed corpus (tests/fuzz/corpus/<target>, so the
# inputs of past findings are run first) and keeps what it learns in
# build/asan/fuzz-work/corpus/<target>. A finding (crash, sanitizer report, uncaught
# exception, an input taking over 10 s, over 2 GB of memory) is saved as
# build/asan/fuzz-work/findings/<target>-* with libFuzzer's log in
# build/asan/fuzz-work/logs/<target>.log, and the script fails. At the end one line per
# target: executions, exec/s and coverage (libFuzzer's cov: and ft:).
#
#   installer/fuzz.sh [SECONDS] [TARGET...]      e.g. installer/fuzz.sh 600 session_file
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
cd "$root"

seconds="${1:-60}"
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: installer/fuzz.sh [SECONDS] [TARGET...]" >&2; exit 2; }
shift || true

echo "[fuzz] libFuzzer targets of the sanitizer build in build/asan"
cmake --preset asan > /dev/null
cmake --build --preset asan --target fuzz_targets

programs="$root/build/asan/fuzz"
build="$root/build/asan/fuzz-work"
mkdir -p "$build/corpus" "$build/findings" "$build/logs"
if [ $# -gt 0 ]; then
  targets=("$@")
else
  targets=()
  for program in "$programs"/*_fuzz; do
    name="$(basename "$program")"
    targets+=("${name%_fuzz}")
  done
fi

run_one() {
  local target="$1" seconds="$2" root="$3" build="$4" programs="$5"
  local work="$build/corpus/$target"
  mkdir -p "$work"
  rm -f "$build/findings/$target"-*
  # libFuzzer writes what it finds to the first folder; the seeds are only read.
  if UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
     ASAN_OPTIONS="detect_leaks=1" \
     LSAN_OPTIONS="suppressions=$root/tests/asan/lsan.supp:print_suppressions=0" \
     "$programs/${target}_fuzz" "$work" "$root/tests/fuzz/corpus/$target" \
       -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
       -artifact_prefix="$build/findings/$target-" -print_final_stats=1 \
       > "$build/logs/$target.log" 2>&1; then
    echo "[fuzz] $target: ok"
  else
    echo "[fuzz] $target: FINDING (log: build/asan/fuzz-work/logs/$target.log)"
    grep -m 3 -E "ERROR: |runtime error:|terminate called|uncaught|Test unit written" "$build/logs/$target.log" | sed 's/^/[fuzz]   /'
    return 1
  fi
}
export -f run_one

echo "[fuzz] ${#targets[@]} targets, ${seconds} s each, $(nproc) at a time"
status=0
printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} bash -c 'run_one "$@"' _ {} "$seconds" "$root" "$build" "$programs" || status=1

echo "[fuzz] target               executions    exec/s   cov     ft   corpus"
for target in "${targets[@]}"; do
  log="$build/logs/$target.log"
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | awk '{print $2}' | tail -n 1 || true)
  speed=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | awk '{print $2}' | tail -n 1 || true)
  last=$(grep -E '^#[0-9]+.* cov: ' "$log" | tail -n 1 || true)
  cov=$(grep -oE 'cov: [0-9]+' <<< "$last" | awk '{print $2}' || true)
  ft=$(grep -oE 'ft: [0-9]+' <<< "$last" | awk '{print $2}' || true)
  corp=$(grep -oE 'corp: [0-9]+/[0-9a-zA-Z]+' <<< "$last" | awk '{print $2}' || true)
  printf '[fuzz] %-20s %10s %9s %5s %6s   %s\n' "$target" "${runs:--}" "${speed:--}" "${cov:--}" "${ft:--}" "${corp:--}"
done
[ "$status" -eq 0 ] && echo "[fuzz] no findings" || echo "[fuzz] FINDINGS: see build/asan/fuzz-work/findings/ and logs/"
exit "$status"
