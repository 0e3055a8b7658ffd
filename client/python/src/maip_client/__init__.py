"""A typed client for the MAIP prediction service over gRPC.

The messages are the generated `maip.v1.predictor_pb2` types (built from the service's proto
with this package); a scene may also be given as the HTTP API's JSON (the proto's canonical
JSON mapping) as a dict.
"""

from __future__ import annotations

import random
import time
from typing import TYPE_CHECKING, Any, Iterable, Iterator, Mapping, NamedTuple, Optional, Tuple, Union

import grpc
from google.protobuf import json_format

from maip.v1 import predictor_pb2 as pb
from maip.v1 import predictor_pb2_grpc as pb_grpc

if TYPE_CHECKING:
    import numpy as np

try:
    import numpy as _np

    _F32 = _np.dtype("<f4")
    _EMPTY = _np.zeros(0, dtype=_F32)
except ImportError:  # futures() needs it; the rest of the client does not
    _F32 = _EMPTY = None

__all__ = ["Client", "Futures", "MaipError", "futures", "pb", "retryable"]

#: The largest answer the client takes, bytes: the server's largest (256 vehicles, K = 100,
#: 3 s: ~18 MB in the point shape) with room to spare. grpc's default is 4 MiB, which a dense
#: scene at K = 100 passes.
MAX_RECEIVE_BYTES = 64 * 1024 * 1024
#: The largest request it sends (the server takes up to 16 MiB).
MAX_SEND_BYTES = 16 * 1024 * 1024


def retryable(err: "MaipError") -> bool:
    """Whether a failed call may succeed if tried again: the server was unreachable
    (UNAVAILABLE), or it said it is overloaded (RESOURCE_EXHAUSTED with its retry hint). A
    RESOURCE_EXHAUSTED without the hint is a limit — an answer over the message size, a
    request over the server's bounds — that the same call meets again."""
    if err.code == grpc.StatusCode.UNAVAILABLE:
        return True
    return err.code == grpc.StatusCode.RESOURCE_EXHAUSTED and err.retry_after is not None

Scene = Union[pb.PredictRequest, Mapping[str, Any]]
FrameLike = Union[pb.Frame, Mapping[str, Any]]


class MaipError(Exception):
    """The server's answer to a call that failed: its gRPC code and message."""

    def __init__(self, code: grpc.StatusCode, message: str, retry_after: Optional[float] = None):
        super().__init__(f"{code.name}: {message}")
        self.code = code
        self.message = message
        #: The server's retry hint, s (grpc-retry-pushback-ms), with an overload.
        self.retry_after = retry_after


def _error(e: grpc.RpcError) -> MaipError:
    hint = None
    for key, value in (e.trailing_metadata() or ()):
        if key == "grpc-retry-pushback-ms":
            try:
                hint = int(value) / 1000.0
            except ValueError:
                pass
    return MaipError(e.code(), e.details() or "", hint)


