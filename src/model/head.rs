//! The network after its convolutions as host loops: the map branches' fully connected layers
//! (FC1 for egocentric input, FC2, FC3), the LSTM over X4 with FC4, FC5, and the decoder for
//! K samples.
//!
//! At serving sizes these layers are tiny (8–64 units; B vehicles, B·K decoder rows) and burn
//! spends more on dispatching its ~150 ops, allocating their outputs and waking its thread pool
//! than on their arithmetic (`docs/performance.md`, "Where the time goes"). Here they are
//! plain loops over the same weights, read out of the burn modules once: the same sums in
//! another order, so equal to burn's forward pass within float rounding (tested in
//! `infer::convolver` and below).
//!
//! The per-vehicle part — the map branches' FC layers and X4's branch — runs where the batch
//! is prepared (the service's rasterising threads, in parallel); FC5 and the decoder run in
//! the forward pass ([`Encoded::decode`]).

use std::sync::Arc;

use burn::nn::activation::Activation;
use burn::nn::{Linear, Lstm};

use super::network::{Maip, Mlp};
use super::sparse::{Convolved, host_bias, host_values};

/// A fully connected layer as host arrays: `y = x W + b`, `W` `[in, out]` row-major as burn
/// stores it, so a row of `W` is what one input adds to every output.
#[derive(Debug, Clone, PartialEq)]
struct Dense {
    input: usize,
    output: usize,
    weight: Vec<f32>,
    bias: Vec<f32>,
}

impl Dense {
    fn new(l: &Linear) -> Self {
        let [input, output] = l.weight.val().dims();
        Self {
            input,
            output,
            weight: host_values(&l.weight),
            bias: host_bias(&l.bias, output),
        }
    }

    /// `y = x W + b` for one row: `x` `[in]`, `y` `[out]` (overwritten).
    #[inline]
    fn apply(&self, x: &[f32], y: &mut [f32]) {
        debug_assert_eq!((x.len(), y.len()), (self.input, self.output));
        y.copy_from_slice(&self.bias);
        self.accumulate(0, x, y);
    }

    /// `y += x W[rows first.., :]`: `x` feeds the inputs `first..first + x.len()`. Zero inputs
    /// — most of a ReLU'd convolution output — add nothing and are skipped.
    #[inline]
    fn accumulate(&self, first: usize, x: &[f32], y: &mut [f32]) {
        let rows = self.weight[first * self.output..].chunks_exact(self.output);
        for (&xi, w) in x.iter().zip(rows) {
            if xi == 0.0 {
                continue;
            }
            for (yo, &wo) in y.iter_mut().zip(w) {
                *yo += xi * wo;
            }
        }
    }
}

fn relu(y: &mut [f32]) {
    for v in y {
        *v = v.max(0.0);
    }
}

fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + (-x).exp())
}

/// burn's LSTM (zero initial state, forward in time) with its four gates' weights side by
/// side: one `[F, 4H]` and one `[H, 4H]` product per frame instead of eight.
#[derive(Debug, Clone, PartialEq)]
struct HostLstm {
    /// The gates' pre-activations, `[i | f | o | g]` of H each: `x W_x + h W_h + b`.
    gates: Dense,
    /// F: X4's columns.
    input: usize,
    /// H
    hidden: usize,
}

impl HostLstm {
    /// `None` for an LSTM these loops do not compute: a coupled forget gate, cell clipping,
    /// time reversed, or other activations than sigmoid and tanh.
    fn new(l: &Lstm) -> Option<Self> {
        let forget = l.forget_gate.as_ref()?;
        let default = matches!(l.gate_activation, Activation::Sigmoid(_))
            && matches!(l.cell_activation, Activation::Tanh(_))
            && matches!(l.hidden_activation, Activation::Tanh(_))
            && l.clip.is_none()
            && !l.reverse
            && l.batch_first;
        if !default {
            return None;
        }
        let gates = [&l.input_gate, forget, &l.output_gate, &l.cell_gate];
        let [input, hidden] = l.input_gate.input_transform.weight.val().dims();
        let width = 4 * hidden;
        // Rows 0..F take X4's frame, rows F..F+H the previous hidden state.
        let mut weight = vec![0.0; (input + hidden) * width];
        let mut bias = vec![0.0; width];
        for (g, gate) in gates.iter().enumerate() {
            let parts = [
                (0, Dense::new(&gate.input_transform)),
                (input, Dense::new(&gate.hidden_transform)),
            ];
            for (row0, part) in parts {
                for (r, w) in part.weight.chunks_exact(hidden).enumerate() {
                    let at = (row0 + r) * width + g * hidden;
                    weight[at..at + hidden].copy_from_slice(w);
                }
                for (b, v) in bias[g * hidden..(g + 1) * hidden]
                    .iter_mut()
                    .zip(&part.bias)
                {
                    *b += v;
                }
            }
        }
        Some(Self {
            gates: Dense {
                input: input + hidden,
                output: width,
                weight,
                bias,
            },
            input,
            hidden,
        })
    }

