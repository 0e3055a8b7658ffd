//! The forward pass and its decoding: K sampled futures per vehicle from the decoder with
//! z ~ N(0, I).

use burn::tensor::{Device, Tensor, TensorData};
use rand::Rng;

use super::convolver::{Convolver, Prepared};
use super::noise::{FromRng, Noise};
use super::trajectory::{bounded_turn, integrate};
use crate::features::state::{X4Row, yaw_rate};
use crate::features::target::{TARGET_CHANNELS, TargetScale, decode};
use crate::features::{Batch, InputFrame, Normalizer, STATE_FEATURES};
use crate::model::{Artifact, Maip, StaticFeatures};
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

    /// Vehicle `b`'s K samples, sample by sample: speeds and yaws, `[K × T_p]` each.
    pub fn of_vehicle(&self, b: usize) -> (&[f32], &[f32]) {
        let per = self.samples * self.steps;
        let r = b * per..(b + 1) * per;
        (&self.speed[r.clone()], &self.yaw[r])
    }

    /// The futures of consecutive parts of the batch, `sizes` vehicles each (summing to B).
    pub fn split(&self, sizes: &[usize]) -> Vec<Prediction> {
        let per = self.samples * self.steps;
        let mut offset = 0;
        sizes
            .iter()
            .map(|&b| {
                let range = offset * per..(offset + b) * per;
                offset += b;
                Prediction {
                    vehicles: b,
                    samples: self.samples,
                    steps: self.steps,
                    speed: self.speed[range.clone()].to_vec(),
                    yaw: self.yaw[range].to_vec(),
                }
            })
            .collect()
    }
}

/// `row` one frame later at `(speed, yaw)`, for feeding a prediction back into X4: position
/// integrated as in [`integrate`], acceleration and yaw rate the changes over Δt, the signal
/// held.
fn advance(row: &X4Row, speed: f32, yaw: f32) -> X4Row {
    let (x, y) = integrate(row.x as f64, row.y as f64, &[speed], &[yaw])[0];
    X4Row {
        x: x as f32,
        y: y as f32,
        cos_yaw: yaw.cos(),
        sin_yaw: yaw.sin(),
        speed,
        accel: (speed - row.speed) / DT as f32,
        yaw_rate: yaw_rate(yaw as f64, Some(row.yaw() as f64)) as f32,
        signal: row.signal,
    }
}

/// What decoding needs besides the weights: X4's normaliser, the target scale and T_p, and
/// where the convolutions run.
#[derive(Debug, Clone)]
pub struct Sampler<'a> {
    pub model: &'a Maip,
    pub normalizer: &'a Normalizer,
    /// The target scale of each frame a pass outputs (the artifact's `step_scales`, else its
    /// one `target_scale`); frames past the last take the last.
    pub scales: &'a [TargetScale],
    /// T_p: frames to predict.
    pub horizon: usize,
    pub convolver: Convolver,
    /// The frame the model's inputs are in.
    pub model_frame: InputFrame,
    /// Bound on each sample's turning per metre driven (the artifact's `max_curvature`).
    pub max_curvature: Option<f32>,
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

impl<'a> Sampler<'a> {
    /// `artifact`'s network with its normaliser, target scale and T_p.
    pub fn new(artifact: &'a Artifact, convolver: Convolver) -> Self {
        Self {
            model: &artifact.model,
            normalizer: &artifact.meta.normalizer,
            scales: artifact
                .meta
                .step_scales
                .as_deref()
                .unwrap_or(std::slice::from_ref(&artifact.meta.target_scale)),
            horizon: artifact.meta.model.horizon,
            convolver,
            model_frame: artifact.meta.model.frame(),
            max_curvature: artifact.meta.max_curvature,
        }
    }

    /// K futures for every vehicle of `batch`, the static branch `st` cached, the latent
    /// draws of each vehicle a quasi-random set ([`Draws::Quasi`](super::Draws)). The
    /// deterministic variant computes one future and repeats it K times.
    pub fn sample(
        &self,
        st: &StaticFeatures,
        batch: Batch,
        k: usize,
        rng: &mut impl Rng,
        device: &Device,
    ) -> Prediction {
        self.sample_with(st, batch, k, &mut FromRng::new(rng), device)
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
        self.sample_prepared(st, self.convolver.prepare(batch), k, noise, device)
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
        let b = prepared.len();
        let k = k.max(1);
        if b == 0 {
            return Prediction {
                vehicles: 0,
                samples: k,
                steps: self.horizon,
                speed: Vec::new(),
                yaw: Vec::new(),
            };
        }
        let mirrored = prepared.mirrored().to_vec();
        // Samples actually computed: the deterministic variant's are all equal.
        let kc = if self.model.latent() == 0 { 1 } else { k };
        let mut rollout = Rollout::new(self, &self.currents(&prepared), k, kc);
        if self.model.steps() < self.horizon {
            self.roll_recursively(st, prepared, noise, device, &mut rollout);
        } else {
            // One pass gives all T_p frames, each decoded from the current state.
            let out = self.one_pass(st, prepared, kc, noise, device);
            let per = self.model.steps() * TARGET_CHANNELS;
            for step in 0..self.horizon {
                let frame: Vec<f32> = out
                    .chunks(per)
                    .flat_map(|row| &row[step * TARGET_CHANNELS..(step + 1) * TARGET_CHANNELS])
                    .copied()
                    .collect();
                rollout.write(step, &frame, false);
            }
        }
        let mut pred = rollout.pred;
        // A left-hand map's vehicles were read mirrored: their headings back into its frame.
        let per = k * self.horizon;
        for (vb, _) in mirrored.iter().enumerate().filter(|(_, m)| **m) {
            for y in &mut pred.yaw[vb * per..(vb + 1) * per] {
                *y = crate::scene::mirrored_yaw(f64::from(*y)) as f32;
            }
        }
        pred
    }

