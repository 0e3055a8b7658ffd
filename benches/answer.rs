//! The answer path of a request: from the network's K sampled (speed, yaw) futures to the bytes
//! sent — positions integrated and per-step statistics (`serve::response::vehicles`), then the
//! HTTP body (the generated proto3 JSON mapping, serde_json) or the gRPC message (prost) — and
//! a client reading each back. For 29 vehicles, K = 20, at T_p = 5 (1 s) and T_p = 15 (3 s, the
//! shipped model), in the POINTS layout, the PACKED one and PACKED without positions, to set
//! beside `engine/…/29 vehicles, K=20`.

mod common;

use std::hint::black_box;

use common::{layout, scene};
use criterion::{Criterion, criterion_group};
use maip::infer::Prediction;
use maip::serve::response;
use maip_api::v1 as pb;
use prost::Message;

fn answer(c: &mut Criterion) {
    let layout = layout();
    let (n, k) = (29, 20);
    let frames = scene(&layout, n);
    let targets: Vec<String> = frames[9].vehicles.iter().map(|v| v.id.clone()).collect();
    for steps in [5, 15] {
        // Speeds and yaws that vary by vehicle, sample and step, as a network's do (the cost
        // does not depend on their values, but constant ones could flatter the encoders).
        let len = n * k * steps;
        let speed: Vec<f32> = (0..len).map(|i| 8.0 + (i % 17) as f32 * 0.13).collect();
        let yaw: Vec<f32> = (0..len).map(|i| -3.0 + (i % 23) as f32 * 0.26).collect();
        let p = Prediction {
            vehicles: n,
            samples: k,
            steps,
            speed,
            yaw,
        };
        let shapes = [
            ("points", response::Shape::default()),
            (
                "packed",
                response::Shape {
                    packed: true,
                    ..Default::default()
                },
            ),
            (
                "packed, no positions",
                response::Shape {
                    packed: true,
                    positions: false,
                    ..Default::default()
                },
            ),
        ];
        for (name, shape) in shapes {
            shaped(
                c,
                &format!("answer/{n} vehicles, K={k}, T_p={steps}, {name}"),
                &frames,
                &targets,
                &p,
                shape,
            );
        }
    }
}

/// One shape's answer path, as a group named `name`.
fn shaped(
    c: &mut Criterion,
    name: &str,
    frames: &[maip::scene::Frame],
    targets: &[String],
    p: &Prediction,
    shape: response::Shape,
) {
    let mut group = c.benchmark_group(name);
    group.bench_function("trajectories and statistics", |b| {
        b.iter(|| black_box(response::vehicles(frames, targets, black_box(p), 10, shape).unwrap()))
    });
    let body = pb::PredictResponse {
        map_id: "intersection".into(),
        model_version: "bench".into(),
        timestamp: frames[9].time,
        vehicles: response::vehicles(frames, targets, p, 10, shape).unwrap(),
        timings: Some(pb::Timings::default()),
        ..Default::default()
    };
    group.bench_function("JSON body", |b| {
        b.iter(|| black_box(serde_json::to_vec(black_box(&body)).unwrap()))
    });
    group.bench_function("protobuf message", |b| {
        b.iter(|| black_box(black_box(&body).encode_to_vec()))
    });
    // A client's side: the same bytes read back into the generated types.
    let json = serde_json::to_vec(&body).unwrap();
    group.bench_function("reading the JSON body", |b| {
        b.iter(|| {
            black_box(serde_json::from_slice::<pb::PredictResponse>(black_box(&json)).unwrap())
        })
    });
    let wire = body.encode_to_vec();
    group.bench_function("reading the protobuf message", |b| {
        b.iter(|| black_box(pb::PredictResponse::decode(black_box(wire.as_slice())).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, answer);
bench_main!(benches);