    /// The last hidden state `[H]` after the frames `seq` `[T, F]`.
    fn last_hidden(&self, seq: &[f32], h: &mut [f32]) {
        let hd = self.hidden;
        let mut c = vec![0f32; hd];
        let mut pre = vec![0f32; 4 * hd];
        h.fill(0.0);
        for frame in seq.chunks_exact(self.input) {
            pre.copy_from_slice(&self.gates.bias);
            self.gates.accumulate(0, frame, &mut pre);
            self.gates.accumulate(self.input, h, &mut pre);
            let (i, rest) = pre.split_at(hd);
            let (f, rest) = rest.split_at(hd);
            let (o, g) = rest.split_at(hd);
            for j in 0..hd {
                c[j] = sigmoid(f[j]) * c[j] + sigmoid(i[j]) * g[j].tanh();
                h[j] = sigmoid(o[j]) * c[j].tanh();
            }
        }
    }
}

/// What decodes every frame in one pass: X4's branch, FC5 and the decoder.
#[derive(Debug, Clone, PartialEq)]
struct OnePass {
    lstm: HostLstm,
    fc4: Dense,
    fc5: Dense,
    /// Two hidden layers (ReLU) and the output layer; the first takes `[X_out | z]`.
    decoder: [Dense; 3],
    latent: usize,
}

/// The layers after the convolutions, on the host ([`Maip::host_head`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HostHead {
    /// FC1 over CNN1's per-vehicle output: egocentric input only (allocentric X1's row is
    /// the map's, cached).
    fc1: Option<Dense>,
    fc2: Dense,
    fc3: Dense,
    /// `None` where burn decodes: the recursive variant (X4 changes every frame) and the
    /// CNN-CVAE (no LSTM).
    one_pass: Option<OnePass>,
    /// Units of each branch (the sum's width).
    units: usize,
}

/// The per-vehicle part of a batch's forward pass, computed on the host as it is prepared
/// ([`super::sparse::SparseBranches::encode`]). Batches of one model concatenate.
#[derive(Debug, Clone, PartialEq)]
pub struct Encoded {
    pub vehicles: usize,
    /// The map branches' sum after their ReLUs, FC2 + FC3 (+ FC1 for egocentric input),
    /// `[B, units]`: allocentric X1's cached row is added in the forward pass.
    pub maps: Vec<f32>,
    /// X4's branch, `relu(FC4(LSTM(X4)))` `[B, units]`, where the head decodes in one pass.
    pub state: Option<Vec<f32>>,
    pub head: Arc<HostHead>,
}

impl Encoded {
    /// Whether `maps` already holds X1's branch (egocentric input: CNN1 per vehicle).
    pub fn own_static(&self) -> bool {
        self.head.fc1.is_some()
    }

    /// FC5 and the decoder on the host for `samples` latent draws `z` `[B · samples, L]` per
    /// vehicle, `st` allocentric X1's cached row where [`Self::own_static`] is false: `[B ·
    /// samples, S · 2]`, row `b · samples + j` sample j of vehicle b. `None` where burn
    /// decodes ([`HostHead::decodes`]).
    pub fn decode(&self, st: Option<&[f32]>, z: &[f32], samples: usize) -> Option<Vec<f32>> {
        self.head.decode(self, st, z, samples)
    }

    /// Appends `other`'s vehicles after these; gives it back if another head computed it.
    pub fn absorb(&mut self, other: Encoded) -> Option<Encoded> {
        if !Arc::ptr_eq(&self.head, &other.head) || self.state.is_some() != other.state.is_some() {
            return Some(other);
        }
        self.vehicles += other.vehicles;
        self.maps.extend(other.maps);
        if let (Some(a), Some(b)) = (self.state.as_mut(), other.state) {
            a.extend(b);
        }
        None
    }
}

impl Maip {
    /// The layers after the convolutions as host arrays; `egocentric`: FC1 runs per vehicle.
    pub fn host_head(&self, egocentric: bool) -> HostHead {
        let one_pass = (self.steps() > 1)
            .then(|| self.state.lstm.as_ref().and_then(HostLstm::new))
            .flatten()
            .map(|lstm| OnePass {
                lstm,
                fc4: Dense::new(&self.state.fc),
                fc5: Dense::new(&self.fc5),
                decoder: mlp(&self.decoder),
                latent: self.latent(),
            });
        let fc2 = Dense::new(&self.cnn2.fc);
        HostHead {
            fc1: egocentric.then(|| Dense::new(&self.cnn1.fc)),
            units: fc2.output,
            fc2,
            fc3: Dense::new(&self.cnn3.fc),
            one_pass,
        }
    }
}

