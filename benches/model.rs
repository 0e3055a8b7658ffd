//! The network's cost on the CPU: K = 20 sampled futures for every vehicle of a 6- and a
//! 29-vehicle scene (decoder only, static branch cached, inputs already built), on NdArray (the
//! service's CPU backend) and flex (with `--features flex`); one Adam step on a batch of 64
//! (training samples/s = 64 / time), with burn's dense convolutions and over the active cells; the service's model-worker pass after the host
//! convolutions by batch size, which is what batching several requests into one pass can
//! amortise; and the latent noise such a pass draws. Sizes are the paper's at the default 1 m
//! grid (100 × 100 cells); the weights are fresh (the cost does not depend on their values).

mod common;

use std::hint::black_box;

#[cfg(feature = "train")]
use burn::optim::{AdamConfig, GradientsParams};
use burn::tensor::Device;
use common::{layout, scene};
use criterion::{BatchSize, Criterion, criterion_group};
use maip::features::{FeatureBuilder, Normalizer, TargetScale};
use maip::infer::{Convolver, Sampler};
#[cfg(feature = "train")]
use maip::model::loss::loss;
#[cfg(feature = "train")]
use maip::model::loss::normal;
use maip::model::{ModelConfig, ModelKind};
use rand::SeedableRng;
use rand::rngs::StdRng;
#[cfg(feature = "train")]
use {
    burn::tensor::{Tensor, TensorData},
    maip::features::{STATE_FEATURES, SparseRasters},
    maip::model::active::{ActivePlan, stack_shapes},
};

/// NdArray, and flex in a build with it (`--features flex`, or `train`).
#[allow(deprecated)] // NdArray is the design's serving backend; burn 0.22 deprecates it
fn backends() -> Vec<(&'static str, Device)> {
    [
        Some(("ndarray", Device::ndarray())),
        #[cfg(feature = "flex")]
        Some(("flex", Device::flex())),
    ]
    .into_iter()
    .flatten()
    .collect()
}

fn inference(c: &mut Criterion) {
    let layout = layout();
    let norm = Normalizer::identity();
    let builder = FeatureBuilder::new(&layout, 10, norm.clone()).unwrap();
    for kind in [ModelKind::Maip, ModelKind::MaipRecursive] {
        let config = ModelConfig::of(kind);
        for (name, device) in backends() {
            let model = config.init(&device);
            let sampler = Sampler {
                model: &model,
                normalizer: &norm,
                scales: &[TargetScale::IDENTITY],
                horizon: config.horizon,
                convolver: Convolver::Device,
                model_frame: config.frame(),
                max_curvature: None,
            };
            let st = model.static_features(builder.x1_tensor(&device));
            for n in [6, 29] {
                let frames = scene(&layout, n);
                let ids: Vec<String> = frames[9].vehicles.iter().map(|v| v.id.clone()).collect();
                let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
                let batch = builder.build(&frames, &ids).unwrap();
                let mut rng = StdRng::seed_from_u64(1);
                c.bench_function(&format!("{kind}/{name}/{n} vehicles, K=20"), |b| {
                    b.iter_batched(
                        || batch.clone(),
                        |batch| black_box(sampler.sample(&st, batch, 20, &mut rng, &device)),
                        BatchSize::LargeInput,
                    )
                });
            }
        }
    }
}