    /// Each vehicle's current (last) X4 row, not normalised: what its future decodes from.
    /// Egocentric X4 holds the yaw relative to the current one (0 there): its futures decode
    /// from the vehicle's own heading.
    fn currents(&self, prepared: &Prepared) -> Vec<X4Row> {
        let t = prepared.history();
        let egocentric = self.model_frame == InputFrame::Egocentric;
        prepared
            .x4()
            .chunks(t * STATE_FEATURES)
            .zip(prepared.headings())
            .map(|(seq, &heading)| {
                let mut row: [f32; STATE_FEATURES] = seq[(t - 1) * STATE_FEATURES..]
                    .try_into()
                    .expect("X4 rows have STATE_FEATURES columns");
                self.normalizer.invert(&mut row);
                let row = X4Row::from_array(row);
                match egocentric {
                    true => X4Row {
                        cos_yaw: heading.cos(),
                        sin_yaw: heading.sin(),
                        ..row
                    },
                    false => row,
                }
            })
            .collect()
    }

    /// `[B · kc, S · 2]`: the one-pass network's outputs for `kc` samples per vehicle, on
    /// the host where the batch was prepared there ([`Prepared::encoded`]), else on burn.
    /// X_out does not depend on z: the encoder runs per vehicle, only the decoder per sample.
    fn one_pass(
        &self,
        st: &StaticFeatures,
        prepared: Prepared,
        kc: usize,
        noise: &mut dyn Noise,
        device: &Device,
    ) -> Vec<f32> {
        let (b, latent) = (prepared.len(), self.model.latent());
        if let Some(enc) = prepared.encoded() {
            let st_row = (!enc.own_static()).then(|| to_vec(st.0.clone()));
            let z = match latent {
                0 => Vec::new(),
                _ => noise.draw(b, kc, latent),
            };
            if let Some(out) = enc.decode(st_row.as_deref(), &z, kc) {
                return out;
            }
        }
        let x4 = prepared.x4_tensor(device);
        let maps = prepared.map_features(self.model, st, device);
        let x_out = repeat_rows(self.model.fuse(maps, x4), kc);
        to_vec(
            self.model
                .decode(x_out, latent_draws(noise, b, kc, latent, device)),
        )
    }

    /// The recursive variant: predict one frame, append it to X4 (oldest row dropped),
    /// repeat. X̂2 and X3 stay those observed, so their branches run once; X4 differs per
    /// sample from the second frame on.
    fn roll_recursively(
        &self,
        st: &StaticFeatures,
        prepared: Prepared,
        noise: &mut dyn Noise,
        device: &Device,
        rollout: &mut Rollout<'_>,
    ) {
        let (b, t, kc) = (prepared.len(), prepared.history(), rollout.kc);
        let mut rows: Vec<f32> = prepared
            .x4()
            .chunks(t * STATE_FEATURES)
            .flat_map(|v| std::iter::repeat_n(v, kc).flatten().copied())
            .collect();
        let maps = repeat_rows(prepared.map_features(self.model, st, device), kc);
        let per = self.model.steps() * TARGET_CHANNELS;
        for step in 0..self.horizon {
            let x4 = Tensor::<3>::from_data(
                TensorData::new(rows.clone(), [b * kc, t, STATE_FEATURES]),
                device,
            );
            let z = latent_draws(noise, b, kc, self.model.latent(), device);
            let out = to_vec(self.model.decode(self.model.fuse(maps.clone(), x4), z));
            let first: Vec<f32> = out
                .chunks(per)
                .flat_map(|row| &row[..TARGET_CHANNELS])
                .copied()
                .collect();
            rollout.write(step, &first, true);
            for (r, s) in rollout.state.iter().enumerate() {
                let seq = &mut rows[r * t * STATE_FEATURES..(r + 1) * t * STATE_FEATURES];
                seq.copy_within(STATE_FEATURES.., 0);
                let last = &mut seq[(t - 1) * STATE_FEATURES..];
                last.copy_from_slice(&s.to_array());
                self.normalizer.apply(last);
            }
        }
    }
}

