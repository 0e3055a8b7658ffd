//! The network on small random inputs: shapes, the cached static branch, eq. 5's KL term,
//! save → load, and learning.

use burn::module::Module;
#[cfg(feature = "train")]
use burn::optim::{AdamConfig, GradientsParams};
use burn::tensor::{Device, Tensor, TensorData};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

use super::loss::kl_divergence;
#[cfg(feature = "train")]
use super::loss::loss;
use super::loss::normal;
use super::*;
use crate::features::tests::cpu;

/// A small grid keeps these fast; every size but the grid is the paper's.
fn small(kind: ModelKind) -> ModelConfig {
    ModelConfig::of(kind).with_grid_cells(20)
}

struct Inputs {
    x1: Tensor<4>,
    x2: Tensor<4>,
    x3: Tensor<4>,
    x4: Tensor<3>,
}

/// Random inputs from a host generator (burn's is shared by every test thread).
fn inputs(c: &ModelConfig, b: usize, device: &Device) -> Inputs {
    let n = c.grid_cells;
    let mut rng = StdRng::seed_from_u64(b as u64);
    let mut uniform = |shape: [usize; 4]| {
        let v: Vec<f32> = (0..shape.iter().product::<usize>())
            .map(|_| rng.random::<f32>())
            .collect();
        Tensor::<4>::from_data(TensorData::new(v, shape), device)
    };
    Inputs {
        x1: uniform([1, 1, n, n]),
        x2: uniform([b, c.history, n, n]),
        x3: uniform([b, c.history, n, n]),
        x4: normal(
            &mut StdRng::seed_from_u64(99),
            b * c.history,
            c.state_features,
            device,
        )
        .reshape([b, c.history, c.state_features]),
    }
}

fn max_abs_diff<const D: usize>(a: Tensor<D>, b: Tensor<D>) -> f32 {
    (a - b).abs().max().into_scalar::<f32>()
}

#[test]
fn shapes_through_every_layer_of_every_variant() {
    let device = cpu();
    for kind in ModelKind::ALL {
        let c = small(kind);
        let m = c.init(&device);
        let i = inputs(&c, 3, &device);
        let st = m.static_features(i.x1);
        assert_eq!(st.0.dims(), [1, 8]);
        let maps = m.map_features(&st, i.x2, i.x3);
        assert_eq!(maps.dims(), [3, 8]);
        let x_out = m.fuse(maps, i.x4);
        assert_eq!(x_out.dims(), [3, 16], "{kind}");
        let steps = c.net_steps();
        let y = Tensor::<2>::zeros([3, steps * 2], &device);
        match m.posterior(x_out.clone(), y) {
            Some(p) => {
                assert!(kind.generative());
                assert_eq!(p.mean.dims(), [3, 2]);
                assert_eq!(p.log_var.dims(), [3, 2]);
                let z = Tensor::<2>::zeros([3, 2], &device);
                assert_eq!(m.decode(x_out, Some(z)).dims(), [3, steps * 2]);
            }
            None => {
                assert_eq!(kind, ModelKind::CnnLstm);
                assert_eq!(m.decode(x_out, None).dims(), [3, steps * 2]);
            }
        }
    }
}

#[test]
fn cached_static_branch_equals_the_full_pass() {
    let device = cpu();
    let c = small(ModelKind::Maip);
    let m = c.init(&device);
    let i = inputs(&c, 4, &device);
    let st = m.static_features(i.x1.clone());
    let cached = m.encode(&st, i.x2.clone(), i.x3.clone(), i.x4.clone());
    let x1 = i.x1.repeat_dim(0, 4);
    let full = m.encode_full(x1, i.x2, i.x3, i.x4);
    assert!(max_abs_diff(cached, full) < 1e-6);
}

