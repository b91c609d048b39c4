#!/usr/bin/env bash
# A long libFuzzer campaign on one target (tests/fuzz/README.md):
#
#   launch_scripts/fuzz.sh TARGET SECONDS [-- LIBFUZZER_OPTIONS...]
#
# TARGET: fuzz_trial fuzz_experiment fuzz_hand fuzz_object fuzz_task
#         fuzz_quality_input fuzz_mesh fuzz_convert fuzz_hypotheses
# Builds the clang libFuzzer tree (COGRASP_FUZZ_BUILD, default build-fuzz/) when
# needed, grows a persistent corpus there (seeded from tests/fuzz/TARGET/corpus)
# and leaves crashing inputs in COGRASP_FUZZ_BUILD/artifacts/TARGET/. Once fixed,
# copy each into tests/fuzz/TARGET/regressions/ (the suite replays them).
# Environment: COGRASP_FUZZ_JOBS (parallel fuzzing jobs, default 1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -lt 2 ]; then sed -n '2,13p' "$0" >&2; exit 2; fi
target="$1" seconds="$2"; shift 2
[ "${1:-}" = "--" ] && shift
if [ ! -f "$root/tests/fuzz/$target.cc" ]; then
  echo "fuzz.sh: no target $target (tests/fuzz/$target.cc)" >&2; exit 2
fi
build="${COGRASP_FUZZ_BUILD:-$root/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
    -DCOGRASP_FUZZ=ON -DCOGRASP_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" -j"$(nproc)" --target "$target"
corpus="$build/corpus/$target" artifacts="$build/artifacts/$target"
mkdir -p "$corpus" "$artifacts"
cp -n "$root/tests/fuzz/$target/corpus/"* "$corpus/" 2>/dev/null || true
jobs="${COGRASP_FUZZ_JOBS:-1}"
echo "fuzz.sh: $target for $seconds s, corpus $corpus, crashes in $artifacts" >&2
exec "$build/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 \
  -malloc_limit_mb=1024 -timeout=30 -jobs="$jobs" -workers="$jobs" \
  -artifact_prefix="$artifacts/" "$@" "$corpus"
