#!/usr/bin/env bash
# Measures docs/performance.md: release servers on this machine (the shipped model and map,
# the CPU backend) driven by maip-load with scenes cut from recorded test episodes — ~6
# vehicles (data/default/test/seed-9001) and ~29 (a dense episode, recorded here first if
# missing) — over gRPC, gRPC streams and HTTP, batching on and off, K = 20. ~7 minutes.
# Every row's command is written beside it.
#
#     scripts/performance.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
cargo build --release --locked -p maip -p maip-client --bins
bin=target/release
out=out/performance
mkdir -p "$out"
default=data/default/test/seed-9001
dense=data/dense/seed-9102
[[ -f "$default.meta.json" ]] || { echo "missing $default: run maip dataset build (README)" >&2; exit 1; }
[[ -f "$dense.meta.json" ]] ||
    "$bin/maip" simulate --preset dense --seed 9102 --duration 600 --out "$dense"

pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT
serve() { # <http port> <grpc port> [serve flags…]
    "$bin/maip" serve --host 127.0.0.1 --http-port "$1" --grpc-port "$2" "${@:3}" \
        >"$out/serve-$1.log" 2>&1 &
    pids+=($!)
    "$bin/maip" health --addr "127.0.0.1:$2" --timeout-s 1 >/dev/null 2>&1 ||
        for _ in $(seq 100); do
            sleep 0.3
            "$bin/maip" health --addr "127.0.0.1:$2" --timeout-s 1 >/dev/null 2>&1 && break
        done
}
serve 18080 15051                        # batching on (the default)
serve 18081 15052 --max-batch-vehicles 1 # batching off: one request per forward pass

