#!/usr/bin/env bash
# The overload bar of the queue-time budget: a release server (the shipped model and maps,
# defaults) driven by maip-load over gRPC with dense ~29-vehicle scenes (so that the server's
# work, not the transport both share these cores with, is what saturates) — its capacity
# (closed loop, 8 in flight, measured with the queue-time budget off so that refusals do not
# cut it), its unloaded latency (open loop at a fifth of that), then 3× its capacity in open
# loop for 10 s: with the defaults, with the queue-time budget off (--max-queue-ms 0), with the
# long budget only (--standing-queue-ms 50: no shorter budget once refusals begin), and with
# the compute threads at the transports' priority (--compute-nice 0).
# Prints each run's figures, the admitted p99 against 4× the unloaded p99, and how fast the
# refusals came.
#
#     scripts/overload.sh [bin dir (default target/release, built here)]
#
# With SERVER_CPUS and LOAD_CPUS (taskset lists, e.g. 0 and 1) the servers and the load
# generator run on cores of their own: the nearest this one machine comes to a generator on
# another. LOAD_FLAGS go to every maip-load run (e.g. `--connections 8`: the calls spread over
# 8 connections, as many clients' would be, instead of all on one).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SUMO_HOME="$(scripts/install-sumo.sh)"
export SUMO_HOME
bin="${1:-}"
if [[ -z "$bin" ]]; then
    cargo build --release --locked -p maip -p maip-client --bins
    bin=target/release
fi
out=out/overload
mkdir -p "$out"
episode="$out/dense-9102"
[[ -f "$episode.meta.json" ]] ||
    "$bin/maip" simulate --preset dense --seed 9102 --duration 120 --out "$episode"

pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT
# taskset execs the command: the background job's pid is the server's, for the trap.
server_cpus=() load_cpus=()
[[ -n "${SERVER_CPUS:-}" ]] && server_cpus=(taskset -c "$SERVER_CPUS")
[[ -n "${LOAD_CPUS:-}" ]] && load_cpus=(taskset -c "$LOAD_CPUS")
serve() { # <http port> <grpc port> [serve flags…]
    "${server_cpus[@]}" "$bin/maip" serve --host 127.0.0.1 --http-port "$1" --grpc-port "$2" "${@:3}" \
        >"$out/serve-$1.log" 2>&1 &
    pids+=($!)
    for _ in $(seq 200); do
        if "$bin/maip" health --addr "127.0.0.1:$2" --timeout-s 1 >/dev/null 2>&1; then
            # Ours, not a leftover on the same port.
            kill -0 "${pids[-1]}" 2>/dev/null && return
            echo "server on $2 exited (its port taken?): $out/serve-$1.log" >&2
            exit 1
        fi
        sleep 0.3
    done
    echo "server on $2 did not become ready" >&2
    exit 1
}
load() { # <name> <grpc port> [maip-load flags…]
    "${load_cpus[@]}" "$bin/maip-load" --addr "127.0.0.1:$2" --transport grpc --vehicles 29 \
        --episode "$episode" --warmup-s 2 --out "$out/$1" "${@:3}" ${LOAD_FLAGS:-} >/dev/null 2>"$out/$1.log"
}
json() { python3 -c "import json,sys; r=json.load(open('$out/$1.json')); print($2)"; }

serve 18090 15090                          # the defaults
serve 18091 15091 --max-queue-ms 0         # deadlines only
serve 18092 15092 --compute-nice 0         # compute threads not niced
serve 18093 15093 --standing-queue-ms 50   # the long budget throughout
load capacity 15091 --concurrency 8 --duration-s 10
capacity=$(json capacity "round(r['throughput_rps'])")
load unloaded 15090 --rate "$((capacity / 5))" --duration-s 10
for s in 15090 15091 15092 15093; do
    load "overload-$s" "$s" --rate "$((capacity * 3))" --duration-s 10 --timeout-ms 2000
done
echo "capacity (closed loop, 8 in flight, no budget): $capacity req/s"
for r in unloaded overload-15090 overload-15091 overload-15092 overload-15093; do
    json "$r" "'$r', r['ok'], 'ok,', sum(r['errors'].values()), 'errors; p50 / p99 ms', round(r['latency_ms']['p50'],2), round(r['latency_ms']['p99'],2), '; errors answered p50 / p99 / max ms', round(r['error_latency_ms']['p50'],2), round(r['error_latency_ms']['p99'],2), round(r['error_latency_ms']['max'],2), r['errors']"
done
unloaded=$(json unloaded "r['latency_ms']['p99']")
json overload-15090 "'bar: admitted p99', round(r['latency_ms']['p99'],2), '<= 4 x unloaded p99', round(4*$unloaded,2), r['latency_ms']['p99'] <= 4*$unloaded, '; refusals p99', round(r['error_latency_ms']['p99'],2), '<= 5 ms', r['error_latency_ms']['p99'] <= 5"