/// z for `b · kc` rows on `device`; `None` for the deterministic variant.
fn latent_draws(
    noise: &mut dyn Noise,
    b: usize,
    kc: usize,
    latent: usize,
    device: &Device,
) -> Option<Tensor<2>> {
    (latent > 0).then(|| {
        Tensor::from_data(
            TensorData::new(noise.draw(b, kc, latent), [b * kc, latent]),
            device,
        )
    })
}

/// The futures being decoded, frame by frame, from the network's outputs: per computed row
/// (vehicle b, sample j of `kc`) the state each frame is decoded from, its heading at the
/// start and the distance its sample has driven so far (as `integrate` moves it), for the
/// bound on turning.
struct Rollout<'a> {
    sampler: &'a Sampler<'a>,
    pred: Prediction,
    state: Vec<X4Row>,
    starts: Vec<f32>,
    driven: Vec<f32>,
    /// Requested and computed samples per vehicle (the deterministic variant computes one).
    k: usize,
    kc: usize,
}

impl<'a> Rollout<'a> {
    fn new(sampler: &'a Sampler<'a>, currents: &[X4Row], k: usize, kc: usize) -> Self {
        let (b, h) = (currents.len(), sampler.horizon);
        let state: Vec<X4Row> = currents
            .iter()
            .flat_map(|c| std::iter::repeat_n(*c, kc))
            .collect();
        Self {
            sampler,
            pred: Prediction {
                vehicles: b,
                samples: k,
                steps: h,
                speed: vec![0.0; b * k * h],
                yaw: vec![0.0; b * k * h],
            },
            starts: state.iter().map(X4Row::yaw).collect(),
            driven: vec![0.0; state.len()],
            state,
            k,
            kc,
        }
    }

    /// Frame `step` from `out` `[B · kc, 2]` (targets): decoded from each row's state, its
    /// turning bounded, spread over the requested samples it stands for; `feed_back`: the
    /// state moves on to it (the recursive rollout).
    fn write(&mut self, step: usize, out: &[f32], feed_back: bool) {
        let sm = self.sampler;
        // The recursive variant outputs one frame per pass: its scale is the first.
        let scale = sm.scales[step.min(sm.scales.len() - 1)];
        for (r, s) in self.state.iter_mut().enumerate() {
            let o = &out[r * TARGET_CHANNELS..(r + 1) * TARGET_CHANNELS];
            let (v, yaw) = decode(s.speed, s.yaw(), [o[0], o[1]], scale);
            self.driven[r] += v * DT as f32;
            let yaw = match sm.max_curvature {
                Some(k) => bounded_turn(self.starts[r], yaw, self.driven[r], k),
                None => yaw,
            };
            let (vb, j) = (r / self.kc, r % self.kc);
            for jj in (j..self.k).step_by(self.kc) {
                let at = (vb * self.k + jj) * sm.horizon + step;
                self.pred.speed[at] = v;
                self.pred.yaw[at] = yaw;
            }
            if feed_back {
                *s = advance(s, v, yaw);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn advancing_a_row_moves_it_along_its_new_heading_and_holds_the_signal() {
        let row = X4Row {
            x: 1.0,
            y: 2.0,
            cos_yaw: 1.0,
            sin_yaw: 0.0,
            speed: 4.0,
            accel: 0.0,
            yaw_rate: 0.0,
            signal: 0.5,
        };
        let yaw = 0.1f32;
        let next = advance(&row, 5.0, yaw);
        let d = 5.0 * DT as f32;
        assert!((next.x - (1.0 + d * yaw.cos())).abs() < 1e-5);
        assert!((next.y - (2.0 + d * yaw.sin())).abs() < 1e-5);
        assert!((next.yaw() - yaw).abs() < 1e-6);
        assert!((next.accel - 1.0 / DT as f32).abs() < 1e-4);
        assert!((next.yaw_rate - yaw / DT as f32).abs() < 1e-4);
        assert_eq!((next.speed, next.signal), (5.0, 0.5));
    }

    #[test]
    fn a_prediction_splits_into_its_parts() {
        let (b, k, t) = (3, 2, 4);
        let p = Prediction {
            vehicles: b,
            samples: k,
            steps: t,
            speed: (0..b * k * t).map(|i| i as f32).collect(),
            yaw: (0..b * k * t).map(|i| -(i as f32)).collect(),
        };
        let parts = p.split(&[2, 1]);
        assert_eq!(parts[0].vehicles, 2);
        assert_eq!(parts[1].speed(0, 1), p.speed(2, 1));
        assert_eq!(parts[0].yaw(1, 0), p.yaw(1, 0));
    }
}
