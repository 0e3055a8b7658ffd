#!/usr/bin/env bash
# Regenerates docs/results.md (Table I, the displacement metrics, the per-situation breakdown,
# multimodality and the bar's verdict) and its Fig. 6 pictures from the artifacts in models/:
# the shipped MAIP (full preset) and every Table I model of scripts/train-table.sh (table
# preset); then docs/family-results.md (models/maip-family-v1, 3 s, on the family's training and
# held-out maps), each with its charts in docs/img/. Builds the data sets first where
# data/default or data/family is missing (needs SUMO_HOME, see scripts/install-sumo.sh).
# About 25 min on two cores, the data sets included.
#
#     scripts/results.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo build --release --locked
bin=target/release/maip
if [[ ! -f data/default/manifest.json ]]; then
    "$bin" dataset build --out data/default
fi
frame=300
"$bin" render --episode data/default/test/seed-9001 --frame "$frame" \
    --model models/maip --k 20 --out docs/img/fig6
figures=()
for t in "$frame" $((frame + 5)) $((frame + 10)); do
    figures+=(--figure "img/fig6/predictions-$t.png")
done
# Only the pictures of predictions are part of the document.
rm -f docs/img/fig6/{x1,x2,x2_masked,x3,scene,ego-x1,ego-x2_masked,ego-x3}.png
members=()
for seed in 1 2 3 4 5; do
    members+=(--ensemble-member "models/table/cnn-lstm-$seed")
done
"$bin" eval \
    --model models/table/maip \
    --model models/table/maip-recursive \
    --model models/table/cnn-cvae \
    "${members[@]}" \
    --model models/maip \
    --k 20 --out docs/results.md --json docs/results.json --chart docs/img/table1-horizon.svg \
    "${figures[@]}"
# The shipped models' training and validation loss per epoch.
"$bin" chart training --model models/maip --model models/maip-family \
    --title "Training and validation loss per epoch (the shipped models)" --out docs/img/training.svg
# The family of intersections: the shipped 3 s model on the training maps' test seeds and the
# held-out maps, with the error-against-horizon and per-map charts.
if [[ ! -f data/family/family.json ]]; then
    "$bin" dataset build --family scenarios/family.toml --out data/family --future 15
fi
"$bin" eval --data data/family --horizon 15 --frame-stride 5 --model models/maip-family-v1 \
    --model models/cnn-lstm-family --out docs/family-results.md --chart docs/img/family-horizon.svg
# The held-out junction of README and docs/data.md, with its 3 s futures.
"$bin" render --episode data/family/far-origin/test/seed-9001 --frame 400 --model models/maip-family-v1 \
    --out out/render-far-origin
cp out/render-far-origin/predictions-400.png docs/img/family-far-origin.png
