"""A Python caller's cost of an answer, in the POINTS and the PACKED layout, against a running
server: the whole `Client.predict` call (grpcio with upb: the wire and decoding), the server's
own time (`timings.total_ms`), and reading every vehicle's K futures into arrays afterwards.
Layouts alternate call by call; medians. Prints a Markdown table.

    .venv/bin/python scripts/python-client-bench.py --addr 127.0.0.1:50051 \
        --scene docs/examples/scene.json --episode data/dense/seed-9102 --calls 200

A scene is a JSON file (the HTTP API's request) or the window of an episode (`maip simulate`'s
`<base>.frames.ndjson.gz`) whose current frame has the most vehicles.
"""

import argparse
import gzip
import json
import statistics
import time

from google.protobuf import json_format

from maip_client import Client, futures, pb


def episode_scene(base: str, history: int) -> dict:
    with gzip.open(f"{base}.frames.ndjson.gz", "rt", encoding="utf-8") as f:
        frames = [json.loads(line) for line in f]
    with open(f"{base}.meta.json", encoding="utf-8") as f:
        map_id = json.load(f)["scenario"]
    end = max(range(history - 1, len(frames)), key=lambda t: len(frames[t]["vehicles"]))

    def wire(fr: dict) -> dict:
        return {
            "timestamp": fr["time"],
            "vehicles": [
                {k: v[k] for k in ("id", "x", "y", "yaw", "speed", "length", "width")}
                | {"acceleration": v["accel"]}
                for v in fr["vehicles"]
            ],
            "pedestrians": [{k: p[k] for k in ("id", "x", "y")} for p in fr["pedestrians"]],
            "signals": [
                {"id": g, "colour": f"SIGNAL_COLOUR_{c.upper()}"} for g, c in fr["signals"].items()
            ],
        }

    return {"mapId": map_id, "frames": [wire(fr) for fr in frames[end + 1 - history : end + 1]]}


def as_lists(answer) -> list:
    """Today's reading of the POINTS answer: every point's numbers into Python lists."""
    return [
        [[(p.speed, p.yaw, p.x, p.y) for p in s.points] for s in v.samples] for v in answer.vehicles
    ]


def as_arrays(answer) -> list:
    return [futures(v) for v in answer.vehicles]


def measure(client: Client, scene: pb.PredictRequest, calls: int) -> dict:
    runs = {layout: {"call": [], "server": [], "lists": [], "arrays": [], "bytes": 0}
            for layout in ("points", "packed")}
    for i in range(calls + 10):
        for layout in ("points", "packed") if i % 2 == 0 else ("packed", "points"):
            started = time.perf_counter()
            answer = client.predict(scene, samples=20, seed=i, packed=layout == "packed")
            call = time.perf_counter() - started
            started = time.perf_counter()
            as_arrays(answer)
            arrays = time.perf_counter() - started
            started = time.perf_counter()
            if layout == "points":
                as_lists(answer)
            lists = time.perf_counter() - started
            if i < 10:  # warm-up
                continue
            r = runs[layout]
            r["call"].append(call * 1e3)
            r["server"].append(answer.timings.total_ms)
            r["arrays"].append(arrays * 1e3)
            r["lists"].append(lists * 1e3)
            r["bytes"] = answer.ByteSize()
            r["vehicles"] = len(answer.vehicles)
    return runs


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--addr", default="127.0.0.1:50051")
    p.add_argument("--scene", action="append", default=[])
    p.add_argument("--episode", action="append", default=[])
    p.add_argument("--calls", type=int, default=200)
    a = p.parse_args()
    scenes = []
    for path in a.scene:
        with open(path, encoding="utf-8") as f:
            scenes.append((path, json.load(f)))
    with Client(a.addr, timeout=10.0) as client:
        history = client.model().history_frames
        scenes += [(base, episode_scene(base, history)) for base in a.episode]
        print("| scene | vehicles | layout | answer bytes | call p50 ms | server p50 ms "
              "| call / server | into arrays p50 ms | into lists p50 ms |")
        print("|---|---:|---|---:|---:|---:|---:|---:|---:|")
        for name, scene in scenes:
            # Parsed once, as a caller holding its scene as messages would.
            runs = measure(client, json_format.ParseDict(scene, pb.PredictRequest()), a.calls)
            for layout, r in runs.items():
                call, server = statistics.median(r["call"]), statistics.median(r["server"])
                lists = f"{statistics.median(r['lists']):.3f}" if layout == "points" else "—"
                print(f"| `{name}` | {r['vehicles']} | {layout} | {r['bytes']} | {call:.2f} "
                      f"| {server:.2f} | {call / server:.2f}× "
                      f"| {statistics.median(r['arrays']):.3f} | {lists} |")


if __name__ == "__main__":
    main()
