#!/usr/bin/env bash
# docs/performance.md's "Against ONNX Runtime": rounds that alternate ONNX Runtime's bare forward
# pass of the same network (the speed anchor, ../shared/perf/maip_ort.py, two threads) with
# maip end to end — a release server as README starts it, its own maip-load, one gRPC client,
# closed loop, K = 20, 3 s — at ~6 vehicles (data/default/test/seed-9001) and ~29 (the dense
# episode), in the points and the packed layout, on the host loops' widest instruction set and
# on the portable one (MAIP_SIMD=portable). Medians over the rounds; ~4 minutes for 5 rounds.
#
#     scripts/speed-ab.sh            # ROUNDS=5, ORT_PYTHON=.venv-ort/bin/python
#     BEFORE=/tmp/maip-old scripts/speed-ab.sh
#                                    # the second server an earlier build (its widest path)
#                                    # instead of this one's portable path
#
# The anchor's environment: python3 -m venv .venv-ort &&
#     .venv-ort/bin/pip install onnxruntime==1.32.0 onnx numpy
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
rounds=${ROUNDS:-5}
perf=${MAIP_PERF_DIR:-../shared/perf}
ort=${ORT_PYTHON:-.venv-ort/bin/python}
[[ -x "$ort" && -f "$perf/maip_ort.py" ]] || {
    echo "needs $perf/maip_ort.py and $ort (see the comment at the top)" >&2
    exit 1
}
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
cargo build --release --locked -p maip -p maip-client --bins
bin=target/release
out=out/speed-ab
rm -rf "$out" && mkdir -p "$out"
small=data/default/test/seed-9001
dense=data/dense/seed-9102
[[ -f "$small.meta.json" ]] || { echo "missing $small: run maip dataset build (README)" >&2; exit 1; }
[[ -f "$dense.meta.json" ]] ||
    "$bin/maip" simulate --preset dense --seed 9102 --duration 600 --out "$dense"

pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT
serve() { # <grpc port> <MAIP_SIMD> [binary]
    MAIP_SIMD="$2" "${3:-$bin/maip}" serve --host 127.0.0.1 --http-port 0 --grpc-port "$1" \
        >"$out/serve-$1.log" 2>&1 &
    pids+=($!)
    for _ in $(seq 200); do
        "$bin/maip" health --addr "127.0.0.1:$1" --timeout-s 1 >/dev/null 2>&1 && return
        sleep 0.3
    done
    echo "the server on $1 did not come up: $out/serve-$1.log" >&2
    exit 1
}
serve 15061 ""         # the widest path this CPU has
if [[ -n "${BEFORE:-}" ]]; then
    serve 15062 "" "$BEFORE" # an earlier build
    second=before
else
    serve 15062 portable     # baseline x86-64
    second=portable
fi

for r in $(seq "$rounds"); do
    "$ort" "$perf/maip_ort.py" --conv 8,16,16,16 --vehicles 6,29 --threads 2 >"$out/ort-$r.txt"
    for port in 15061 15062; do
        for layout in points packed; do
            for scene in "6 $small" "29 $dense"; do
                set -- $scene
                "$bin/maip-load" --addr "127.0.0.1:$port" --transport grpc --concurrency 1 \
                    --vehicles "$1" --episode "$2" --layout "$layout" --duration-s 4 \
                    --warmup-s 1 --out "$out/maip-$r-$port-$layout-$1" >/dev/null
            done
        done
    done
done

# The table: medians over the rounds of each round's p50.
simd=$(sed 's/\x1b\[[0-9;]*m//g' "$out/serve-15061.log" | grep -o 'host_simd=[a-z0-9+"]*' |
    head -1 | sed 's/host_simd=//; s/"//g' || true)
python3 - "$out" "$rounds" "$simd" "$second" <<'EOF'
import json, re, statistics, sys
out, rounds, simd, second = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
med = statistics.median
ort = {6: [], 29: []}
for r in range(1, rounds + 1):
    for line in open(f"{out}/ort-{r}.txt"):
        m = re.search(r"vehicles=(\d+) .*p50 ([0-9.]+) ms", line)
        if m:
            ort[int(m[1])].append(float(m[2]))
print("| scene | path | layout | ORT bare forward | maip server | maip end to end | end to end / ORT | server / ORT |")
print("|---|---|---|---:|---:|---:|---:|---:|")
for v in (6, 29):
    o = med(ort[v])
    for port, path in ((15061, simd), (15062, second)):
        for layout in ("points", "packed"):
            runs = [json.load(open(f"{out}/maip-{r}-{port}-{layout}-{v}.json")) for r in range(1, rounds + 1)]
            e2e = [x["latency_ms"]["p50"] for x in runs]
            server = [x["server_ms"]["p50"] for x in runs]
            ratios = [e / x for e, x in zip(e2e, ort[v])]
            print(f"| {v} vehicles | {path} | {layout} | {o:.2f} ms | {med(server):.2f} ms "
                  f"| {med(e2e):.2f} ms | {med(ratios):.2f}× ({min(ratios):.2f}–{max(ratios):.2f}) "
                  f"| {med(server) / o:.2f}× |")
EOF
