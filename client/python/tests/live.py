"""The installed package against a live server (tests/integration/examples.rs runs it).

    python client/python/tests/live.py --addr localhost:PORT --api-key KEY --ca-cert ca.pem \
        --scene docs/examples/scene.json

Prints one JSON object: what each call gave.
"""

import argparse
import json

import grpc

import numpy as np

from maip_client import Client, MaipError, futures


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--addr", required=True)
    p.add_argument("--api-key", required=True)
    p.add_argument("--ca-cert", required=True)
    p.add_argument("--scene", required=True)
    a = p.parse_args()
    with open(a.scene, encoding="utf-8") as f:
        scene = json.load(f)
    out = {}
    with Client(a.addr, ca_cert=a.ca_cert, retries=0) as anonymous:
        try:
            anonymous.model()
            out["without_key"] = "OK"
        except MaipError as e:
            out["without_key"] = e.code.name
    with Client(a.addr, api_key=a.api_key, ca_cert=a.ca_cert) as maip:
        out["ready"] = maip.ready(timeout=5.0)
        model = maip.model()
        out["horizon_frames"] = model.horizon_frames
        out["maps"] = [m.id for m in maip.maps()]
        answer = maip.predict(scene, samples=5, seed=11)
        out["vehicles"] = [v.vehicle_id for v in answer.vehicles]
        out["samples"] = [len(v.samples) for v in answer.vehicles]
        out["points"] = len(answer.vehicles[0].samples[0].points)
        # The same scene and seed in the packed layout: the same numbers as arrays.
        packed = maip.predict(scene, samples=5, seed=11, packed=True)
        worst = 0.0
        for v, w in zip(answer.vehicles, packed.vehicles):
            fp, fq = futures(v), futures(w)
            for name in ("speed", "x", "y"):
                worst = max(worst, float(np.abs(getattr(fp, name) - getattr(fq, name)).max()))
            turn = np.angle(np.exp(1j * (fp.yaw - fq.yaw)))
            worst = max(worst, float(np.abs(turn).max()))
        out["packed_shape"] = list(futures(packed.vehicles[0]).speed.shape)
        out["packed_max_difference"] = worst
        bare = maip.predict(scene, samples=5, seed=11, packed=True, omit=["positions", "stats"])
        first = futures(bare.vehicles[0])
        out["bare_shapes"] = [list(first.x.shape), len(first.stats)]
        # A stream of the scene's frames, the third one broken (NaN, as proto JSON writes
        # it): refused alone by the server.
        frames = scene["frames"]
        broken = json.loads(json.dumps(frames[2]))
        broken["vehicles"][0]["x"] = "NaN"
        sent = frames[:2] + [broken] + frames[3:]
        answers = list(maip.stream(scene["mapId"], sent, samples=3))
        out["stream"] = [
            [i, a.code.name if isinstance(a, MaipError) else len(a.vehicles)] for i, a in answers
        ]
        # An answer over grpc's default 4 MiB: 70 vehicles (the scene's, copied along the
        # road a metre apart) at K = 100.
        crowd = json.loads(json.dumps(scene))
        for f in crowd["frames"]:
            base = f["vehicles"]
            f["vehicles"] = [
                {**v, "id": f"{v['id']}-{n}", "y": v.get("y", 0.0) + 0.05 * n}
                for n in range(-(-70 // len(base)))
                for v in base
            ][:70]
        big = maip.predict(crowd, samples=100, seed=1)
        out["big_answer_bytes"] = big.ByteSize()
        out["big_answer_vehicles"] = len(big.vehicles)
        try:
            maip.predict({**scene, "mapId": "nowhere"})
        except MaipError as e:
            out["unknown_map"] = e.code.name
    with Client(a.addr, api_key=a.api_key, retries=0) as plain:
        try:
            plain.model()
            out["plaintext_to_tls"] = "OK"
        except MaipError as e:
            out["plaintext_to_tls"] = e.code.name
    print(json.dumps(out))


if __name__ == "__main__":
    main()
