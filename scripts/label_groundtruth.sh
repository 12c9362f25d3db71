#!/usr/bin/env bash
# Regenerates every ground-truth file in data/groundtruth/ from the CMU takes in
# ../shared/data/cmu with `keypose label` (rules: include/keypose/evaluation/labelling_rules.hpp,
# data/groundtruth/README.md). The rules read joint trajectories only, never the GV.
#   scripts/label_groundtruth.sh [KEYPOSE_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
keypose=${1:-build/cli/keypose}
cmu=../shared/data/cmu/asf-amc
if [ ! -d "$cmu" ]; then
  echo "label_groundtruth: $cmu is missing (the shared CMU corpus)" >&2
  exit 1
fi
out=data/groundtruth
label() {  # RULE TRIAL [extra options]
  local rule=$1 trial=$2
  shift 2
  "$keypose" label "$rule" "$cmu/$trial.amc" -o "$out/$trial.json" "$@" >/dev/null
  echo "$trial: $(grep -c '"frame"' "$out/$trial.json") keyposes ($rule)"
}
for t in 07_01 07_02 07_03; do label walk "$t"; done
for t in 09_01 09_02 09_03 09_11; do label run "$t"; done
# CMU's catalogue lists subject 93 at 60 fps (see ../shared/data/cmu/SOURCES.md).
for t in 93_04 93_05; do label charleston "$t" --fps 60; done
for t in 10_05 10_06; do label soccer-kick "$t"; done
for t in 124_01 124_02; do label baseball-pitch "$t"; done
