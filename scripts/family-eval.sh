#!/usr/bin/env bash
# Scores a family model and the baselines (constant velocity, CTRA, IDM) on the test seeds of
# every map of a family data set, at T_p = 15 (3 s): the training maps (new traffic on known
# geometry) and the held-out test maps. One JSON and one Markdown table per map under $OUT.
#
#     scripts/family-eval.sh [MODEL_DIR]        # default out/maip-family
#
# Environment: DATA (default data/family), OUT (default out/family-eval), STRIDE (every n-th
# test frame, default 5), K (default 20).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
model="${1:-out/maip-family}"
data="${DATA:-data/family}"
out="${OUT:-out/family-eval}"
mkdir -p "$out"
cargo build --release --locked --quiet
# "<id> <group> <scenario dir>" per map with a test split, from the data set's family.json.
maps="$(python3 -c '
import json, sys
for m in json.load(open(sys.argv[1] + "/family.json"))["maps"]:
    if "test" in m["splits"]:
        print(m["id"], m["group"], m["scenario"])
' "$data")"
while read -r id group scenario; do
    echo "== $id ($group map)" >&2
    target/release/maip eval --data "$data/$id" --scenario "$scenario" --model "$model" \
        --horizon 15 --k "${K:-20}" --frame-stride "${STRIDE:-5}" \
        --json "$out/$id.json" > "$out/$id.md"
done <<< "$maps"
