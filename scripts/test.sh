#!/usr/bin/env bash
# Sets everything up and runs the whole test suite: the release build, then the same
# tests under AddressSanitizer and UndefinedBehaviorSanitizer, then every fuzz target for a
# few seconds (KEYPOSE_FUZZ_SECONDS, default 10; scripts/fuzz.sh runs them longer).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
scripts/setup.sh build
(cd build && ctest --output-on-failure -j "$jobs")

scripts/setup.sh build-sanitize -DKEYPOSE_SANITIZE=address,undefined -DKEYPOSE_BUILD_BENCH=OFF
(cd build-sanitize && ctest --output-on-failure -j "$jobs")

scripts/fuzz.sh "${KEYPOSE_FUZZ_SECONDS:-10}"
