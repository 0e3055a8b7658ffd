#!/usr/bin/env bash
# docs/varied-results.md and docs/varied-results-noisy.md: every method on the varied family's
# validation maps and held-out maps (issue 47), with the recorded histories and with the
# histories a tracker would report (`maip eval --noise tracker`; the truth stays clean).
#
#     export SUMO_HOME="$(scripts/install-sumo.sh)"
#     scripts/varied-results.sh
#
# Builds the release binary and the varied data set (~35 min on two cores) when missing; the
# evaluations take ~10 min on two cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=target/release/maip
cargo build --release --quiet
[[ -f data/varied/family.json ]] ||
    "$bin" dataset build --family scenarios/varied.toml --out data/varied --future 15
models=(--model models/maip-family-v1 --model models/maip-family --model models/cnn-lstm-family)
for noise in none tracker; do
    out=docs/varied-results.md
    [[ $noise == tracker ]] && out=docs/varied-results-noisy.md
    "$bin" eval --data data/varied --groups validation,test --horizon 15 --frame-stride 5 \
        "${models[@]}" --noise "$noise" --out "$out"
done
# The paper's own task, 1 s ahead on its intersection: the one-map 1 s model beside the
# shipped 3 s ones.
[[ -f data/default/manifest.json ]] || "$bin" dataset build --out data/default
"$bin" eval --data data/default --horizon 5 --frame-stride 5 --model models/maip \
    --model models/maip-family-v1 --model models/maip-family --out docs/varied-results-1s.md
