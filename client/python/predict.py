"""A MAIP gRPC client in Python, from stubs generated out of proto/ by grpcio-tools.

    python -m grpc_tools.protoc -I proto --python_out=gen --grpc_python_out=gen \
        proto/maip/v1/predictor.proto
    PYTHONPATH=gen python client/python/predict.py --addr 127.0.0.1:50051 \
        --scene docs/examples/scene.json

The scene file is the HTTP API's JSON, which is the proto's canonical JSON mapping, so
protobuf's own json_format reads it into a PredictRequest unchanged. Prints one JSON line
per vehicle: its id, K, and the mean of its samples' last points.
"""

import argparse
import json
import sys

import grpc
from google.protobuf import json_format

from maip.v1 import predictor_pb2, predictor_pb2_grpc


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--addr", default="127.0.0.1:50051")
    p.add_argument("--scene", required=True)
    p.add_argument("--timeout", type=float, default=5.0, help="deadline, s")
    a = p.parse_args()

    with open(a.scene, encoding="utf-8") as f:
        request = json_format.Parse(f.read(), predictor_pb2.PredictRequest())
    with grpc.insecure_channel(a.addr) as channel:
        stub = predictor_pb2_grpc.PredictorStub(channel)
        try:
            response = stub.Predict(request, timeout=a.timeout)
        except grpc.RpcError as e:
            print(f"{e.code().name}: {e.details()}", file=sys.stderr)
            return 1
    for v in response.vehicles:
        ends = [s.points[-1] for s in v.samples]
        print(json.dumps({
            "vehicle": v.vehicle_id,
            "samples": len(v.samples),
            "t": ends[0].t,
            "x": sum(e.x for e in ends) / len(ends),
            "y": sum(e.y for e in ends) / len(ends),
            "speed": sum(e.speed for e in ends) / len(ends),
        }))
    print(json.dumps({"model": response.model_version,
                      "server_ms": response.timings.total_ms}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
