#!/usr/bin/env bash
# The whole test suite, printing the seconds elapsed at each stage:
#   1. setup.sh --tests --fuzz --no-build: packages;
#   2. the three builds at once: the Release tree in build/ (setup.sh --tests
#      --no-unit-tests --no-benchmarks --unity: the programs, the Python module, the viewer
#      and every test that is not a unit test) at normal priority, and at the
#      lowest CPU priority the clang-14 ASan+UBSan tree in build-asan/ (the unit
#      tests and the programs of the asan_dds cases below) and the fuzz stage's clang-14
#      libFuzzer tree (4.): the two instrumented builds take the CPU the Release
#      build leaves idle (links, fastddsgen, npm ci) and then the CPU the
#      process-level tests of 3. leave idle while they wait on DDS;
#   3. every ctest test of build/ (labels integration, dds, faults, browser, python);
#   4. the unit tests of build-asan/ (ctest -L unit): each unit test runs once,
#      there, the DDS ones included; then, in build-asan/ too, a short set of
#      process-level DDS tests whose agents, referees and peers are all
#      instrumented (the asan_dds cases below);
#   5. the fuzz stage (tests/fuzz/run_fuzz_suite.sh): the libFuzzer targets,
#      built in build-fuzz-suite/ from the reader sources they reach only, run
#      beside the other stages; its report is printed once stage 4 is done.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"

bash "$root/launch_scripts/setup.sh" --tests --fuzz --no-build
echo "== builds: Release, and beside it ASan+UBSan and libFuzzer (${SECONDS} s so far)" >&2
# Debug keeps assertions (Eigen's index checks among them); -O1 -g1 is the usual
# sanitizer setting: it compiles in about 60 % of the time of -O2 -g and the
# tests run as fast. COGRASP_UNITY_BUILD: the libraries' sources compiled in
# batches, here as in the Release tree (docs/build_speed.md). clang-14 (installed
# for the fuzz stage) compiles this tree in less CPU time than GCC
# (docs/build_speed.md); the Release tree stays GCC, so our code builds under
# -Werror with both compilers. A tree configured with another compiler is
# configured afresh (CMake keeps a tree's first compiler).
if [ -f "$root/build-asan/CMakeCache.txt" ] &&
   ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++-14$' "$root/build-asan/CMakeCache.txt"; then
  rm -rf "$root/build-asan"
fi
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" \
  -DCOGRASP_UNITY_BUILD=ON -DCOGRASP_SANITIZE=ON -DCOGRASP_BUILD_DDS=ON -DCOGRASP_BUILD_BENCHMARKS=OFF \
  -DCOGRASP_BUILD_PYTHON=OFF -DCOGRASP_BUILD_VIEWER=OFF >/dev/null
asan_log="$root/build-asan/build.log"
nice -n 19 cmake --build "$root/build-asan" -j"$jobs" --target cograsp_unit_tests cograsp_sanitizer_dds \
  >"$asan_log" 2>&1 &
asan_build=$!
fuzz_log="$root/build-fuzz-suite.log"
nice -n 19 bash "$root/tests/fuzz/run_fuzz_suite.sh" "$root/build-fuzz-suite" >"$fuzz_log" 2>&1 &
fuzz_stage=$!
release=0
bash "$root/launch_scripts/setup.sh" --tests --fuzz --no-unit-tests --no-benchmarks --unity || release=$?
if [ "$release" != 0 ]; then
  echo "== Release build failed (${SECONDS} s)" >&2
  wait "$asan_build" "$fuzz_stage" || true
  exit 1
fi
echo "== Release tests, beside the ASan+UBSan build (${SECONDS} s so far)" >&2
ctest --test-dir "$root/build" --output-on-failure -j"$jobs" --timeout 900 || release=$?
asan=0
wait "$asan_build" || asan=$?
if [ "$asan" != 0 ]; then
  tail -50 "$asan_log" >&2
  echo "== ASan+UBSan build failed (${SECONDS} s)" >&2
  wait "$fuzz_stage" || true
  exit 1
fi

echo "== ASan+UBSan unit tests (${SECONDS} s so far)" >&2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" -L unit --output-on-failure -j"$jobs" --timeout 900 || asan=$?
# Process-level DDS under ASan+UBSan: a killed peer, a two-agent trial against
# cograsp-plan, bad inputs and hostile samples. A sanitizer report in any child
# process aborts it, and the test sees the failed process or trial.
asan_dds='^(DdsLiveliness\.KilledAgentIsDetectedAndNamed|DdsTrial\.TwoAgentsGiveTheSameAnswerAsOneProcess|DdsTrial\.BadInputsFailClearlyWithoutHanging|HostileInput\..*)$'
# new_delete_type_mismatch=0: Debian's Fast DDS 2.9.1 frees an object with a
# sized delete of the wrong size inside RTPSReader::~RTPSReader (libfastrtps, not
# instrumented, reached from every DataReader's deletion); every other ASan check
# stays on, and the unit tests above keep this one too.
echo "== ASan+UBSan process-level DDS tests (${SECONDS} s so far)" >&2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0 \
  LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" -R "$asan_dds" --output-on-failure -j"$jobs" --timeout 900 || asan=$?

echo "== fuzz stage (${SECONDS} s so far)" >&2
fuzz=0
wait "$fuzz_stage" || fuzz=$?
cat "$fuzz_log" >&2

if [ "$release" != 0 ] || [ "$asan" != 0 ] || [ "$fuzz" != 0 ]; then
  echo "== tests failed: Release stage exit $release, ASan+UBSan stage exit $asan," \
       "fuzz stage exit $fuzz (${SECONDS} s)" >&2
  exit 1
fi
echo "== all tests passed in ${SECONDS} s" >&2