class Client:
    """A channel to one server's gRPC port.

    - `api_key`: sent as `authorization: Bearer <key>` (the server's `--api-key`).
    - `tls`: speak TLS, trusting the system's roots, or `ca_cert` (a PEM file) when given
      (which implies TLS).
    - `timeout`: the deadline of every call, s (it travels to the server, which drops the work
      past it).
    - `retries`: tries after the first for what [`retryable`] says may pass when tried again;
      the wait is the server's hint, else `backoff · 2ⁿ` with full jitter, at most
      `max_backoff`.
    - `max_receive_bytes`, `max_send_bytes`: the channel's message limits.
    """

    def __init__(
        self,
        target: str = "127.0.0.1:50051",
        *,
        api_key: Optional[str] = None,
        tls: bool = False,
        ca_cert: Optional[str] = None,
        timeout: Optional[float] = 5.0,
        retries: int = 3,
        backoff: float = 0.05,
        max_backoff: float = 2.0,
        max_receive_bytes: int = MAX_RECEIVE_BYTES,
        max_send_bytes: int = MAX_SEND_BYTES,
    ) -> None:
        options = [
            ("grpc.max_receive_message_length", max_receive_bytes),
            ("grpc.max_send_message_length", max_send_bytes),
        ]
        if tls or ca_cert:
            root = None
            if ca_cert:
                with open(ca_cert, "rb") as f:
                    root = f.read()
            self._channel = grpc.secure_channel(
                target, grpc.ssl_channel_credentials(root), options=options
            )
        else:
            self._channel = grpc.insecure_channel(target, options=options)
        # grpc.health.v1.Health/Check, as bytes: the health protos are not this package's.
        self._health = self._channel.unary_unary("/grpc.health.v1.Health/Check")
        self._stub = pb_grpc.PredictorStub(self._channel)
        self._metadata = (("authorization", f"Bearer {api_key}"),) if api_key else ()
        self.timeout = timeout
        self.retries = max(0, retries)
        self.backoff = backoff
        self.max_backoff = max_backoff

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self._channel.close()

    def _call(self, method: Any, request: Any, timeout: Optional[float]) -> Any:
        deadline = self.timeout if timeout is None else timeout
        for attempt in range(self.retries + 1):
            try:
                return method(request, timeout=deadline, metadata=self._metadata)
            except grpc.RpcError as e:
                err = _error(e)
                if not retryable(err) or attempt == self.retries:
                    raise err from None
                wait = err.retry_after
                if wait is None:
                    wait = random.uniform(0, min(self.max_backoff, self.backoff * 2**attempt))
                time.sleep(wait)
        raise AssertionError("unreachable")

    def predict(
        self,
        scene: Scene,
        *,
        samples: Optional[int] = None,
        seed: Optional[int] = None,
        packed: Optional[bool] = None,
        omit: Iterable[str] = (),
        timeout: Optional[float] = None,
    ) -> pb.PredictResponse:
        """K sampled futures for every vehicle of `scene` (its options overridden by
        `samples`, `seed`, `packed` and `omit` where given).

        `packed=True` asks for the PACKED layout (`VehiclePrediction.packed`: flat float
        arrays, a third of the bytes and read by [`futures`] without a message per point);
        `omit` leaves out any of "samples", "stats", "positions" (the last: packed only)."""
        request = _request(scene)
        _set_options(request.options, samples, seed, packed, omit)
        return self._call(self._stub.Predict, request, timeout)

    def stream(
        self,
        map_id: str,
        frames: Iterable[FrameLike],
        *,
        samples: Optional[int] = None,
        seed: Optional[int] = None,
        packed: Optional[bool] = None,
        omit: Iterable[str] = (),
    ) -> Iterator[Tuple[int, Union[pb.PredictResponse, MaipError]]]:
        """One `PredictStream`: yields (frame index, prediction) per frame, or (index,
        MaipError) for a frame the server refused (the stream goes on after it). Not retried,
        and without a deadline: a stream lasts as long as its frames. The options as
        [`predict`]'s."""
        options = pb.PredictOptions()
        _set_options(options, samples, seed, packed, omit)

        # A frame that does not parse here ends the stream after the frames before it, and
        # is raised then (grpc would report it only as UNKNOWN).
        unparsed: list = []

        def messages() -> Iterator[pb.PredictStreamRequest]:
            for i, f in enumerate(frames):
                try:
                    frame = f if isinstance(f, pb.Frame) else json_format.ParseDict(f, pb.Frame())
                except json_format.ParseError as e:
                    unparsed.append(ValueError(f"frame {i}: {e}"))
                    return
                if i == 0:
                    yield pb.PredictStreamRequest(map_id=map_id, frame=frame, options=options)
                else:
                    yield pb.PredictStreamRequest(frame=frame)

        try:
            for answer in self._stub.PredictStream(messages(), metadata=self._metadata):
                if answer.HasField("prediction"):
                    yield answer.frame_index, answer.prediction
                else:
                    yield answer.frame_index, MaipError(
                        _code(answer.error.code), answer.error.message
                    )
        except grpc.RpcError as e:
            raise _error(e) from None
        if unparsed:
            raise unparsed[0]

    def maps(self) -> list:
        """The maps the server serves (`MapInfo`: id, version, signal groups, …)."""
        return list(self._call(self._stub.ListMaps, pb.ListMapsRequest(), None).maps)

    def model(self) -> pb.GetModelInfoResponse:
        """The model: network, version, T_h, T_p, Δt, K limits, backend."""
        return self._call(self._stub.GetModelInfo, pb.GetModelInfoRequest(), None)

    def ready(self, timeout: float = 1.0) -> bool:
        """Whether the server says it is SERVING within `timeout`, s (its gRPC health service:
        not before it has loaded the model and cached every map, nor while it drains)."""
        try:
            # HealthCheckRequest{service: ""} is empty; HealthCheckResponse{status: SERVING}
            # is field 1 = 1.
            answer = self._health(b"", timeout=timeout, metadata=self._metadata)
        except grpc.RpcError:
            return False
        return answer == b"\x08\x01"


_OMITTABLE = ("samples", "stats", "positions")


def _set_options(
    options: pb.PredictOptions,
    samples: Optional[int],
    seed: Optional[int],
    packed: Optional[bool],
    omit: Iterable[str],
) -> None:
    if samples is not None:
        options.samples = samples
    if seed is not None:
        options.seed = seed
    if packed is not None:
        options.layout = pb.ANSWER_LAYOUT_PACKED if packed else pb.ANSWER_LAYOUT_POINTS
    for what in omit:
        if what not in _OMITTABLE:
            raise ValueError(f"omit: {what!r} is none of {', '.join(_OMITTABLE)}")
        setattr(options, f"omit_{what}", True)


