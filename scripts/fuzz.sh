#!/usr/bin/env bash
# Runs each cargo-fuzz target (fuzz/fuzz_targets/) for a bounded time and prints libFuzzer's
# final figures. Needs a nightly toolchain (rustup toolchain install nightly); installs
# cargo-fuzz (pinned) when it is missing. A crash leaves its input under fuzz/artifacts/<target>/
# and fails the script.
#
#     scripts/fuzz.sh            # 60 s per target
#     scripts/fuzz.sh 600        # 10 min per target
#     scripts/fuzz.sh 60 rasterise
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(json_request protobuf_request rasterise)
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
    cargo install --locked cargo-fuzz --version 0.13.2
fi
# Seeds: the example requests the docs use, as each decoder reads them.
mkdir -p fuzz/corpus/json_request fuzz/corpus/protobuf_request fuzz/corpus/rasterise
cp docs/examples/*.json fuzz/corpus/json_request/ 2>/dev/null || true
for t in "${targets[@]}"; do
    echo "== $t: ${seconds} s"
    # -rss_limit_mb: a request the limits let through must fit in 2 GB.
    log="fuzz/artifacts/$t.log"
    mkdir -p fuzz/artifacts
    status=0
    cargo +nightly fuzz run --fuzz-dir fuzz "$t" -- \
        -max_total_time="$seconds" -rss_limit_mb=2048 -print_final_stats=1 >"$log" 2>&1 ||
        status=$?
    grep -E "^(Done|stat::|==[0-9]+==ERROR|SUMMARY)" "$log" || true
    if [ "$status" -ne 0 ]; then
        # A build error, or a crash (its input under fuzz/artifacts/<target>/).
        tail -30 "$log" >&2
        echo "$t: failed (exit $status); the whole output is in $log" >&2
        exit 1
    fi
done
