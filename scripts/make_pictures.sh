#!/usr/bin/env bash
# Regenerates the README's pictures (docs/images/) from the bundled CMU walk 07_01.
#   scripts/make_pictures.sh [BUILD_DIR]     (default: build; set up and built there if needed)
# The curve shows the ground truth too once data/groundtruth/07_01.json exists.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -x "$build/cli/keypose" ] || scripts/setup.sh "$build"
keypose="$build/cli/keypose"

truth=()
if [ -f data/groundtruth/07_01.json ]; then truth=(--truth data/groundtruth/07_01.json); fi
mkdir -p docs/images
"$keypose" plot data/sample/07_01.amc --mode both "${truth[@]}" -o docs/images/curve.png
"$keypose" sheet data/sample/07_01.amc --mode both -o docs/images/sheet.png
ls -l docs/images/curve.png docs/images/sheet.png
