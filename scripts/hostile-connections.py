"""The connection-flood bar: `maip serve` under a 1024 file limit, 1 100 connections that send
only `POST /v1/predict HTTP/1.1` and a Host header (half a request head) and stay open, then a
good request on a new connection over HTTP (a prediction) and gRPC (health), timed. Prints how
many of the flood's connections the server kept, how long each good request took, and
`maip_connections_{open,evicted,refused}`.

    cargo build --bin maip && .venv/bin/python scripts/hostile-connections.py [target/debug/maip]

Needs grpcio (scripts/test.sh installs it into .venv/); this process raises its own file limit.
"""
import json
import resource
import socket
import subprocess
import sys
import threading
import time
import urllib.request

import grpc

BINARY = sys.argv[1] if len(sys.argv) > 1 else "target/debug/maip"
FLOOD = 1100

soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
resource.setrlimit(resource.RLIMIT_NOFILE, (min(hard, 8192), hard))

srv = subprocess.Popen(
    ["bash", "-c", f'ulimit -n 1024 && exec "{BINARY}" serve --log-json --http-port 0 '
     "--grpc-port 0 --map scenarios/intersection"],
    stderr=subprocess.PIPE, text=True)
for line in srv.stderr:
    try:
        fields = json.loads(line).get("fields", {})
    except ValueError:
        continue
    if fields.get("message") == "listening":
        break
threading.Thread(target=lambda: [None for _ in srv.stderr], daemon=True).start()
http, grpc_addr = fields["http"], fields["grpc"]
for _ in range(600):
    try:
        urllib.request.urlopen(f"http://{http}/v2/health/ready", timeout=2)
        break
    except OSError:
        time.sleep(0.2)
host, port = http.rsplit(":", 1)
body = open("docs/examples/scene.json", "rb").read()

flood = []
for _ in range(FLOOD):
    s = socket.create_connection((host, int(port)))
    s.sendall(b"POST /v1/predict HTTP/1.1\r\nHost: maip\r\n")
    flood.append(s)
time.sleep(0.5)
alive = 0
for s in flood:
    s.setblocking(False)
    try:
        alive += s.recv(1, socket.MSG_PEEK) != b""
    except BlockingIOError:
        alive += 1
    except OSError:
        pass

started = time.monotonic()
req = urllib.request.Request(f"http://{http}/v1/predict", data=body,
                             headers={"content-type": "application/json"})
status = urllib.request.urlopen(req, timeout=5).status
http_s = time.monotonic() - started
started = time.monotonic()
with grpc.insecure_channel(grpc_addr) as ch:
    # grpc.health.v1.Health/Check with an empty request; the answer's field 1 is the status.
    check = ch.unary_unary("/grpc.health.v1.Health/Check")
    health = check(b"", timeout=5)
grpc_s = time.monotonic() - started
metrics = urllib.request.urlopen(f"http://{http}/metrics", timeout=5).read().decode()
print(f"flood: {FLOOD} half-open connections, {alive} still open after 0.5 s "
      f"(server file limit 1024)")
print(f"HTTP prediction on a new connection: {status} in {http_s * 1e3:.0f} ms")
print(f"gRPC health on a new connection: {health.hex()} (08 01: SERVING) in {grpc_s * 1e3:.0f} ms")
for l in metrics.splitlines():
    if l.startswith(("maip_connections_open", "maip_connections_evicted",
                     "maip_connections_refused")):
        print(l)
for s in flood:
    s.close()
srv.terminate()
srv.wait(timeout=30)
