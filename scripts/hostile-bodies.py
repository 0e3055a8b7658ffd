"""Peak memory of `maip serve` under four concurrent hostile requests: 3 MB of empty vehicles
over gRPC (1.5 million 2-byte messages), then 3.9 MB of empty JSON objects over HTTP (1.3
million `{}`), then four PredictStreams each sending three 4 MB frames of empty pedestrians
(2 million each), each refused by its count before it is decoded. Prints the server's resident
memory before, its peak (VmHWM) and after, per transport, from a fresh server each.

    cargo build --bin maip && .venv/bin/python scripts/hostile-bodies.py [target/debug/maip]

Needs grpcio (scripts/test.sh installs it into .venv/) and Linux's /proc.
"""
import json
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

import grpc

BINARY = sys.argv[1] if len(sys.argv) > 1 else "target/debug/maip"


def start():
    srv = subprocess.Popen(
        [BINARY, "serve", "--log-json", "--http-port", "0", "--grpc-port", "0",
         "--map", "scenarios/intersection"],
        stderr=subprocess.PIPE, text=True)
    for line in srv.stderr:
        try:
            fields = json.loads(line).get("fields", {})
        except ValueError:
            continue
        if fields.get("message") == "listening":
            break
    threading.Thread(target=lambda: [None for _ in srv.stderr], daemon=True).start()
    for _ in range(600):
        try:
            urllib.request.urlopen(f"http://{fields['http']}/v2/health/ready", timeout=2)
            break
        except (urllib.error.URLError, OSError):
            time.sleep(0.2)
    time.sleep(2)
    return srv, fields["http"], fields["grpc"]


def mib(pid, key):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith(key):
            return int(line.split()[1]) // 1024


def varint(n):
    out = b""
    while True:
        low, n = n & 0x7F, n >> 7
        if not n:
            return out + bytes([low])
        out += bytes([low | 0x80])


def four(call):
    answers = []
    threads = [threading.Thread(target=lambda: answers.append(call())) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return answers


def grpc_case(http, addr):
    frame = b"\x12\x00" * 1_500_000  # Frame.vehicles: empty Vehicle messages
    msg = b"\x0a\x0cintersection" + b"\x12" + varint(len(frame)) + frame
    channel = grpc.insecure_channel(addr, options=[("grpc.max_send_message_length", 8 << 20)])
    predict = channel.unary_unary("/maip.v1.Predictor/Predict")

    def call():
        try:
            predict(msg, timeout=60)
            return "OK"
        except grpc.RpcError as e:
            return f"{e.code().name}: {e.details()[:70]}"
    return len(msg), four(call)


def http_case(http, addr):
    body = (b'{"mapId":"intersection","frames":[{"vehicles":['
            + b",".join([b"{}"] * 1_300_000) + b"]}]}")

    def call():
        req = urllib.request.Request(f"http://{http}/v1/predict", data=body,
                                     headers={"content-type": "application/json"})
        try:
            urllib.request.urlopen(req, timeout=60)
            return "200"
        except urllib.error.HTTPError as e:
            return f"{e.code}: {json.loads(e.read())['message'][:70]}"
    return len(body), four(call)


def stream_case(http, addr):
    frame = b"\x1a\x00" * 2_000_000  # Frame.pedestrians: empty Pedestrian messages
    msg = b"\x0a\x0cintersection" + b"\x12" + varint(len(frame)) + frame
    channel = grpc.insecure_channel(addr, options=[("grpc.max_send_message_length", 8 << 20)])
    stream = channel.stream_stream("/maip.v1.Predictor/PredictStream")

    def call():
        try:
            answers = list(stream(iter([msg] * 3), timeout=60))
            return f"OK ({len(answers)} answers)"
        except grpc.RpcError as e:
            return f"{e.code().name}: {e.details()[:70]}"
    return len(msg), four(call)


for name, case in [("gRPC", grpc_case), ("HTTP/JSON", http_case), ("PredictStream", stream_case)]:
    srv, http, addr = start()
    before = mib(srv.pid, "VmRSS:")
    size, answers = case(http, addr)
    time.sleep(2)
    print(f"{name}: 4 x {size / 1e6:.1f} MB -> {answers[0]}; resident {before} MiB before, "
          f"peak {mib(srv.pid, 'VmHWM:')} MiB, {mib(srv.pid, 'VmRSS:')} MiB after")
    srv.terminate()
    srv.wait()