doc=docs/performance.md
training="$(sed -n '/^## Training/,$p' "$doc" 2>/dev/null || true)"
n=0
rows=""
commands=""
run() { # <title of the section, or -> <maip-load args…>
    n=$((n + 1))
    local cmd=(maip-load "$@" --out "$out/run-$n")
    "$bin/maip-load" "$@" --out "$out/run-$n" >/dev/null
    local row
    row="$(grep -E '^\| (grpc|http|grpc-stream) \|' "$out/run-$n.md")"
    rows+="| $n ${row}"$'\n'
    commands+="$n. \`${cmd[*]}\`"$'\n'
}
section() { # <title> <text>
    if [[ -n "$rows" ]]; then
        body+="| # | transport | load | vehicles/scene | ok | errors | req/s | vehicles/s | p50 ms | p90 ms | p99 ms | p99.9 ms | max ms | server p50 / p99 ms |"$'\n'
        body+="|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"$'\n'
        body+="$rows"$'\n'"$commands"$'\n'
        rows="" commands=""
    fi
    [[ $# -gt 0 ]] && body+="## $1"$'\n\n'"$2"$'\n\n'
    return 0
}
on=(--addr 127.0.0.1:15051)
on_http=(--addr 127.0.0.1:18080)
off=(--addr 127.0.0.1:15052)
off_http=(--addr 127.0.0.1:18081)
common=(--duration-s 10 --warmup-s 2)
body=""

section "One request at a time" "Closed loop with one request in flight: the latency of a lone client. Server: batching on (default)."
run "${on[@]}" --transport grpc --concurrency 1 --vehicles 6 --episode "$default" "${common[@]}"
run "${on_http[@]}" --transport http --concurrency 1 --vehicles 6 --episode "$default" "${common[@]}"
run "${on[@]}" --transport grpc-stream --concurrency 1 --episode "$default" "${common[@]}"
run "${on[@]}" --transport grpc --concurrency 1 --vehicles 29 --episode "$dense" "${common[@]}"
run "${on_http[@]}" --transport http --concurrency 1 --vehicles 29 --episode "$dense" "${common[@]}"

section "Open loop: a steady arrival rate" "Constant arrival rate; latency from each request's intended send time (no coordinated omission). 8 streams at 5 Hz are 8 vehicles' worth of a car's perception."
run "${on[@]}" --transport grpc --rate 40 --vehicles 6 --episode "$default" "${common[@]}"
run "${on_http[@]}" --transport http --rate 40 --vehicles 6 --episode "$default" "${common[@]}"
run "${on[@]}" --transport grpc-stream --rate 40 --streams 8 --episode "$default" "${common[@]}"
run "${on[@]}" --transport grpc --rate 10 --vehicles 29 --episode "$dense" "${common[@]}"

section "Batching on and off" "Closed loop, 8 and 32 requests in flight: the same load against a server with batching on (the default: up to 128 vehicles per forward pass) and one with \`--max-batch-vehicles 1\` (every request its own pass), one after the other. A refused client waits the server's retry hint before its next request, as a client with a retry policy does (\`maip-load\`'s default; the hint is in milliseconds, \`grpc-retry-pushback-ms\` or the HTTP error body's \`retryAfterMs\`): the errors are those refusals. Dense scenes share no passes: 8 clients × 29 vehicles are at the rasterising wall either way (docs/service.md, alternated in the engine: 1.02–1.05×), so between those two runs on and off differ by the machine's drift."
run "${on[@]}" --transport grpc --concurrency 8 --vehicles 6 --episode "$default" "${common[@]}"
run "${off[@]}" --transport grpc --concurrency 8 --vehicles 6 --episode "$default" "${common[@]}"
run "${on[@]}" --transport grpc --concurrency 32 --vehicles 6 --episode "$default" "${common[@]}"
run "${off[@]}" --transport grpc --concurrency 32 --vehicles 6 --episode "$default" "${common[@]}"
run "${on_http[@]}" --transport http --concurrency 32 --vehicles 6 --episode "$default" "${common[@]}"
run "${off_http[@]}" --transport http --concurrency 32 --vehicles 6 --episode "$default" "${common[@]}"
run "${on[@]}" --transport grpc --concurrency 8 --vehicles 29 --episode "$dense" "${common[@]}"
run "${off[@]}" --transport grpc --concurrency 8 --vehicles 29 --episode "$dense" "${common[@]}"
section

# The charts: latency against the offered rate per transport (open loop, rising rates), and
# batching on against off (closed loop, rising concurrency), from the runs' JSON reports.
curve() { # <label> <flag: --rate|--concurrency> <values, comma-separated> <maip-load args…>
    local label="$1" flag="$2" values="$3" files=() v
    shift 3
    for v in ${values//,/ }; do
        "$bin/maip-load" "$@" "$flag" "$v" --vehicles 6 --episode "$default" \
            --duration-s 5 --warmup-s 1 --out "$out/curve-$label-$v" >/dev/null
        files+=("$out/curve-$label-$v.json")
    done
    local IFS=,
    echo "$label=${files[*]}"
}
rates=50,100,200,400,600,800,1000
"$bin/maip-load" chart --load rate \
    --series "$(curve grpc --rate "$rates" "${on[@]}" --transport grpc)" \
    --series "$(curve http --rate "$rates" "${on_http[@]}" --transport http)" \
    --series "$(curve grpc-stream --rate "$rates" "${on[@]}" --transport grpc-stream)" \
    --title "Latency against offered rate (open loop, ~6 vehicles a scene, K = 20)" \
    --out docs/img/latency-rate.svg
concurrency=1,2,4,8,16,32
"$bin/maip-load" chart --load concurrency \
    --series "$(curve batching-on --concurrency "$concurrency" "${on[@]}" --transport grpc | sed 's/^batching-on=/batching on=/')" \
    --series "$(curve batching-off --concurrency "$concurrency" "${off[@]}" --transport grpc | sed 's/^batching-off=/batching off=/')" \
    --title "Batching on and off (gRPC, closed loop, ~6 vehicles a scene, K = 20)" \
    --out docs/img/batching.svg

"$bin/maip-load" "${on[@]}" --transport grpc --vehicles 6 --episode "$default" \
    --sweep-p99-ms 25 --sweep-start 20 --duration-s 6 --warmup-s 1 --out "$out/sweep" >/dev/null
sweep="$(sed '1,2d' "$out/sweep.md")"

{
    echo "# Performance"
    echo
    echo "Measured by \`scripts/performance.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores"
    echo "($(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)), release build, the shipped"
    echo "default model (\`models/maip-family\`, 3 s) on the CPU backend (NdArray) with sparse convolutions (the default), K = 20,"
    echo "server and load generator on the same machine (they share its cores). Scenes: windows"
    echo "of T_h = 10 frames from \`$default\` (about 6 vehicles) and \`$dense\` (29, the dense"
    echo "preset). Client latency percentiles come from an HDR histogram; *server* is the"
    echo "server's own \`totalMs\` (validation to answer, without the transport)."
    echo
    echo "## Latency against the offered rate, and batching"
    echo
    echo "Open loop at rising rates over each transport (5 s each after 1 s of warm-up), and"
    echo "closed loop at rising concurrency against the server with batching on and the one with"
    echo "it off; drawn from the runs' reports by \`maip-load chart\` (the runs' tables are in"
    echo "\`$out/curve-*.md\`)."
    echo
    echo "![latency against offered rate](img/latency-rate.svg)"
    echo
    echo "![batching on and off](img/batching.svg)"
    echo
    echo "$body"
    echo "## The highest rate with p99 ≤ 25 ms (6 vehicles, gRPC)"
    echo
    echo "\`maip-load ${on[*]} --transport grpc --vehicles 6 --episode $default --sweep-p99-ms 25 --sweep-start 20 --duration-s 6 --warmup-s 1\`"
    echo
    echo "$sweep"
    # The training sections (scripts/train-bench.sh and the profile) are kept as they are.
    if [[ -n "$training" ]]; then
        echo
        echo "$training"
    fi
} >"$doc"
echo "wrote $doc" >&2
