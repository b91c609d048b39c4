#!/usr/bin/env bash
# The suite's fuzz stage (a stage of launch_scripts/run_tests.sh): configures and
# builds the libFuzzer targets with clang-14 in BUILD (-DCOGRASP_FUZZ=ON: those
# targets only, each from only the sources its reader reaches; -O0 unless
# COGRASP_FUZZ_OPT says otherwise), replays every regression input of
# tests/fuzz/<target>/regressions, then runs each target a fixed number of
# iterations from a copy of its seed corpus (-runs=N -seed=1). Any crash, leak,
# sanitizer report, out-of-memory or slow input (-timeout) fails the stage.
#   tests/fuzz/run_fuzz_suite.sh BUILD [TARGET ...]
# Environment: COGRASP_FUZZ_RUNS (iterations per target; default 2000, and 300
# for fuzz_hand and fuzz_object, whose every input loads URDFs or meshes and
# builds the object model: 4-10 runs a second at -O0 on a loaded machine),
# COGRASP_FUZZ_JOBS (build jobs, default 2), COGRASP_FUZZ_OPT (default -O0).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:?usage: run_fuzz_suite.sh BUILD [TARGET ...]}"; shift
runs_of() {
  if [ -n "${COGRASP_FUZZ_RUNS:-}" ]; then echo "$COGRASP_FUZZ_RUNS"; return; fi
  case "$1" in fuzz_hand | fuzz_object) echo 300 ;; *) echo 2000 ;; esac
}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_trial fuzz_experiment fuzz_hand fuzz_object fuzz_task
                                     fuzz_quality_input fuzz_mesh fuzz_convert)
jobs="${COGRASP_FUZZ_JOBS:-2}"
opt="${COGRASP_FUZZ_OPT:--O0}"

start=$(date +%s)
bash "$root/launch_scripts/setup.sh" --fuzz --no-build
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
  -DCOGRASP_FUZZ=ON -DCOGRASP_FUZZ_OPT="$opt" -DCOGRASP_UNITY_BUILD=ON -DCOGRASP_BUILD_BENCHMARKS=OFF \
  -DCOGRASP_BUILD_PYTHON=OFF -DCOGRASP_BUILD_VIEWER=OFF >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >"$build.build.log" 2>&1 ||
  { tail -50 "$build.build.log" >&2; exit 1; }
echo "fuzz: built ${#targets[@]} target(s) in $(( $(date +%s) - start )) s" >&2

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/$t"
  # Leaks inside Debian's libassimp (its importers on malformed files; the
  # whole stack is in libassimp.so) are suppressed; ours are still reported.
  export LSAN_OPTIONS="suppressions=$here/lsan_fuzz.supp:print_suppressions=0"
  # -timeout: an input that takes longer (wall time) is a finding (libFuzzer's
  # "timeout"). 60 s: the stage runs at nice 19 beside the other stages, where
  # an input of a second's CPU can take ten times that.
  limits=(-rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=60)
  runs="$(runs_of "$t")"
  # Regressions: each input once (libFuzzer runs the files it is given).
  regressions=("$here/$t/regressions"/*)
  if [ -e "${regressions[0]}" ]; then
    if ! "$bin" "${limits[@]}" "${regressions[@]}" >"$work/$t.regressions.log" 2>&1; then
      echo "fuzz: $t: a regression input fails again:" >&2
      tail -40 "$work/$t.regressions.log" >&2
      failed=1
      continue
    fi
  else
    regressions=()
  fi
  # Fixed iterations from a copy of the seed corpus (the source tree stays as it is).
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  cp "$here/$t/corpus/"* "$work/$t/corpus/"
  t0=$(date +%s)
  if "$bin" -runs="$runs" -seed=1 "${limits[@]}" -artifact_prefix="$work/$t/artifacts/" \
      "$work/$t/corpus" >"$work/$t.log" 2>&1; then
    echo "fuzz: $t: $runs runs clean in $(( $(date +%s) - t0 )) s" \
         "(${#regressions[@]} regression file(s); $(grep -o 'cov: [0-9]*' "$work/$t.log" | tail -1))" >&2
  else
    echo "fuzz: $t: FINDING (keep the input in tests/fuzz/$t/regressions once fixed):" >&2
    tail -60 "$work/$t.log" >&2
    for a in "$work/$t/artifacts"/*; do
      [ -f "$a" ] && echo "$(basename "$a") (base64): $(base64 -w0 "$a")" >&2
    done
    failed=1
  fi
done
echo "fuzz: stage took $(( $(date +%s) - start )) s" >&2
exit $failed
