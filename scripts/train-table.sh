#!/usr/bin/env bash
# Trains every learned method of Table I with one budget (`--preset table`: the full data, at
# most 3 epochs) into models/table/: MAIP, MAIP-Recursive, CNN-CVAE and the five CNN-LSTM
# ensemble members (seeds 1..5). About 14 min each on two cores; a model already there is kept,
# so an interrupted run picks up where it stopped (pass --resume through to continue a model's
# epoch checkpoint). Logs go to data/logs/table-<name>.log.
#
#     scripts/train-table.sh [--resume]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mkdir -p data/logs models/table
cargo build --release --locked
# A copy, so that rebuilding while this runs cannot change the binary between models.
bin=data/bin/maip-table
mkdir -p data/bin
cp target/release/maip "$bin"
train() { # <name> <model> <seed>
    local name="$1" model="$2" seed="$3"
    if [[ -f "models/table/$name/model.json" ]]; then
        echo "models/table/$name exists, kept" >&2
        return
    fi
    echo "training models/table/$name" >&2
    "$bin" train --model "$model" --preset table --seed "$seed" \
        --out "models/table/$name" "${@:4}" >"data/logs/table-$name.log" 2>&1
}
extra=("$@")
train maip maip 42 "${extra[@]}"
train cnn-lstm-1 cnn-lstm 1 "${extra[@]}"
train cnn-cvae cnn-cvae 42 "${extra[@]}"
train maip-recursive maip-recursive 42 "${extra[@]}"
for seed in 2 3 4 5; do
    train "cnn-lstm-$seed" cnn-lstm "$seed" "${extra[@]}"
done
