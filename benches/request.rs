//! The request path before the engine: the example scene (`docs/examples/scene.json`: 10
//! frames, 7 vehicles) counted (`maip_api::prescan`) and parsed, as JSON (the HTTP body) and as
//! protobuf (the gRPC message). The counts bound what a hostile body can make the parser
//! allocate; this measures what they cost a good one beside the parse itself.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use maip_api::prescan::{self, Prescan};
use maip_api::v1 as pb;
use prost::Message;

fn request(c: &mut Criterion) {
    prescan::set_limits(10, 256);
    let json = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/examples/scene.json"
    ))
    .expect("the example scene");
    let req: pb::PredictRequest = serde_json::from_slice(&json).expect("the example parses");
    let wire = req.encode_to_vec();
    let mut group = c.benchmark_group(format!(
        "request/example scene ({} B JSON, {} B protobuf)",
        json.len(),
        wire.len()
    ));
    group.bench_function("JSON counts", |b| {
        b.iter(|| prescan::json_request(black_box(&json)).unwrap())
    });
    group.bench_function("JSON parse", |b| {
        b.iter(|| {
            black_box(serde_json::from_slice::<pb::PredictRequest>(black_box(&json)).unwrap())
        })
    });
    group.bench_function("protobuf counts", |b| {
        b.iter(|| pb::PredictRequest::prescan(black_box(&wire)).unwrap())
    });
    group.bench_function("protobuf decode", |b| {
        b.iter(|| black_box(pb::PredictRequest::decode(black_box(wire.as_slice())).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, request);
criterion_main!(benches);
