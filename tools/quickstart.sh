#!/usr/bin/env bash
# The main job on the embedded default scenario (urban-grid), from a fresh machine: set up .venv,
# generate a training split and a validation split (other seeds), train MVFuseNet's `small` config for
# a fixed number of steps, evaluate it on the validation split and write the report.
#
#   bash tools/quickstart.sh
#   OUT=out/mine STEPS=2000 TRAIN_FRAMES=2400 bash tools/quickstart.sh
#   OUT=out/mine MINUTES=30 bash tools/quickstart.sh      # a time budget instead of STEPS
#   OUT=out/mix SCENARIO=mixture TRAIN_SEQUENCE=100 VAL_FRAMES=300 bash tools/quickstart.sh   # the mixture
#
# A step budget trains the same model on any machine as fast or as slow (data, order, augmentation and
# initialisation are functions of the seed and the step), so the figures it prints reproduce; a time
# budget on a shared machine trains as many steps as the machine allows that day.
#
# Rerunning it reuses what is there: generation and training resume, evaluation and report are redone.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
OUT=${OUT:-out/quickstart}
SCENARIO=${SCENARIO:-urban-grid}
STEPS=${STEPS:-340}  # about 9 minutes on 2 CPU cores
MINUTES=${MINUTES:-}
TRAIN_FRAMES=${TRAIN_FRAMES:-800}
VAL_FRAMES=${VAL_FRAMES:-200}
TRAIN_SEQUENCE=${TRAIN_SEQUENCE:-200}  # frames per training sequence (validation: 100)
PRECISION=${PRECISION:-}
bin=.venv/bin

# Training and validation come from different seeds: other traffic, other pedestrians, other places.
$bin/simlidar generate "$SCENARIO" --out "$OUT/train" --frames "$TRAIN_FRAMES" --frames-per-sequence "$TRAIN_SEQUENCE" --seed 1 --workers 2
$bin/simlidar generate "$SCENARIO" --out "$OUT/val" --frames "$VAL_FRAMES" --frames-per-sequence 100 --seed 1001 --workers 2

resume=()
[ -f "$OUT/run/last.pt" ] && resume=(--resume)
precision=()
[ -n "$PRECISION" ] && precision=(--precision "$PRECISION")
budget=(--steps "$STEPS")
[ -n "$MINUTES" ] && budget=(--minutes "$MINUTES")
$bin/mvfusenet train --data "$OUT/train" --val "$OUT/val" --out "$OUT/run" --config small \
  "${budget[@]}" --cache "$OUT/cache" "${precision[@]}" "${resume[@]}"
$bin/mvfusenet eval --data "$OUT/val" --checkpoint "$OUT/run" --json "$OUT/metrics.json" \
  --predictions "$OUT/predictions.parquet"
$bin/mvfusenet report "$OUT/run" --data "$OUT/val" --out "$OUT/report" --predictions "$OUT/predictions.parquet"
echo
echo "run:         $OUT/run  (checkpoints, metrics.csv, tensorboard/)"
echo "metrics:     $OUT/metrics.json  (predictions: $OUT/predictions.parquet)"
echo "report:      $OUT/report/report.md"