#[test]
fn kl_term_equals_its_closed_form() {
    let device = cpu();
    let (mu, lv) = ([0.5f32, -1.0, 0.0, 2.0], [0.0f32, 0.3, -0.7, 1.1]);
    let post = Posterior {
        mean: Tensor::from_data(TensorData::new(mu.to_vec(), [2, 2]), &device),
        log_var: Tensor::from_data(TensorData::new(lv.to_vec(), [2, 2]), &device),
    };
    // KL(N(μ, σ²) ‖ N(0, 1)) = ½ (σ² + μ² − 1 − log σ²) per dimension; batch mean of the sums.
    let want: f64 = mu
        .iter()
        .zip(&lv)
        .map(|(&m, &l)| 0.5 * ((l as f64).exp() + (m as f64).powi(2) - 1.0 - l as f64))
        .sum::<f64>()
        / 2.0;
    let got = kl_divergence(&post).into_scalar::<f32>() as f64;
    assert!((got - want).abs() < 1e-5, "{got} vs {want}");
    let zero = Posterior {
        mean: Tensor::zeros([3, 2], &device),
        log_var: Tensor::zeros([3, 2], &device),
    };
    assert!(kl_divergence(&zero).into_scalar::<f32>().abs() < 1e-7);
}

#[test]
fn save_then_load_gives_identical_outputs() {
    let device = cpu();
    for kind in [ModelKind::Maip, ModelKind::CnnCvae] {
        let c = small(kind);
        let m = c.init_seeded(&device, 7);
        let i = inputs(&c, 2, &device);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("w.bpk");
        m.clone().save_file(&path).unwrap();
        // Different fresh weights, then overwritten by the file.
        let back = c.init_seeded(&device, 8).try_load_file(&path).unwrap();
        let st = m.static_features(i.x1.clone());
        let a = m.encode(&st, i.x2.clone(), i.x3.clone(), i.x4.clone());
        let st = back.static_features(i.x1);
        let b = back.encode(&st, i.x2, i.x3, i.x4);
        assert_eq!(a.into_data(), b.into_data(), "{kind}");
    }
}

/// Steps of Adam on one fixed batch; returns the loss before and after.
#[cfg(feature = "train")]
fn overfit(kind: ModelKind, device: &Device, seed: u64, steps: usize) -> (f32, f32, Maip) {
    let c = small(kind);
    let mut m = c.init_seeded(device, seed);
    let i = inputs(&c, 8, device);
    let y = normal(
        &mut StdRng::seed_from_u64(seed + 1),
        8,
        c.net_steps() * 2,
        device,
    );
    let mut optim = AdamConfig::new().init();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut first = None;
    let mut last = 0.0;
    for _ in 0..steps {
        let st = m.static_features(i.x1.clone());
        let x_out = m.encode(&st, i.x2.clone(), i.x3.clone(), i.x4.clone());
        let eps = normal(&mut rng, 8, 2, device);
        let l = loss(&m, x_out, y.clone(), None, eps, c.beta);
        last = l.recon.clone().into_scalar::<f32>();
        first.get_or_insert(last);
        let grads = GradientsParams::from_grads(l.total.backward(), &m);
        m = optim.step(3e-3, m, grads);
    }
    (first.unwrap(), last, m)
}

#[cfg(feature = "train")]
#[test]
fn loss_falls_when_overfitting_a_tiny_batch() {
    let device = cpu().autodiff();
    for kind in [ModelKind::Maip, ModelKind::CnnLstm] {
        let (first, last, _) = overfit(kind, &device, 1, 150);
        assert!(last < 0.5 * first, "{kind}: {first} → {last}");
    }
}

