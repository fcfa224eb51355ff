#!/usr/bin/env bash
# Command 2: sets up what is missing, builds StarBench with the CI preset (gcc, warnings
# are errors) and runs the whole ctest suite; builds it again with clang, AddressSanitizer
# and UndefinedBehaviorSanitizer (preset asan, -O1) and runs the whole suite under them;
# then fuzzes every parser for a short time with the libFuzzer targets of that same build
# (installer/fuzz.sh; the seed corpora first, so the inputs of past findings are a
# regression check). A second run reuses the packages, Qwt and the builds (ccache), and
# rebuilds only what changed.
#
# Environment:
#   STARBENCH_CHECKS        which of "ci asan fuzz" to run (default all three)
#   STARBENCH_FUZZ_SECONDS  how long each fuzz target runs (default 20)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
checks=" ${STARBENCH_CHECKS:-ci asan fuzz} "
fuzz_seconds="${STARBENCH_FUZZ_SECONDS:-20}"

bash "$here/setup-deps.sh"
cd "$root"
if [[ "$checks" == *" ci "* ]]; then
  echo "[build] CI build in build/ci"
  cmake --preset ci > /dev/null
  cmake --build --preset ci
  echo "[test] running the test suite"
  ctest --preset ci -j "$(nproc)"
fi
if [[ "$checks" == *" asan "* ]]; then
  echo "[build] sanitizer build in build/asan"
  cmake --preset asan > /dev/null
  cmake --build --preset asan
  echo "[test] running the test suite under ASan + UBSan"
  ctest --preset asan -j "$(nproc)"
fi
if [[ "$checks" == *" fuzz "* ]]; then
  echo "[fuzz] every parser for ${fuzz_seconds} s"
  bash "$here/fuzz.sh" "$fuzz_seconds"
fi