class Futures(NamedTuple):
    """A vehicle's K futures as numpy arrays of shape (K, T_p) — sample k at step s is
    `[k, s]`, `t[s]` seconds after the current frame — whichever layout the answer came in.
    An array the request left out has K = 0 rows; `stats` holds the per-step statistics as
    arrays of shape (T_p,) (empty when left out)."""

    t: "np.ndarray"
    speed: "np.ndarray"
    yaw: "np.ndarray"
    x: "np.ndarray"
    y: "np.ndarray"
    stats: Mapping[str, "np.ndarray"]


_STATS = ("speed_mean", "speed_std", "yaw_mean", "yaw_std")
_TIMES: dict = {}


def _step_times(steps: int, dt: float) -> "np.ndarray":
    """`(s + 1) · dt` for each step, made once per (steps, dt) and shared read-only."""
    t = _TIMES.get((steps, dt))
    if t is None:
        import numpy as np

        t = np.arange(1, steps + 1) * dt
        t.setflags(write=False)
        _TIMES[(steps, dt)] = t
    return t


def _float_arrays(message: Any) -> dict:
    """`message`'s non-empty `repeated float` fields as float32 numpy arrays, by name, read from
    its encoding: proto3 writes such a field packed, as one run of little-endian floats, which
    numpy takes as it is — converting the field from protobuf's container goes number by
    number, several times slower."""
    import numpy as np

    names = _FLOAT_FIELDS.get(message.DESCRIPTOR.full_name)
    if names is None:
        names = {
            f.number: f.name for f in message.DESCRIPTOR.fields if f.type == f.TYPE_FLOAT
        }
        _FLOAT_FIELDS[message.DESCRIPTOR.full_name] = names
    raw = message.SerializeToString()
    buffer = bytearray(raw)  # writable arrays: one copy per message
    out = {}
    i, end = 0, len(raw)
    while i < end:
        key, i = (raw[i], i + 1) if raw[i] < 0x80 else _varint(raw, i)
        wire = key & 7
        if wire == 2:
            size, i = (raw[i], i + 1) if raw[i] < 0x80 else _varint(raw, i)
            name = names.get(key >> 3)
            if name is not None:
                out[name] = np.frombuffer(buffer, _F32, size >> 2, i)
            i += size
        elif wire == 0:
            _, i = _varint(raw, i)
        elif wire == 1:
            i += 8
        elif wire == 5:
            i += 4
        else:
            raise ValueError(f"{message.DESCRIPTOR.name}: wire type {wire} in its encoding")
    return out


_FLOAT_FIELDS: dict = {}


def _varint(raw: bytes, i: int) -> Tuple[int, int]:
    value, shift = 0, 0
    while True:
        b = raw[i]
        i += 1
        value |= (b & 0x7F) << shift
        if b < 0x80:
            return value, i
        shift += 7


def futures(vehicle: pb.VehiclePrediction) -> Futures:
    """`vehicle`'s futures as numpy arrays: from the PACKED arrays without a copy per point
    (float32, positions float64 in the map's frame), or from the POINTS messages (float64)."""
    import numpy as np

    if vehicle.HasField("packed"):
        p = vehicle.packed
        steps = p.steps
        arrays = _float_arrays(p)

        def grid(name: str) -> "np.ndarray":
            a = arrays.get(name, _EMPTY)
            return a.reshape(-1, steps) if steps else a.reshape(0, 0)

        stats = {name: arrays[name] for name in _STATS if name in arrays}
        # float32 + a Python float stays float32 in numpy 2: added in float64.
        return Futures(
            t=_step_times(steps, p.dt),
            speed=grid("speed"),
            yaw=grid("yaw"),
            x=np.add(grid("dx"), p.origin_x, dtype=np.float64),
            y=np.add(grid("dy"), p.origin_y, dtype=np.float64),
            stats=stats,
        )
    samples = vehicle.samples
    steps = len(samples[0].points) if samples else len(vehicle.stats)

    def field(name: str) -> "np.ndarray":
        return np.array(
            [[getattr(q, name) for q in s.points] for s in samples], dtype=np.float64
        ).reshape(len(samples), steps)

    stats = {
        name: np.array([getattr(q, name) for q in vehicle.stats], dtype=np.float64)
        for name in _STATS
    }
    return Futures(
        t=np.array([q.t for q in (samples[0].points if samples else vehicle.stats)]),
        speed=field("speed"),
        yaw=field("yaw"),
        x=field("x"),
        y=field("y"),
        stats=stats if len(vehicle.stats) else {},
    )


def _request(scene: Scene) -> pb.PredictRequest:
    if isinstance(scene, pb.PredictRequest):
        request = pb.PredictRequest()
        request.CopyFrom(scene)
        return request
    return json_format.ParseDict(scene, pb.PredictRequest())


def _code(name: str) -> grpc.StatusCode:
    for c in grpc.StatusCode:
        if c.name == name:
            return c
    return grpc.StatusCode.UNKNOWN
