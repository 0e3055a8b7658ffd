//! A map registration's cost on the server: the net read within bounds (gzip inflated, the XML
//! scanned, deserialised), the layout built and X1 rasterised (`maps::register::build`, what a
//! `PUT /v1/maps/{id}` does before the swap), and the static features a first request for it
//! computes (CNN1 → FC1, a cache miss). Shipped nets: the smallest and the largest; and a
//! district's (a 24 × 24 grid of signalised junctions, 13 MB, 36 755 connections, which
//! netgenerate writes here: SUMO as the tests install it), centred on one junction.
//!
//!     cargo bench --bench maps

use std::hint::black_box;
use std::io::Write;
use std::path::Path;
use std::time::SystemTime;

use criterion::{Criterion, criterion_group, criterion_main};
use maip::serve::maps::register;
use maip_api::v1 as pb;

fn registration(name: &str) -> pb::RegisterMapRequest {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let s = maip::scenario::Scenario::load(&root.join("scenarios").join(name)).unwrap();
    s.registration(Some(&format!("bench-{name}"))).unwrap()
}

/// A district's net: netgenerate's grid, two lanes each way, signals, sidewalks and crossings.
fn district(dir: &Path) -> pb::RegisterMapRequest {
    let sumo = maip::sim::Sumo::locate(None)
        .expect("the district net is made by netgenerate: install SUMO (scripts/install-sumo.sh)");
    let net = dir.join("district.net.xml");
    let mut cmd = sumo.command("netgenerate");
    cmd.args([
        "--grid",
        "--grid.number",
        "24",
        "--grid.length",
        "120",
        "--default.lanenumber",
        "2",
        "--tls.guess",
        "true",
        "--sidewalks.guess",
        "true",
        "--crossings.guess",
        "true",
        "-o",
    ])
    .arg(&net);
    sumo.run("netgenerate", &mut cmd).unwrap();
    pb::RegisterMapRequest {
        map_id: "bench-district".into(),
        net: std::fs::read(&net).unwrap(),
        junction: "L12".into(),
        area_half_size_m: 50.0,
        signal_groups: vec![],
    }
}

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let device = maip::serve::Backend::Cpu.device().unwrap();
    let artifact = maip::model::Artifact::load(&root.join("models/maip-family"), &device).unwrap();
    let mut group = c.benchmark_group("register");
    for name in ["y-junction", "five-arm"] {
        let plain = registration(name);
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
        gz.write_all(&plain.net).unwrap();
        let gzipped = pb::RegisterMapRequest {
            net: gz.finish().unwrap(),
            ..plain.clone()
        };
        let max = register::DEFAULT_MAX_NET_BYTES;
        let at = SystemTime::now();
        let kb = plain.net.len() / 1024;
        group.bench_function(format!("{name} ({kb} KB net)/build"), |b| {
            b.iter(|| {
                black_box(register::build(black_box(&plain), &artifact.meta, max, at).unwrap())
            })
        });
        group.bench_function(format!("{name} ({kb} KB net)/build from gzip"), |b| {
            b.iter(|| {
                black_box(register::build(black_box(&gzipped), &artifact.meta, max, at).unwrap())
            })
        });
        let entry = register::build(&plain, &artifact.meta, max, at).unwrap();
        group.bench_function(format!("{name} ({kb} KB net)/static features"), |b| {
            b.iter(|| {
                black_box(maip::serve::worker::static_features(
                    &artifact, &entry, &device,
                ))
            })
        });
    }
    let dir = tempfile::tempdir().unwrap();
    let plain = district(dir.path());
    let mb = plain.net.len() as f64 / 1e6;
    let max = register::DEFAULT_MAX_NET_BYTES;
    let at = SystemTime::now();
    group.sample_size(10);
    group.bench_function(format!("district ({mb:.0} MB net)/build"), |b| {
        b.iter(|| black_box(register::build(black_box(&plain), &artifact.meta, max, at).unwrap()))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