fn mlp(m: &Mlp) -> [Dense; 3] {
    [
        Dense::new(&m.hidden[0]),
        Dense::new(&m.hidden[1]),
        Dense::new(&m.out),
    ]
}

impl HostHead {
    /// Whether [`Encoded::decode`] runs: the network decodes every frame in one pass from an LSTM.
    pub fn decodes(&self) -> bool {
        self.one_pass.is_some()
    }

    /// The per-vehicle work over `conv` and X4 `[B, T, F]` (normalised).
    pub fn encode(self: &Arc<Self>, conv: &Convolved, x4: &[f32]) -> Encoded {
        let (b, u) = (conv.vehicles, self.units);
        let mut maps = vec![0f32; b * u];
        let mut y = vec![0f32; u];
        let mut branch = |fc: &Dense, x: &[f32]| {
            let per = x.len() / b.max(1);
            for (row, m) in x.chunks_exact(per).zip(maps.chunks_exact_mut(u)) {
                fc.apply(row, &mut y);
                for (m, v) in m.iter_mut().zip(&y) {
                    *m += v.max(0.0);
                }
            }
        };
        if b > 0 {
            if let (Some(fc1), Some((c1, _))) = (&self.fc1, &conv.cnn1) {
                branch(fc1, c1);
            }
            branch(&self.fc2, &conv.cnn2);
            branch(&self.fc3, &conv.cnn3);
        }
        let state = self.one_pass.as_ref().map(|p| {
            let mut out = vec![0f32; b * u];
            let mut h = vec![0f32; p.lstm.hidden];
            let per = x4.len() / b.max(1);
            for (seq, s) in x4.chunks_exact(per.max(1)).zip(out.chunks_exact_mut(u)) {
                p.lstm.last_hidden(seq, &mut h);
                p.fc4.apply(&h, s);
                relu(s);
            }
            out
        });
        Encoded {
            vehicles: b,
            maps,
            state,
            head: Arc::clone(self),
        }
    }

