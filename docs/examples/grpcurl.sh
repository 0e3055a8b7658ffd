#!/bin/sh
# grpcurl through the server's reflection (no proto file): list, describe, call.
#     sh docs/examples/grpcurl.sh                 # MAIP_GRPC=127.0.0.1:50051 by default
# grpcurl is not in this project's registries, so no test runs this script; the same calls
# through reflection are tested with client/python/reflect.py.
set -eu
addr="${MAIP_GRPC:-127.0.0.1:50051}"
grpcurl -plaintext "$addr" list
grpcurl -plaintext "$addr" describe maip.v1.Predictor
grpcurl -plaintext "$addr" maip.v1.Predictor/GetModelInfo
grpcurl -plaintext -d @ "$addr" maip.v1.Predictor/Predict < "$(dirname "$0")/scene.json"
