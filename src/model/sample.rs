//! Inference: K sampled futures per vehicle from the decoder with z ~ N(0, I).

use burn::tensor::{Device, Tensor, TensorData};
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

use super::network::{Maip, StaticFeatures};
use super::sparse::{Convolved, SparseBranches};
use super::trajectory::integrate;
use crate::features::state::{SIGNAL_COLUMN, yaw_rate};
use crate::features::target::{TARGET_CHANNELS, TargetScale, decode};
use crate::features::{Batch, Normalizer, STATE_FEATURES};
use crate::scene::DT;

/// K sampled futures for each of B vehicles, T_p frames each, as flat `[B, K, T_p]` buffers.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    pub vehicles: usize,
    pub samples: usize,
    pub steps: usize,
    /// m/s
    pub speed: Vec<f32>,
    /// rad, (−π, π], counter-clockwise from +x
    pub yaw: Vec<f32>,
}

impl Prediction {
    fn range(&self, b: usize, k: usize) -> std::ops::Range<usize> {
        let at = (b * self.samples + k) * self.steps;
        at..at + self.steps
    }

    /// Sample `k` of vehicle `b`: speeds per future frame.
    pub fn speed(&self, b: usize, k: usize) -> &[f32] {
        &self.speed[self.range(b, k)]
    }

    pub fn yaw(&self, b: usize, k: usize) -> &[f32] {
        &self.yaw[self.range(b, k)]
    }
}

/// The state a vehicle's future is decoded from: its current (last) X4 row, not normalised.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Current {
    row: [f32; STATE_FEATURES],
}

impl Current {
    fn x(&self) -> f32 {
        self.row[0]
    }
    fn y(&self) -> f32 {
        self.row[1]
    }
    fn yaw(&self) -> f32 {
        self.row[3].atan2(self.row[2])
    }
    fn speed(&self) -> f32 {
        self.row[4]
    }

    /// The state one frame later at `(speed, yaw)`, for feeding a prediction back into X4:
    /// position integrated as in [`integrate`], acceleration and yaw rate the changes over Δt,
    /// the signal held.
    fn advance(&self, speed: f32, yaw: f32) -> Self {
        let (x, y) = integrate(self.x() as f64, self.y() as f64, &[speed], &[yaw])[0];
        let accel = (speed - self.speed()) / DT as f32;
        Self {
            row: [
                x as f32,
                y as f32,
                yaw.cos(),
                yaw.sin(),
                speed,
                accel,
                yaw_rate(yaw as f64, Some(self.yaw() as f64)) as f32,
                self.row[SIGNAL_COLUMN],
            ],
        }
    }
}

/// A batch ready for the forward pass. Given the host convolutions, [`Prepared::new`] runs
/// CNN2 and CNN3 at once and drops the rasters: that per-vehicle work then happens where the
/// batch is built (the service's rasterising threads, in parallel, ahead of its one model
/// worker), and a forward pass over several requests' batches runs only the rest of the
/// network. Without them the rasters go to the device's dense convolutions.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Prepared {
    /// X4 always; X̂2 and X3 only while not convolved.
    batch: Batch,
    convolved: Option<Convolved>,
}

impl Prepared {
    pub fn new(mut batch: Batch, sparse: Option<&SparseBranches>) -> Self {
        let convolved = sparse.map(|s| {
            let c = s.convolve(&batch.x2, &batch.x3, batch.len());
            batch.x2 = Default::default();
            batch.x3 = Default::default();
            c
        });
        Self { batch, convolved }
    }

    /// Vehicles.
    pub fn len(&self) -> usize {
        self.batch.len()
    }

    pub fn is_empty(&self) -> bool {
        self.batch.is_empty()
    }

    /// Appends `other`'s vehicles after these (prepared the same way).
    pub fn extend(&mut self, other: Prepared) {
        match (&mut self.convolved, other.convolved) {
            (Some(a), Some(b)) => a.extend(b),
            (None, None) => {}
            _ => panic!("batches prepared alike"),
        }
        self.batch.extend(other.batch);
    }
}