    /// FC5 and the decoder for `samples` latent draws per vehicle of `enc`: `st` allocentric
    /// X1's cached row `[units]` (`None` where `enc.maps` holds CNN1's own), `z` `[B ·
    /// samples, L]` → `[B · samples, S · 2]`, row `b · samples + j` sample j of vehicle b.
    /// `None` where burn decodes ([`Self::decodes`]).
    fn decode(
        &self,
        enc: &Encoded,
        st: Option<&[f32]>,
        z: &[f32],
        samples: usize,
    ) -> Option<Vec<f32>> {
        let (maps, state) = (&enc.maps, enc.state.as_deref()?);
        let p = self.one_pass.as_ref()?;
        let u = self.units;
        let b = maps.len() / u;
        let [d1, d2, d3] = &p.decoder;
        let fused = p.fc5.output;
        let mut out = vec![0f32; b * samples * d3.output];
        let (mut sum, mut x_out) = (vec![0f32; u], vec![0f32; fused]);
        let (mut first, mut h1, mut h2) = (
            vec![0f32; d1.output],
            vec![0f32; d1.output],
            vec![0f32; d2.output],
        );
        for (v, (m, s)) in maps.chunks_exact(u).zip(state.chunks_exact(u)).enumerate() {
            // X_out = relu(FC5(Σ branches)): `[fused]`, shared by the vehicle's samples.
            for (j, o) in sum.iter_mut().enumerate() {
                *o = m[j] + s[j] + st.map_or(0.0, |st| st[j]);
            }
            p.fc5.apply(&sum, &mut x_out);
            relu(&mut x_out);
            // The decoder's first layer is `[X_out | z] W1 + b1`: X_out's part once.
            first.copy_from_slice(&d1.bias);
            d1.accumulate(0, &x_out, &mut first);
            for j in 0..samples {
                let row = v * samples + j;
                h1.copy_from_slice(&first);
                if p.latent > 0 {
                    let zr = &z[row * p.latent..(row + 1) * p.latent];
                    d1.accumulate(fused, zr, &mut h1);
                }
                relu(&mut h1);
                d2.apply(&h1, &mut h2);
                relu(&mut h2);
                d3.apply(&h2, &mut out[row * d3.output..(row + 1) * d3.output]);
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelConfig, ModelKind};
    use burn::tensor::{Device, Tensor, TensorData};
    use rand::{RngExt, SeedableRng};

    #[allow(deprecated)] // the service's CPU backend
    fn device() -> Device {
        Device::ndarray()
    }

    fn close(a: &[f32], b: &[f32], tol: f32) {
        assert_eq!(a.len(), b.len());
        for (i, (p, q)) in a.iter().zip(b).enumerate() {
            assert!((p - q).abs() <= tol * (1.0 + q.abs()), "[{i}] {p} vs {q}");
        }
    }

    /// X4's branch, FC5 and the decoder on the host equal burn's modules on the same inputs,
    /// for MAIP and the deterministic CNN-LSTM.
    #[test]
    fn the_host_head_equals_burns_layers() {
        let device = device();
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        for kind in [ModelKind::Maip, ModelKind::CnnLstm] {
            let config = ModelConfig::of(kind).with_horizon(15);
            let model = config.init_seeded(&device, 11);
            let head = Arc::new(model.host_head(false));
            assert!(head.decodes(), "{kind}");
            let (b, t, f, k) = (5, config.history, config.state_features, 4);
            let x4: Vec<f32> = (0..b * t * f)
                .map(|_| rng.random_range(-2.0..2.0))
                .collect();
            let units = config.branch_units;
            // Map sums as ReLU'd branches give them: non-negative, some zeros.
            let maps: Vec<f32> = (0..b * units)
                .map(|_| rng.random_range(-1.0f32..2.0).max(0.0))
                .collect();
            let st: Vec<f32> = (0..units).map(|_| rng.random_range(0.0..1.0)).collect();
            let latent = model.latent();
            let z: Vec<f32> = (0..b * k * latent)
                .map(|_| rng.random_range(-2.0..2.0))
                .collect();
            let conv = Convolved {
                vehicles: b,
                cnn1: None,
                cnn2: vec![0.0; b * 784],
                cnn2_shape: [16, 7, 7],
                cnn3: vec![0.0; b * 784],
                cnn3_shape: [16, 7, 7],
            };
            let mut enc = head.encode(&conv, &x4);
            let state = enc.state.clone().unwrap();
            enc.maps = maps.clone();
            let host = enc.decode(Some(&st), &z, k).unwrap();

            let x4t = Tensor::<3>::from_data(TensorData::new(x4, [b, t, f]), &device);
            let burn_state: Vec<f32> = model
                .state
                .forward(x4t.clone())
                .into_data()
                .try_to_vec::<f32>()
                .unwrap();
            close(&state, &burn_state, 1e-5);
            let maps_t = Tensor::<2>::from_data(TensorData::new(maps, [b, units]), &device)
                + Tensor::<2>::from_data(TensorData::new(st, [1, units]), &device);
            let x_out = model.fuse(maps_t, x4t);
            let [_, fused] = x_out.dims();
            let x_out = x_out
                .unsqueeze_dim::<3>(1)
                .expand([b, k, fused])
                .reshape([b * k, fused]);
            let z = (latent > 0)
                .then(|| Tensor::<2>::from_data(TensorData::new(z, [b * k, latent]), &device));
            let burn_out: Vec<f32> = model
                .decode(x_out, z)
                .into_data()
                .try_to_vec::<f32>()
                .unwrap();
            close(&host, &burn_out, 1e-5);
        }
    }

    /// The map branches' FC layers over ReLU'd convolution outputs (mostly zeros) equal
    /// burn's, egocentric FC1 included.
    #[test]
    fn the_map_branches_equal_burns_fc_layers() {
        let device = device();
        let mut rng = rand::rngs::StdRng::seed_from_u64(6);
        let config = ModelConfig::of(ModelKind::Maip).with_horizon(15);
        let model = config.init_seeded(&device, 12);
        let head = Arc::new(model.host_head(true));
        let b = 3;
        let mut draw = || -> Vec<f32> {
            (0..b * 784)
                .map(|_| rng.random_range(-3.0f32..1.0).max(0.0))
                .collect()
        };
        let (c1, c2, c3) = (draw(), draw(), draw());
        let conv = Convolved {
            vehicles: b,
            cnn1: Some((c1.clone(), [16, 7, 7])),
            cnn2: c2.clone(),
            cnn2_shape: [16, 7, 7],
            cnn3: c3.clone(),
            cnn3_shape: [16, 7, 7],
        };
        let enc = head.encode(
            &conv,
            &vec![0.0; b * config.history * config.state_features],
        );
        assert!(enc.own_static());
        let t = |v: Vec<f32>| Tensor::<4>::from_data(TensorData::new(v, [b, 16, 7, 7]), &device);
        let burn: Vec<f32> = (model.cnn1.forward_after_convs(t(c1))
            + model.cnn2.forward_after_convs(t(c2))
            + model.cnn3.forward_after_convs(t(c3)))
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
        close(&enc.maps, &burn, 1e-5);
    }

    /// The recursive variant and the CNN-CVAE keep burn's decoder; their map branches still
    /// run here.
    #[test]
    fn only_one_pass_lstm_networks_decode_on_the_host() {
        let device = device();
        for kind in [ModelKind::MaipRecursive, ModelKind::CnnCvae] {
            let model = ModelConfig::of(kind).init_seeded(&device, 1);
            assert!(!model.host_head(false).decodes(), "{kind}");
        }
    }
}
