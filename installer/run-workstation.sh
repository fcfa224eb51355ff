#!/usr/bin/env bash
# Command 1: sets up what is missing, builds StarBench (release) and starts it on the
# simulated bench. With a display it opens the workstation window; without one it runs
# `starbench --headless` (a short acceptance test recorded as a session, with its HTML
# report beside it) and prints the results table and both paths.
# Extra arguments go to starbench (e.g. --seed 7, or --headless with a display).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"

bash "$here/setup-deps.sh"
cd "$root"
echo "[build] release build in build/release"
cmake --preset release > build-release-configure.log 2>&1 || { cat build-release-configure.log; exit 1; }
rm -f build-release-configure.log
cmake --build --preset release -- -k 0 | grep -vE '^\[[0-9]+/[0-9]+\]' || true
[ -x build/release/bin/starbench ] || { echo "[build] ERROR: build/release/bin/starbench was not built" >&2; exit 1; }

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "[run] opening the StarBench workstation on the simulated bench"
  exec build/release/bin/starbench "$@"
fi
echo "[run] no display: running a short acceptance test headless on the simulated bench"
exec build/release/bin/starbench --headless "$@"
