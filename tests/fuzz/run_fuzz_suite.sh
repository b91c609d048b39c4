#!/usr/bin/env bash
# The suite's fuzz stage (ctest -L fuzz): configures and builds the libFuzzer
# targets with clang-14 in BUILD (-DCOGRASP_FUZZ=ON: those targets only), replays
# every regression input of tests/fuzz/<target>/regressions, then runs each
# target a fixed number of iterations from its seed corpus (-runs=N -seed=1).
#   tests/fuzz/run_fuzz_suite.sh BUILD [TARGET ...]
# Environment: COGRASP_FUZZ_RUNS (iterations per target, default 3000).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:?usage: run_fuzz_suite.sh BUILD [TARGET ...]}"; shift
runs="${COGRASP_FUZZ_RUNS:-3000}"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_trial fuzz_experiment fuzz_hand fuzz_object fuzz_task
                                     fuzz_quality_input fuzz_mesh fuzz_convert)
jobs="${COGRASP_FUZZ_JOBS:-2}"

start=$(date +%s)
bash "$root/launch_scripts/setup.sh" --fuzz --no-build
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
    -DCOGRASP_FUZZ=ON -DCOGRASP_BUILD_BENCHMARKS=OFF >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log" >&2; exit 1; }
fi
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >"$build.build.log" 2>&1 ||
  { tail -50 "$build.build.log" >&2; exit 1; }
echo "fuzz: built ${#targets[@]} target(s) in $(( $(date +%s) - start )) s" >&2

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/$t"
  # Debian's libassimp 5 leaks in some importers on malformed files (found by
  # fuzz_mesh; the stack is inside libassimp.so): leak checks off there only.
  extra=()
  [ "$t" = fuzz_mesh ] && extra=(-detect_leaks=0)
  # Regressions: each input once (libFuzzer runs the files it is given).
  regressions=("$here/$t/regressions"/*)
  if [ -e "${regressions[0]}" ]; then
    if ! "$bin" -rss_limit_mb=2048 -malloc_limit_mb=1024 "${regressions[@]}" \
        >"$work/$t.regressions.log" 2>&1; then
      echo "fuzz: $t: a regression input fails again:" >&2
      tail -40 "$work/$t.regressions.log" >&2
      failed=1
      continue
    fi
  fi
  # Fixed iterations from a copy of the seed corpus (the source tree stays as it is).
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  cp "$here/$t/corpus/"* "$work/$t/corpus/"
  t0=$(date +%s)
  if "$bin" "${extra[@]}" -runs="$runs" -seed=1 -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=30 \
      -artifact_prefix="$work/$t/artifacts/" "$work/$t/corpus" >"$work/$t.log" 2>&1; then
    echo "fuzz: $t: $runs runs clean in $(( $(date +%s) - t0 )) s (${#regressions[@]} regression file(s))" >&2
  else
    echo "fuzz: $t: FINDING (keep the input in tests/fuzz/$t/regressions once fixed):" >&2
    tail -60 "$work/$t.log" >&2
    ls "$work/$t/artifacts" >&2
    for a in "$work/$t/artifacts"/*; do
      [ -f "$a" ] && base64 -w0 "$a" >&2 && echo >&2
    done
    failed=1
  fi
done
echo "fuzz: stage took $(( $(date +%s) - start )) s" >&2
exit $failed
