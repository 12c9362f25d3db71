#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz and runs each for a bounded
# time: scripts/fuzz.sh [SECONDS] (default 600 each; the test suite runs them for 10).
# Crashing inputs are left in build-fuzz/fuzz/crash-*; keep them in fuzz/regressions/NAME/.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing: run scripts/setup.sh first" >&2; exit 1; }
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DKEYPOSE_BUILD_FUZZ=ON -DKEYPOSE_SANITIZE=address,undefined \
  -DKEYPOSE_BUILD_TESTS=OFF -DKEYPOSE_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz --target fuzz -j "$(nproc)"
(cd build-fuzz && KEYPOSE_FUZZ_SECONDS=${1:-600} ctest --output-on-failure -j "$(nproc)")
