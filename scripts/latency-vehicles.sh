#!/usr/bin/env bash
# docs/performance.md's "Latency against vehicles per scene": a release server as README starts
# it, its own maip-load (one gRPC client, closed loop, K = 20, 3 s answers), scenes of 1 to 64
# vehicles cut from three episodes of the shipped `intersection` (the test episode, the dense
# one, and one at 8× the default demand), the points and the packed answer; the chart
# (docs/latency-vehicles.svg) and a Markdown table of the runs' medians. ~2 minutes.
#
#     scripts/latency-vehicles.sh            # SIZES="1 2 4 6 8 12 16 24 32 48 64"
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
sizes=${SIZES:-1 2 4 6 8 12 16 24 32 48 64}
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
cargo build --release --locked -p maip -p maip-client --bins
bin=target/release
out=out/latency-vehicles
rm -rf "$out" && mkdir -p "$out"
small=data/default/test/seed-9001
dense=data/dense/seed-9102
denser=data/dense/seed-9103-x8
[[ -f "$small.meta.json" ]] || { echo "missing $small: run maip dataset build (README)" >&2; exit 1; }
[[ -f "$dense.meta.json" ]] ||
    "$bin/maip" simulate --preset dense --seed 9102 --duration 600 --out "$dense"
[[ -f "$denser.meta.json" ]] ||
    "$bin/maip" simulate --scale 8 --seed 9103 --duration 300 --out "$denser"

"$bin/maip" serve --host 127.0.0.1 --http-port 0 --grpc-port 15091 >"$out/serve.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 200); do
    "$bin/maip" health --addr 127.0.0.1:15091 --timeout-s 1 >/dev/null 2>&1 && break
    sleep 0.3
done
series=()
for layout in points packed; do
    files=()
    for n in $sizes; do
        "$bin/maip-load" --addr 127.0.0.1:15091 --transport grpc --concurrency 1 --vehicles "$n" \
            --episode "$small" --episode "$dense" --episode "$denser" --layout "$layout" \
            --duration-s 3 --warmup-s 1 --out "$out/$layout-$n" >/dev/null
        files+=("$out/$layout-$n.json")
    done
    series+=(--series "$layout=$(IFS=,; echo "${files[*]}")")
done
"$bin/maip-load" chart --load vehicles "${series[@]}" \
    --title "one gRPC client, closed loop, K = 20, 3 s" --out docs/latency-vehicles.svg
python3 - "$out" "$sizes" <<'EOF'
import json, sys
out, sizes = sys.argv[1], sys.argv[2].split()
print("| vehicles per scene | server p50 points / packed | end to end p50 points / packed | end to end p99 points / packed |")
print("|---:|---:|---:|---:|")
for n in sizes:
    r = {l: json.load(open(f"{out}/{l}-{n}.json")) for l in ("points", "packed")}
    v = r["points"]["config"]["vehicles_per_scene"]
    f = lambda k, p: " / ".join(f"{r[l][k][p]:.2f}" for l in ("points", "packed"))
    print(f"| {v:.1f} | {f('server_ms', 'p50')} ms | {f('latency_ms', 'p50')} ms | {f('latency_ms', 'p99')} ms |")
EOF
