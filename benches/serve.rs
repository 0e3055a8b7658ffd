//! The engine's cost per request, everything but the transports: validation, rasterising
//! (X2, X3, X4), the model worker's queue and forward pass (shipped MAIP, K = 20, static
//! branch cached) and assembling the answer (integrated x/y, per-step statistics). Scenes of 6
//! and 29 vehicles; then 8 clients (`MAIP_BENCH_CLIENTS`) sending 6-vehicle requests in a
//! closed loop with batching on (their requests share forward passes) and off
//! (`max_batch_vehicles` 1: one request per pass). Their ratio drifts with the machine between
//! the two measurements; `benches/batching.rs` measures it in alternating windows.
//! `MAIP_BENCH_BACKEND=flex` or `wgpu` (in a build with that feature) runs the network on
//! another backend than NdArray; `MAIP_BENCH_CONVOLUTIONS=dense` runs CNN2's and CNN3's
//! convolutions densely in burn instead of sparsely on the host.

mod common;

use std::hint::black_box;

use common::engine::{engine, label, request};
use criterion::{Criterion, Throughput, criterion_group};

fn one_request(c: &mut Criterion) {
    let rt = tokio::runtime::Runtime::new().unwrap();
    let e = engine(&rt, 128);
    let mut group = c.benchmark_group(format!("engine/{}", label()));
    for n in [6, 29] {
        let req = request(n);
        group.throughput(Throughput::Elements(n as u64));
        group.bench_function(format!("{n} vehicles, K=20"), |b| {
            b.iter(|| black_box(rt.block_on(e.predict(req.clone(), None)).unwrap()))
        });
    }
    group.finish();
}

/// `MAIP_BENCH_CLIENTS` (8) clients, each sending its next 6-vehicle request as soon as its
/// last is answered (a closed loop, as `maip-load --concurrency 8` drives a server): the time
/// per round of answers in steady state, with batching on (passes share whatever is queued)
/// and off (one request per pass).
fn concurrent(c: &mut Criterion) {
    let clients: u64 = std::env::var("MAIP_BENCH_CLIENTS")
        .map_or(8, |c| c.parse().expect("MAIP_BENCH_CLIENTS: a count"));
    let rt = tokio::runtime::Runtime::new().unwrap();
    let mut group = c.benchmark_group(format!("engine/{}/{clients} clients × 6 vehicles", label()));
    group.throughput(Throughput::Elements(clients * 6));
    group.sample_size(20);
    for (name, max_batch) in [("batching on", 128), ("batching off", 1)] {
        let e = engine(&rt, max_batch);
        let req = request(6);
        group.bench_function(name, |b| {
            b.iter_custom(|rounds| {
                rt.block_on(async {
                    let started = std::time::Instant::now();
                    let clients: Vec<_> = (0..clients)
                        .map(|_| {
                            let (e, r) = (e.clone(), req.clone());
                            tokio::spawn(async move {
                                for _ in 0..rounds {
                                    black_box(e.predict(r.clone(), None).await.unwrap());
                                }
                            })
                        })
                        .collect();
                    for c in clients {
                        c.await.unwrap();
                    }
                    started.elapsed()
                })
            })
        });
    }
    group.finish();
}

criterion_group!(benches, one_request, concurrent);
bench_main!(benches);