/// What decoding needs besides the weights: X4's normaliser, the target scale and T_p.
#[derive(Debug, Clone)]
pub struct Sampler<'a> {
    pub model: &'a Maip,
    pub normalizer: &'a Normalizer,
    pub scale: TargetScale,
    /// T_p: frames to predict.
    pub horizon: usize,
    /// CNN2's and CNN3's convolutions on the host from the rasters' non-zero cells (the
    /// service's default); `None`: burn's dense convolutions on the device.
    pub sparse: Option<&'a SparseBranches>,
}

/// Standard normal noise `[n, l]`, from `rng` (so a seed makes the sampling reproducible).
pub fn normal(rng: &mut impl Rng, n: usize, l: usize, device: &Device) -> Tensor<2> {
    let mut rng = FromRng(rng);
    Tensor::from_data(TensorData::new(rng.draw(n, l), [n, l]), device)
}

/// Where the latent z comes from. `draw(rows, latent)` gives `rows × latent` standard normal
/// values, row-major, the rows ordered (vehicle, sample) as the batch's vehicles are; the
/// recursive variant draws once per predicted frame. A server that batches several requests
/// draws each request's rows from its own generator, so a seeded request gets the same
/// futures alone or batched with others.
pub trait Noise {
    fn draw(&mut self, rows: usize, latent: usize) -> Vec<f32>;
}

/// Noise from one random generator.
pub struct FromRng<'a, R: Rng + ?Sized>(pub &'a mut R);

impl<R: Rng + ?Sized> Noise for FromRng<'_, R> {
    fn draw(&mut self, rows: usize, latent: usize) -> Vec<f32> {
        (0..rows * latent)
            .map(|_| self.0.sample(StandardNormal))
            .collect()
    }
}

/// `[B, C]` → `[B·K, C]`, each row repeated K times in place (row b·K + j is sample j of b).
fn repeat_rows(x: Tensor<2>, k: usize) -> Tensor<2> {
    let [b, c] = x.dims();
    x.unsqueeze_dim::<3>(1)
        .expand([b, k, c])
        .reshape([b * k, c])
}

fn to_vec(t: Tensor<2>) -> Vec<f32> {
    t.into_data()
        .try_into_vec::<f32>()
        .expect("the model computes in f32")
}

