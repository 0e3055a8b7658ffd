#!/usr/bin/env bash
# Trains every learned method of Table I with one budget (`--preset table`: the full data, at
# most 3 epochs) into models/table/: MAIP, MAIP-Recursive, CNN-CVAE and the five CNN-LSTM
# ensemble members (seeds 1..5). About 14 min each on two idle cores. A finished model is
# kept, and a model whose training was interrupted continues from its last epoch checkpoint
# (data/checkpoints/), so running the script again picks up where it stopped. Logs go to
# data/logs/table-<name>.log.
#
#     scripts/train-table.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mkdir -p data/logs models/table
cargo build --release --locked --features train
# A copy, so that rebuilding while this runs cannot change the binary between models.
bin=data/bin/maip-table
mkdir -p data/bin
cp target/release/maip "$bin"
train() { # <name> <model> <seed>
    local name="$1" model="$2" seed="$3"
    # A finished artifact carries its training summary; one written mid-run (best epoch so
    # far) does not.
    if grep -qs '"stopped"' "models/table/$name/model.json"; then
        echo "models/table/$name is trained, kept" >&2
        return
    fi
    local resume=()
    if [[ -f "data/checkpoints/$model-table-seed$seed/state.json" ]]; then
        resume=(--resume)
    fi
    echo "training models/table/$name ${resume[*]}" >&2
    "$bin" train --model "$model" --preset table --seed "$seed" \
        --out "models/table/$name" "${resume[@]}" >>"data/logs/table-$name.log" 2>&1
}
train maip maip 42
train cnn-lstm-1 cnn-lstm 1
train cnn-cvae cnn-cvae 42
train maip-recursive maip-recursive 42
for seed in 2 3 4 5; do
    train "cnn-lstm-$seed" cnn-lstm "$seed"
done
