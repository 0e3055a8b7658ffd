//! All model inputs (X̂2, X3, X4 for every vehicle, T_h = 10) of a 6- and a 29-vehicle scene,
//! on the shipped map at the default 1 m grid; the same batch moved into burn tensors; and the
//! shipped model's CNN2 and CNN3 over it on the host, as the service runs them.

mod common;

use std::hint::black_box;

use common::{layout, scene};
use criterion::{BatchSize, Criterion, criterion_group};
use maip::features::{FeatureBuilder, Normalizer};

fn inputs(c: &mut Criterion) {
    let layout = layout();
    #[allow(deprecated)] // NdArray is the design's serving backend; burn 0.22 deprecates it
    let device = burn::tensor::Device::ndarray();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let artifact =
        maip::model::Artifact::load(&root.join(common::engine::model()), &device).unwrap();
    // The model's inputs (its frame), with X4 unnormalised: the cost is the same.
    let builder = FeatureBuilder::new(&layout, 10, Normalizer::identity())
        .unwrap()
        .with_frame(artifact.meta.model.frame());
    let branches = artifact
        .sparse_branches()
        .expect("the shipped model has convolutions");
    for n in [6, 29] {
        let frames = scene(&layout, n);
        let ids: Vec<String> = frames[9].vehicles.iter().map(|v| v.id.clone()).collect();
        let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
        c.bench_function(&format!("features/{n} vehicles"), |b| {
            b.iter(|| black_box(builder.build(black_box(&frames), &ids).unwrap()))
        });
        let batch = builder.build(&frames, &ids).unwrap();
        c.bench_function(&format!("features/{n} vehicles, host convolutions"), |b| {
            b.iter(|| {
                black_box(branches.convolve(batch.x1.as_ref(), &batch.x2, &batch.x3, batch.len()))
            })
        });
        c.bench_function(&format!("features/{n} vehicles into tensors"), |b| {
            b.iter_batched(
                || batch.clone(),
                |batch| black_box(batch.into_tensors(&device)),
                BatchSize::LargeInput,
            )
        });
    }
}

criterion_group!(benches, inputs);
bench_main!(benches);
