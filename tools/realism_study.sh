#!/usr/bin/env bash
# What sensor realism changes in learning (issue 17 §6; figures in BENCHMARKS.md, "What realism changes
# in learning"): four models trained alike on the same traffic, differing only in what the sensor saw.
#
#   bash tools/realism_study.sh                       # training seeds 0 and 1
#   OUT=out/mine SEEDS="0 1 2" STEPS=340 bash tools/realism_study.sh
#
# Training data (800 frames, 16 sequences of 50, seed 1; `urban-grid-weather` is the default scenario with
# its weather drawn per sequence, so `--weather clear` gives the same traffic, worlds and actor meshes in
# clear air):
#   clear    urban-grid-weather --weather clear            the preset's effects, clear air
#   weather  urban-grid-weather                            25 % each clear, fog, rain, snow (its file)
#   ideal    urban-grid-weather --weather clear --ideal    exact geometry: no noise, no drop
#   all      urban-grid-weather --sensor hdl32e-all.toml   weather, dual returns, adaptive footprint
# Validation (200 frames, 4 sequences of 50, seed 1001: other traffic): clear; fog at MOR 200/100/50 m;
# rain at 5/25/50 mm/h; snow at 0.5/1.5/3 mm/h; ideal; all effects.
#
# Then `mvfusenet robustness` twice: clear- vs weather-trained on every weather (the robustness curve),
# ideal vs all effects on each other's data (the 2 x 2). Every training seed is one run of a model; the
# tables give the mean and the range over seeds. Rerunning it reuses the datasets and finished runs (a few
# seconds each) and scores the studies again (about 30 minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
OUT=${OUT:-out/realism}
SEEDS=${SEEDS:-0 1}
STEPS=${STEPS:-340}
bin=.venv/bin
mkdir -p "$OUT"

# All effects on: the default preset with Velodyne's dual returns and the adaptive beam footprint.
sed -e 's/^name = "hdl32e"/name = "hdl32e-all"/' \
    -e 's/^description = .*/description = "Velodyne HDL-32E, dual returns, adaptive beam footprint"/' \
    -e 's/^\[mount\]/returns = "dual"\nfootprint = "adaptive"\n\n[mount]/' \
    simlidar/sensor/presets/hdl32e.toml > "$OUT/hdl32e-all.toml"

gen() {  # gen DIR SEED FRAMES [generate options]
  local dir=$1 seed=$2 frames=$3
  shift 3
  $bin/simlidar generate urban-grid-weather --out "$OUT/$dir" --seed "$seed" --frames "$frames" \
    --frames-per-sequence 50 --workers 2 --quiet "$@"
}
gen train/clear 1 800 --weather clear
gen train/weather 1 800
gen train/ideal 1 800 --weather clear --ideal
gen train/all 1 800 --sensor "$OUT/hdl32e-all.toml"
weathers=(clear fog:200 fog:100 fog:50 rain:5 rain:25 rain:50 snow:0.5 snow:1.5 snow:3)
for w in "${weathers[@]}"; do
  gen "val/${w/:/-}" 1001 200 --weather "$w"
done
gen val/ideal 1001 200 --weather clear --ideal
gen val/all 1001 200 --sensor "$OUT/hdl32e-all.toml"

# Each model validates on its own kind of data; the studies read each run's last.pt (a step budget, not
# the best validation), so every model is scored after the same training.
declare -A own_val=([clear]=val/clear [weather]=val/clear [ideal]=val/ideal [all]=val/all)
for seed in $SEEDS; do
  for kind in clear weather ideal all; do
    run="$OUT/runs/$kind-s$seed"
    resume=()
    [ -f "$run/last.pt" ] && resume=(--resume)
    $bin/mvfusenet train --data "$OUT/train/$kind" --val "$OUT/${own_val[$kind]}" --out "$run" \
      --config small --steps "$STEPS" --seed "$seed" --val-frames 50 --cache "$OUT/cache" --quiet "${resume[@]}"
  done
done

models() {  # models KIND...: --model KIND=RUN/last.pt for every seed
  for kind in "$@"; do
    for seed in $SEEDS; do
      printf -- '--model\n%s=%s\n' "$kind" "$OUT/runs/$kind-s$seed/last.pt"
    done
  done
}
mapfile -t robust < <(models clear weather)
mapfile -t effects < <(models ideal all)
val=()
for w in "${weathers[@]}"; do
  val+=(--data "$OUT/val/${w/:/-}")
done
$bin/mvfusenet robustness "${robust[@]}" "${val[@]}" --out "$OUT/robustness" --quiet
$bin/mvfusenet robustness "${effects[@]}" --data "$OUT/val/ideal" --data "$OUT/val/all" --out "$OUT/effects" --quiet
echo
echo "robustness curve: $OUT/robustness/robustness.md (.json, .png)"
echo "ideal vs all:     $OUT/effects/robustness.md (.json, .png)"