impl Sampler<'_> {
    /// K futures for every vehicle of `batch`, the static branch `st` cached. The
    /// deterministic variant computes one future and repeats it K times.
    pub fn sample(
        &self,
        st: &StaticFeatures,
        batch: Batch,
        k: usize,
        rng: &mut impl Rng,
        device: &Device,
    ) -> Prediction {
        self.sample_with(st, batch, k, &mut FromRng(rng), device)
    }

    /// [`Self::sample`] with the latent noise from `noise`.
    pub fn sample_with(
        &self,
        st: &StaticFeatures,
        batch: Batch,
        k: usize,
        noise: &mut dyn Noise,
        device: &Device,
    ) -> Prediction {
        self.sample_prepared(st, self.prepare(batch), k, noise, device)
    }

    /// `batch` prepared for this sampler's convolutions.
    pub fn prepare(&self, batch: Batch) -> Prepared {
        Prepared::new(batch, self.sparse)
    }

    /// [`Self::sample_with`] from a prepared batch (whichever way it was prepared).
    pub fn sample_prepared(
        &self,
        st: &StaticFeatures,
        prepared: Prepared,
        k: usize,
        noise: &mut dyn Noise,
        device: &Device,
    ) -> Prediction {
        let Prepared { batch, convolved } = prepared;
        let (b, t) = (batch.len(), batch.history);
        let k = k.max(1);
        let mut pred = Prediction {
            vehicles: b,
            samples: k,
            steps: self.horizon,
            speed: vec![0.0; b * k * self.horizon],
            yaw: vec![0.0; b * k * self.horizon],
        };
        if b == 0 {
            return pred;
        }
        let currents: Vec<Current> = (0..b)
            .map(|i| {
                let at = (i * t + t - 1) * STATE_FEATURES;
                let mut row: [f32; STATE_FEATURES] = batch.x4[at..at + STATE_FEATURES]
                    .try_into()
                    .expect("X4 rows have STATE_FEATURES columns");
                self.normalizer.invert(&mut row);
                Current { row }
            })
            .collect();
        let recursive = self.model.steps() < self.horizon;
        // The recursive rollout rewrites X4 on the host; the one-pass decode needs no copy.
        let host_x4 = if recursive {
            batch.x4.clone()
        } else {
            Vec::new()
        };
        let (maps, x4) = match convolved {
            Some(conv) => {
                let maps = self.model.map_features_convolved(st, conv, device);
                (maps, batch.into_x4_tensor(device))
            }
            None => {
                let inputs = batch.into_tensors(device);
                (self.model.map_features(st, inputs.x2, inputs.x3), inputs.x4)
            }
        };
        // Samples actually computed: the deterministic variant's are all equal.
        let kc = if self.model.latent() == 0 { 1 } else { k };
        let latent = self.model.latent();
        let mut z = || {
            (latent > 0).then(|| {
                let rows = b * kc;
                Tensor::from_data(
                    TensorData::new(noise.draw(rows, latent), [rows, latent]),
                    device,
                )
            })
        };
        // Per computed row (vehicle b, sample j), the state each frame is decoded from.
        let mut state: Vec<Current> = currents
            .iter()
            .flat_map(|c| std::iter::repeat_n(*c, kc))
            .collect();
        let mut write = |step: usize, out: &[f32], state: &mut Vec<Current>, advance: bool| {
            for (r, s) in state.iter_mut().enumerate() {
                let o = &out[r * TARGET_CHANNELS..(r + 1) * TARGET_CHANNELS];
                let (v, yaw) = decode(s.speed(), s.yaw(), [o[0], o[1]], self.scale);
                let (vb, j) = (r / kc, r % kc);
                // Spread computed sample j over every requested sample it stands for.
                for jj in (j..k).step_by(kc) {
                    let at = (vb * k + jj) * self.horizon + step;
                    pred.speed[at] = v;
                    pred.yaw[at] = yaw;
                }
                if advance {
                    *s = s.advance(v, yaw);
                }
            }
        };
        if !recursive {
            // One pass gives all T_p frames, each decoded from the current state. X_out does
            // not depend on z: the encoder runs per vehicle, only the decoder per sample.
            let x_out = repeat_rows(self.model.fuse(maps, x4), kc);
            let out = to_vec(self.model.decode(x_out, z()));
            let per = self.model.steps() * TARGET_CHANNELS;
            for step in 0..self.horizon {
                let frame: Vec<f32> = out
                    .chunks(per)
                    .flat_map(|row| &row[step * TARGET_CHANNELS..(step + 1) * TARGET_CHANNELS])
                    .copied()
                    .collect();
                write(step, &frame, &mut state, false);
            }
        } else {
            // Recursive: predict one frame, append it to X4 (oldest row dropped), repeat. X̂2
            // and X3 stay those observed, so their branches run once; X4 differs per sample
            // from the second frame on.
            let maps = repeat_rows(maps, kc);
            let mut rows: Vec<f32> = (0..b)
                .flat_map(|i| {
                    let v = &host_x4[i * t * STATE_FEATURES..(i + 1) * t * STATE_FEATURES];
                    std::iter::repeat_n(v, kc).flatten().copied()
                })
                .collect();
            for step in 0..self.horizon {
                let x4 = Tensor::<3>::from_data(
                    TensorData::new(rows.clone(), [b * kc, t, STATE_FEATURES]),
                    device,
                );
                let out = to_vec(self.model.decode(self.model.fuse(maps.clone(), x4), z()));
                let per = self.model.steps() * TARGET_CHANNELS;
                let first: Vec<f32> = out
                    .chunks(per)
                    .flat_map(|row| &row[..TARGET_CHANNELS])
                    .copied()
                    .collect();
                write(step, &first, &mut state, true);
                for (r, s) in state.iter().enumerate() {
                    let seq = &mut rows[r * t * STATE_FEATURES..(r + 1) * t * STATE_FEATURES];
                    seq.copy_within(STATE_FEATURES.., 0);
                    let last = &mut seq[(t - 1) * STATE_FEATURES..];
                    last.copy_from_slice(&s.row);
                    self.normalizer.apply(last);
                }
            }
        }
        pred
    }
}
