#!/usr/bin/env bash
# Command 2: sets up what is missing, builds StarBench with the CI preset (warnings are
# errors) and runs the whole ctest suite. A second run reuses the packages, Qwt and the
# build, and rebuilds only what changed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"

bash "$here/setup-deps.sh"
cd "$root"
echo "[build] CI build in build/ci"
cmake --preset ci > /dev/null
cmake --build --preset ci
echo "[test] running the test suite"
ctest --preset ci -j "$(nproc)"
