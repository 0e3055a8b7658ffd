#!/bin/sh
# POSTs the example scene to a running server's HTTP port (README, "Calling the service").
#     sh docs/examples/predict.curl.sh            # MAIP_HTTP=127.0.0.1:8080 by default
set -eu
curl -sS --fail-with-body \
    -H 'content-type: application/json' \
    -H 'x-request-timeout-ms: 2000' \
    --data @"$(dirname "$0")/scene.json" \
    "http://${MAIP_HTTP:-127.0.0.1:8080}/v1/predict"
