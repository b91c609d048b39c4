#!/usr/bin/env bash
# Installs the Debian packages cograsp needs (idempotent), then configures and
# builds a Release tree into build/.
#   launch_scripts/setup.sh [--tests] [--no-build] [--target T]...
#     (default)   packages and build targets for the programs only: what demo.sh runs
#     --tests     also the packages the test suite needs (browser, second DDS vendor,
#                 packet capture, Python) and builds every target
#     --fuzz      also clang-14 and libFuzzer (the fuzz stage: tests/fuzz/run_fuzz_suite.sh)
#     --no-unit-tests  with --tests: leave out the unit tests that run_tests.sh runs in
#                 its sanitizer tree (cmake -DCOGRASP_UNIT_TESTS=OFF)
#     --no-benchmarks  leave out the benchmark programs, which no test runs
#                 (cmake -DCOGRASP_BUILD_BENCHMARKS=OFF)
#     --unity     compile each library's sources in batches (cmake
#                 -DCOGRASP_UNITY_BUILD=ON; docs/build_speed.md): the test suite's
#                 Release tree. Without it the tree keeps its setting (OFF when new)
#     --no-build  install packages only
#     --target T  build target T only (repeatable)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

tests=0 fuzz=0 build=1 unit=ON bench=ON unity=() targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --tests) tests=1 ;;
    --fuzz) fuzz=1 ;;
    --no-unit-tests) unit=OFF ;;
    --no-benchmarks) bench=OFF ;;
    --unity) unity=(-DCOGRASP_UNITY_BUILD=ON) ;;
    --no-build) build=0 ;;
    --target) targets+=("$2"); shift ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# What the programs need to build and run.
packages=(
  build-essential cmake pkg-config git
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libfcl-dev libccd-dev libassimp-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libqhull-dev coinor-libclp-dev liburdfdom-dev liburdfdom-headers-dev
  libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev fonts-dejavu-core
  libcairo2-dev libboost-math-dev libcpp-httplib-dev openssl libssl-dev
  iproute2 nftables procps python3
)
# What only the test suite needs.
test_packages=(
  pybind11-dev python3-dev python3-pytest python3-numpy python3-pandas python3-venv
  cyclonedds-dev cyclonedds-tools
  chromium
  tcpdump tshark
  python3-jsonschema
  lld
)
# The fuzzing compiler (the fuzz stage of run_tests.sh, tests/fuzz/run_fuzz_suite.sh).
fuzz_packages=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)
[ "$tests" = 1 ] && packages+=("${test_packages[@]}")
[ "$fuzz" = 1 ] && packages+=("${fuzz_packages[@]}")
# Node.js and npm (the replay viewer's build): Debian's nodejs and npm, unless the
# machine already has a Node.js that brings its own npm (a NodeSource nodejs
# conflicts with Debian's npm package).
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

[ "$build" = 0 ] && exit 0

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DCOGRASP_UNIT_TESTS="$unit" \
  -DCOGRASP_BUILD_BENCHMARKS="$bench" "${unity[@]}" >/dev/null
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$root/build" -j"$(nproc)" --target "${targets[@]}"
elif [ "$tests" = 1 ]; then
  cmake --build "$root/build" -j"$(nproc)"
else
  cmake --build "$root/build" -j"$(nproc)" --target cograsp_programs
fi
