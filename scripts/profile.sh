#!/usr/bin/env bash
# Where a request's CPU time goes: `perf record` on a release server under maip-load (one gRPC
# client, closed loop, K = 20, 3 s answers) at ~6 and ~29 vehicles, each sample's leaf
# function put into a stage of the request path by its name; a Markdown table of the stages'
# shares of the server process's samples (docs/performance.md, "Where the time goes").
#
#     scripts/profile.sh [points|packed]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
layout=${1:-points}
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
cargo build --release --locked -p maip -p maip-client --bins
bin=target/release
out=out/profile
mkdir -p "$out"
small=data/default/test/seed-9001
dense=data/dense/seed-9102
[[ -f "$dense.meta.json" ]] ||
    "$bin/maip" simulate --preset dense --seed 9102 --duration 600 --out "$dense"
"$bin/maip" serve --host 127.0.0.1 --http-port 0 --grpc-port 15071 >"$out/serve.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 200); do
    "$bin/maip" health --addr 127.0.0.1:15071 --timeout-s 1 >/dev/null 2>&1 && break
    sleep 0.3
done
for scene in "6 $small" "29 $dense"; do
    set -- $scene
    "$bin/maip-load" --addr 127.0.0.1:15071 --transport grpc --concurrency 1 --vehicles "$1" \
        --episode "$2" --layout "$layout" --duration-s 8 --warmup-s 1 \
        --out "$out/load-$1" >/dev/null &
    load=$!
    sleep 2
    perf record -F 2999 -p "$server" -o "$out/perf-$1.data" -- sleep 5 2>/dev/null
    wait $load
    perf report -i "$out/perf-$1.data" --no-children --sort symbol --stdio 2>/dev/null |
        grep -E '^ +[0-9.]+%' >"$out/symbols-$1.txt"
done
python3 - "$out" "$layout" <<'EOF'
import re, sys
out, layout = sys.argv[1], sys.argv[2]
# The first pattern a leaf symbol matches names its stage.
stages = [
    ("thread hand-offs (context switches, yields, wake-ups)",
     r"finish_task_switch|__schedule|sched_yield|_raw_spin_unlock|futex|try_to_wake_up|schedule"),
    ("sparse convolutions (CNN2, CNN3)", r"model::sparse"),
    ("network after the convolutions on the host (FC, LSTM, decoder)", r"model::head"),
    ("rasterising X2, X3, X4 and the mask", r"features::|raster|mask|map::grid|map::matching"),
    ("math library (sin, cos, atan, exp, tanh: answer, sampler, LSTM)",
     r"sincos|atan|exp|tanh|log|^round|\bround\b"),
    ("network on burn (CNN1 cache; LSTM, FC, decoder where burn decodes)", r"burn|ndarray|matrixmultiply|gemm|macerator|sgemm"),
    ("sampling and decoding", r"infer::|sampler"),
    ("answer: trajectories and statistics", r"serve::response"),
    ("encoding the answer (prost)", r"prost|encode|encoded"),
    ("validation and decoding the request", r"validate|decode|prescan|StrictCodec"),
    ("memory (allocator, copies)", r"mi_|_mi_|memcpy|memmove|memset|malloc|free"),
    ("transport: HTTP/2, tokio, syscalls", r"h2::|hyper|tokio|tonic|axum|tower|entry_SYSCALL|syscall|\[k\]|epoll|futex"),
]
print(f"| stage | 6 vehicles | 29 vehicles |")
print("|---|---:|---:|")
shares = {}
for v in (6, 29):
    totals = {}
    for line in open(f"{out}/symbols-{v}.txt"):
        m = re.match(r"\s+([0-9.]+)%\s+\[(.)\]\s+(.*)", line)
        if not m:
            continue
        pct, kind, sym = float(m[1]), m[2], m[3]
        sym = f"[k] {sym}" if kind == "k" else sym
        name = next((n for n, p in stages if re.search(p, sym)), "other")
        totals[name] = totals.get(name, 0.0) + pct
    shares[v] = totals
for name in [n for n, _ in stages] + ["other"]:
    print(f"| {name} | {shares[6].get(name, 0):.1f} % | {shares[29].get(name, 0):.1f} % |")
EOF