#[cfg(feature = "train")]
#[test]
fn same_seed_gives_the_same_weights() {
    let device = cpu().autodiff();
    let c = small(ModelKind::Maip);
    let probe = inputs(&c, 3, &cpu());
    let out = |m: Maip| -> TensorData {
        let m = m.valid();
        let st = m.static_features(probe.x1.clone());
        m.encode(&st, probe.x2.clone(), probe.x3.clone(), probe.x4.clone())
            .into_data()
    };
    let (_, _, a) = overfit(ModelKind::Maip, &device, 5, 5);
    let (_, _, b) = overfit(ModelKind::Maip, &device, 5, 5);
    let (_, _, c) = overfit(ModelKind::Maip, &device, 6, 5);
    let (a, b, c) = (out(a), out(b), out(c));
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn the_default_network_is_small() {
    // CNN1 12,168 + CNN2/3 12,816 each (their first layer sees T_h = 10 channels) + LSTM
    // 1,664 + FC4 136 + FC5 144 + encoder 772 + decoder 746.
    let m = ModelConfig::new().init(&cpu());
    assert_eq!(m.num_params(), 41_262);
    let d = ModelConfig::of(ModelKind::CnnLstm).init(&cpu());
    assert_eq!(d.num_params(), 41_262 - 772 - 2 * 16);
}

#[cfg(feature = "train")]
#[test]
fn an_output_below_its_floor_costs_nothing_and_floors_elsewhere_change_nothing() {
    use crate::features::target::NO_FLOOR;
    let device = cpu();
    let c = small(ModelKind::CnnLstm); // deterministic: the loss is the reconstruction alone
    let m = c.init_seeded(&device, 3);
    let i = inputs(&c, 4, &device);
    let x_out = m.encode(&m.static_features(i.x1), i.x2, i.x3, i.x4);
    let pred = m.decode(x_out.clone(), None);
    let eps = normal(&mut StdRng::seed_from_u64(1), 4, 1, &device);
    let recon = |y: Tensor<2>, floors: Option<Tensor<2>>| {
        loss(&m, x_out.clone(), y, floors, eps.clone(), 1.0)
            .recon
            .into_scalar::<f32>()
    };
    let outputs = (c.net_steps() * 2) as f32;
    // Recorded at the floor, predicted 0.5 below it: decodes to the record, no error.
    let above = pred.clone().add_scalar(0.5);
    assert!(recon(above.clone(), Some(above.clone())).abs() < 1e-6);
    assert!((recon(above.clone(), None) - 0.25 * outputs).abs() < 1e-4);
    // Predicted above the floor: the error is the output's own.
    let below = pred.clone().sub_scalar(0.5);
    assert!((recon(below.clone(), Some(below.clone())) - 0.25 * outputs).abs() < 1e-4);
    // No floor: the plain loss.
    let none = Tensor::<2>::full(pred.dims(), NO_FLOOR, &device);
    assert!((recon(above.clone(), Some(none)) - recon(above, None)).abs() < 1e-6);
}

#[test]
fn rescaled_outputs_are_the_same_predictions_in_other_units() {
    let device = cpu();
    let c = small(ModelKind::Maip);
    let m = c.init_seeded(&device, 4);
    let i = inputs(&c, 3, &device);
    let x_out = m.encode(&m.static_features(i.x1), i.x2, i.x3, i.x4);
    let z = normal(&mut StdRng::seed_from_u64(2), 3, c.latent, &device);
    let y = normal(&mut StdRng::seed_from_u64(3), 3, c.net_steps() * 2, &device);
    let factors: Vec<f32> = (0..c.net_steps() * 2).map(|i| 0.5 + i as f32).collect();
    let f = Tensor::<1>::from_floats(factors.as_slice(), &device).reshape([1, factors.len()]);
    let before = m.decode(x_out.clone(), Some(z.clone()));
    let post = m.posterior(x_out.clone(), y.clone()).unwrap();
    let r = m.rescale_outputs(&factors);
    let after = r.decode(x_out.clone(), Some(z));
    // New outputs = old × factor; the posterior of Y in the new units is the old one's.
    let diff = (after - before * f.clone())
        .abs()
        .max()
        .into_scalar::<f32>();
    assert!(diff < 1e-4, "{diff}");
    let post2 = r.posterior(x_out, y * f).unwrap();
    let d = (post2.mean - post.mean).abs().max().into_scalar::<f32>();
    assert!(d < 1e-4, "{d}");
}
