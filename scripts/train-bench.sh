#!/usr/bin/env bash
# Training throughput, side by side: `maip train --bench` of this checkout against another
# commit's `maip train` on the same data set and settings (the shipped model's: the family
# data set, T_p = 15, batch 64), alternated in rounds so that both see the same machine
# load; prints each round's windows/s and both medians. Both are release builds with the
# `train` feature.
#
#     scripts/train-bench.sh [base commit, default aba09f0] [rounds, default 3]
#
# aba09f0 is the last commit before active-cell training (issue 46). Commits from before
# `--bench` existed are measured as one epoch of the same windows (`--epochs 1
# --train-limit 12800 --val-limit 256`), which is what `--bench` runs; the figure compared is
# the training passes' windows/s that both log.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
base="${1:-aba09f0}"
rounds="${2:-3}"
data="${DATA:-data/family}"
[[ -f "$data/family.json" ]] ||
    { echo "missing $data: run maip dataset build --family scenarios/family.toml --out $data --future 15" >&2; exit 1; }

cargo build --release --locked -p maip --features train --bin maip
# The other commit in a worktree, built into a target directory of its own (sharing this
# checkout's would leave one of the two builds stale: both are the same package to cargo).
worktree=target/train-bench/base
if [[ "$(git -C "$worktree" rev-parse HEAD 2>/dev/null)" != "$(git rev-parse "$base^{commit}")" ]]; then
    rm -rf "$worktree"
    git worktree prune
    git worktree add --detach "$worktree" "$base"
fi
(cd "$worktree" && CARGO_TARGET_DIR=../target cargo build --release --locked -p maip --features train --bin maip)
old=target/train-bench/target/release/maip
new=target/release/maip

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
settings=(--data "$data" --horizon 15 --train-limit 12800 --val-limit 256)
# The windows/s of one epoch, from the run's own log line ("epoch done … windows_per_s=…").
old_run() {
    "$old" train "${settings[@]}" --epochs 1 --out "$tmp/model" --checkpoint-dir "$tmp/ckpt" 2>&1 |
        sed -n 's/.*epoch done.*\(samples\|windows\)_per_s="\?\([0-9.]*\).*/\2/p' | tail -1
    rm -rf "$tmp/model" "$tmp/ckpt"
}
new_run() {
    "$new" train "${settings[@]}" --bench | sed -n 's/^\([0-9.]*\) windows\/s.*/\1/p'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
: >"$tmp/old" && : >"$tmp/new"
for r in $(seq "$rounds"); do
    o="$(old_run)"
    n="$(new_run)"
    echo "round $r: $base $o windows/s, this checkout $n windows/s"
    echo "$o" >>"$tmp/old"
    echo "$n" >>"$tmp/new"
done
mo="$(median <"$tmp/old")"
mn="$(median <"$tmp/new")"
echo "median of $rounds rounds: $base $mo windows/s, this checkout $mn windows/s: $(awk -v a="$mn" -v b="$mo" 'BEGIN { printf "%.1f", a / b }')×"
