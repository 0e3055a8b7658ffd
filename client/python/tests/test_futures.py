"""`futures` reads both layouts of an answer into the same arrays (no server needed)."""

import unittest

import numpy as np

from maip_client import futures, pb


def _points() -> pb.VehiclePrediction:
    v = pb.VehiclePrediction(vehicle_id="a")
    for k, (speeds, xs) in enumerate((([4.5, 4.0], [100000.5, 100001.25]), ([5.0, 6.0], [100001.0, 100002.0]))):
        t = v.samples.add()
        for s in range(2):
            t.points.add(t=0.2 * (s + 1), speed=speeds[s], yaw=-0.25 * k, x=xs[s], y=7.0)
    for s, mean in enumerate((4.75, 5.0)):
        v.stats.add(t=0.2 * (s + 1), speed_mean=mean)
    return v


def _packed() -> pb.VehiclePrediction:
    return pb.VehiclePrediction(
        vehicle_id="a",
        packed=pb.PackedFutures(
            samples=2,
            steps=2,
            dt=0.2,
            speed=[4.5, 4.0, 5.0, 6.0],
            yaw=[0.0, 0.0, -0.25, -0.25],
            origin_x=100000.0,
            origin_y=7.0,
            dx=[0.5, 1.25, 1.0, 2.0],
            dy=[0.0, 0.0, 0.0, 0.0],
            speed_mean=[4.75, 5.0],
            speed_std=[0.0, 0.0],
            yaw_mean=[0.0, 0.0],
            yaw_std=[0.0, 0.0],
        ),
    )


class Futures(unittest.TestCase):
    def test_both_layouts_give_the_same_arrays(self) -> None:
        a, b = futures(_points()), futures(_packed())
        for name in ("t", "speed", "yaw", "x", "y"):
            x, y = getattr(a, name), getattr(b, name)
            self.assertEqual(x.shape, y.shape, name)
            np.testing.assert_allclose(x, y, atol=1e-6, err_msg=name)
        self.assertEqual(a.speed.shape, (2, 2))
        # Sample 1 at step 1, in the map's frame (a float64 origin plus a float32 displacement).
        self.assertEqual(b.x[1, 1], 100002.0)
        self.assertEqual(b.x.dtype, np.float64)
        np.testing.assert_allclose(a.stats["speed_mean"], b.stats["speed_mean"])

    def test_what_was_left_out_has_no_rows(self) -> None:
        v = _packed()
        del v.packed.dx[:]
        del v.packed.dy[:]
        for name in ("speed_mean", "speed_std", "yaw_mean", "yaw_std"):
            del getattr(v.packed, name)[:]
        f = futures(v)
        self.assertEqual(f.speed.shape, (2, 2))
        self.assertEqual(f.x.shape, (0, 2))
        self.assertEqual(f.stats, {})


if __name__ == "__main__":
    unittest.main()
