#!/usr/bin/env bash
# The whole test suite, in three stages, each printing the seconds elapsed so far:
#   1. setup.sh --tests: packages and the Release build of every target into build/;
#   2. every ctest test of build/ (labels unit, integration, dds, faults, browser, python);
#   3. the unit tests built with ASan+UBSan into build-asan/ and run.
# The libFuzzer stage (tests/fuzz/run_fuzz_suite.sh BUILD TARGET...) runs by hand.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"

bash "$root/launch_scripts/setup.sh" --tests
echo "== Release build: all tests (${SECONDS} s so far)" >&2
ctest --test-dir "$root/build" --output-on-failure -j"$jobs" --timeout 900

echo "== ASan+UBSan build: unit tests (${SECONDS} s so far)" >&2
# Debug keeps assertions (Eigen's index checks among them); -O1 -g1 is the usual
# sanitizer setting: it compiles in about 60 % of the time of -O2 -g and the
# tests run as fast.
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DCOGRASP_SANITIZE=ON -DCOGRASP_BUILD_DDS=OFF -DCOGRASP_BUILD_BENCHMARKS=OFF \
  -DCOGRASP_BUILD_PYTHON=OFF -DCOGRASP_BUILD_VIEWER=OFF >/dev/null
cmake --build "$root/build-asan" -j"$jobs" --target cograsp_unit_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" -L unit --output-on-failure -j"$jobs" --timeout 900

echo "== all tests passed in ${SECONDS} s" >&2