#[cfg(feature = "train")]
fn training(c: &mut Criterion) {
    let layout = layout();
    let builder = FeatureBuilder::new(&layout, 10, Normalizer::identity()).unwrap();
    let frames = scene(&layout, 29);
    let ids: Vec<String> = frames[9].vehicles.iter().map(|v| v.id.clone()).collect();
    let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
    // 64 samples: the 29-vehicle scene's batch, twice and a bit.
    let mut batch = builder.build(&frames, &ids).unwrap();
    batch.extend(builder.build(&frames, &ids).unwrap());
    batch.extend(builder.build(&frames, &ids[..6]).unwrap());
    let config = ModelConfig::new();
    let mut group = c.benchmark_group("train step");
    group.sample_size(10);
    for (name, device) in backends() {
        let device = device.autodiff();
        let mut model = config.init(&device);
        let mut optim = AdamConfig::new().init();
        let x1 = builder.x1_tensor(&device);
        let mut rng = StdRng::seed_from_u64(1);
        group.bench_function(format!("maip/{name}/batch 64"), |b| {
            b.iter_batched(
                || batch.clone(),
                |batch| {
                    let y = normal(&mut rng, batch.len(), config.horizon * 2, &device);
                    let eps = normal(&mut rng, batch.len(), config.latent, &device);
                    let t = batch.into_tensors(&device);
                    let st = model.static_features(x1.clone());
                    let x_out = model.encode(&st, t.x2, t.x3, t.x4);
                    let l = loss(&model, x_out, y, None, eps, 1.0);
                    let grads = GradientsParams::from_grads(l.total.backward(), &model);
                    model = optim.step(1e-3, model.clone(), grads);
                },
                BatchSize::LargeInput,
            )
        });
        // The same step over the rasters' active cells (`maip train`'s default), the plans
        // built inside the timing (training builds them on its batch thread).
        let cells = layout.grid.cells;
        let x1_plan = ActivePlan::new(
            &SparseRasters::from_dense(&layout.x1, cells * cells),
            1,
            &stack_shapes(&config, 1),
        );
        let shapes = stack_shapes(&config, config.history);
        group.bench_function(format!("maip/{name}/batch 64/active cells"), |b| {
            b.iter_batched(
                || batch.clone(),
                |batch| {
                    let n = batch.len();
                    let y = normal(&mut rng, n, config.horizon * 2, &device);
                    let eps = normal(&mut rng, n, config.latent, &device);
                    let x2 = ActivePlan::new(&batch.x2, n, &shapes);
                    let x3 = ActivePlan::new(&batch.x3, n, &shapes);
                    let x4 = TensorData::new(batch.x4, [n, batch.history, STATE_FEATURES]);
                    let st = model.static_features_active(&x1_plan, &device);
                    let x_out =
                        model.encode_active(&st, &x2, &x3, Tensor::from_data(x4, &device), &device);
                    let l = loss(&model, x_out, y, None, eps, 1.0);
                    let grads = GradientsParams::from_grads(l.total.backward(), &model);
                    model = optim.step(1e-3, model.clone(), grads);
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

/// What the service's model worker runs per forward pass: CNN2's and CNN3's convolutions
/// already done on the host (as the rasterising threads do them), the rest of the network for
/// 6, 12, 24 and 48 vehicles in one pass, in a one-thread pool as the worker runs it. The
/// per-vehicle time against the batch size is what batching can amortise.
fn worker_pass(c: &mut Criterion) {
    let layout = layout();
    let norm = Normalizer::identity();
    let builder = FeatureBuilder::new(&layout, 10, norm.clone()).unwrap();
    let config = ModelConfig::of(ModelKind::Maip);
    #[allow(deprecated)]
    let device = Device::ndarray();
    let model = config.init(&device);
    let branches = model.sparse_branches(config.grid_cells, false).unwrap();
    let sampler = Sampler {
        model: &model,
        normalizer: &norm,
        scales: &[TargetScale::IDENTITY],
        horizon: config.horizon,
        convolver: Convolver::Host(std::sync::Arc::new(branches)),
        model_frame: config.frame(),
        max_curvature: None,
    };
    let st = model.static_features(builder.x1_tensor(&device));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let frames = scene(&layout, 6);
    let ids: Vec<String> = frames[9].vehicles.iter().map(|v| v.id.clone()).collect();
    let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
    let one = sampler
        .convolver
        .prepare(builder.build(&frames, &ids).unwrap());
    let mut group = c.benchmark_group("worker pass after host convolutions");
    for requests in [1, 2, 4, 8] {
        let mut prepared = one.clone();
        for _ in 1..requests {
            prepared.extend(one.clone());
        }
        let n = prepared.len();
        group.throughput(criterion::Throughput::Elements(n as u64));
        let mut rng = StdRng::seed_from_u64(1);
        group.bench_function(format!("{n} vehicles, K=20"), |b| {
            b.iter_batched(
                || prepared.clone(),
                |p| {
                    let mut noise = maip::infer::FromRng::new(&mut rng);
                    pool.install(|| {
                        black_box(sampler.sample_prepared(&st, p, 20, &mut noise, &device))
                    })
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

/// The latent noise of a 29-vehicle pass, K = 20, 2-d latent (the shipped models'): the
/// quasi-random set against independent draws.
fn latent_draws(c: &mut Criterion) {
    use maip::infer::{Draws, FromRng, Noise};
    let mut group = c.benchmark_group("latent draws");
    for draws in [Draws::Quasi, Draws::Independent] {
        let mut rng = StdRng::seed_from_u64(1);
        group.bench_function(format!("{draws:?}, 29 vehicles, K=20"), |b| {
            b.iter(|| black_box(FromRng::with(&mut rng, draws).draw(29, 20, 2)))
        });
    }
    group.finish();
}

#[cfg(feature = "train")]
criterion_group!(benches, inference, training, worker_pass, latent_draws);
// The training step needs the `train` feature (`cargo bench --features train --bench model`).
#[cfg(not(feature = "train"))]
criterion_group!(benches, inference, worker_pass, latent_draws);
bench_main!(benches);
