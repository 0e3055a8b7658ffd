//! An engine on the shipped model and map, as `maip serve` builds it, and a request for it.
//! `MAIP_BENCH_BACKEND=flex` or `wgpu` (in a build with that feature) runs the network on
//! another backend than NdArray; `MAIP_BENCH_CONVOLUTIONS=dense` runs CNN2's and CNN3's
//! convolutions densely in burn instead of sparsely on the host. `MAIP_BENCH_MODEL` names
//! another artifact than the default (`models/maip-family`, 3 s), e.g. `models/maip` (1 s).

use std::path::Path;

use maip::serve::{Backend, Engine, Settings, maps::MapRegistry};
use maip_api::v1 as pb;

pub fn backend() -> Backend {
    use clap::ValueEnum;
    std::env::var("MAIP_BENCH_BACKEND").map_or(Backend::Cpu, |b| {
        Backend::from_str(&b, true).expect("MAIP_BENCH_BACKEND: cpu, flex or wgpu")
    })
}

pub fn dense() -> bool {
    std::env::var("MAIP_BENCH_CONVOLUTIONS").as_deref() == Ok("dense")
}

/// Backend and convolution mode, for the benchmark names.
pub fn label() -> String {
    let first = if dense() { "dense" } else { "sparse" };
    format!("{}/{first}", backend().name())
}

/// The artifact the benchmarks run: `MAIP_BENCH_MODEL`, else what `maip serve` loads.
pub fn model() -> std::path::PathBuf {
    std::env::var_os("MAIP_BENCH_MODEL").map_or_else(|| Settings::defaults().model, Into::into)
}

pub fn engine(rt: &tokio::runtime::Runtime, max_batch_vehicles: usize) -> Engine {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut s = Settings::defaults();
    s.backend = backend();
    s.max_batch_vehicles = max_batch_vehicles;
    if dense() {
        s.convolutions = maip::serve::Convolutions::Dense;
    }
    let device = s.backend.device().unwrap();
    let artifact = maip::model::Artifact::load(&root.join(model()), &device).unwrap();
    let maps = MapRegistry::load(&[root.join("scenarios/intersection")], &artifact.meta).unwrap();
    let e = Engine::start(artifact, device, maps, s.engine()).unwrap();
    assert!(rt.block_on(e.wait_ready(std::time::Duration::from_secs(60))));
    e
}

pub fn request(n: usize) -> pb::PredictRequest {
    let layout = super::layout();
    pb::PredictRequest {
        map_id: "intersection".into(),
        frames: super::scene(&layout, n)
            .iter()
            .map(maip::scene::Frame::to_wire)
            .collect(),
        options: Some(pb::PredictOptions {
            samples: 20,
            seed: Some(1),
            ..Default::default()
        }),
    }
}
