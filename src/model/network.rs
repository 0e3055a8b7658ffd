//! The MAIP network (Fig. 3, eq. 4) and its CVAE head (eq. 5), as burn modules.
//!
//! Shapes: B vehicles, T = T_h frames, H = W = grid cells, F = X4's columns, S = output frames
//! per pass (T_p, or 1 for the recursive variant), L = latent size.
//!
//! ```text
//! X1 [1|B,1,H,W] ─CNN1─FC1─┐
//! X̂2 [B,T,H,W]  ─CNN2─FC2─┤
//! X3 [B,T,H,W]  ─CNN3─FC3─┼─ Σ [B,8] ─FC5─ X_out [B,16] ─┬─ decoder(X_out, z) → [B, S·2]
//! X4 [B,T,F]    ─LSTM─FC4─┘                             └─ encoder(X_out, Y) → μ, log σ² [B,L]
//! ```
//!
//! X1 is the same for every vehicle of a map, so `static_features` runs CNN1 → FC1 once and
//! every later pass broadcasts its [1, 8] row; `encode_full` is the uncached pass it must equal.

use burn::module::Module;
use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, Lstm, LstmConfig, PaddingConfig2d};
use burn::tensor::activation::relu;
use burn::tensor::{Device, Tensor};

use super::active::ActivePlan;
use super::config::ModelConfig;
use super::head::Encoded;
use super::sparse::{SparseBranches, SparseStack};

/// Every convolution's stride; padding is kernel / 2.
pub(crate) const STRIDE: usize = 2;

/// A 3×3 convolution stack (stride 2, ReLU) followed by its fully connected layer:
/// `g(W_i f_i(X_i) + b_i)`.
#[derive(Module, Debug)]
pub struct ConvBranch {
    convs: Vec<Conv2d>,
    pub(super) fc: Linear,
}

impl ConvBranch {
    fn new(in_channels: usize, c: &ModelConfig, device: &Device) -> Self {
        let k = c.kernel_size;
        let mut convs = Vec::with_capacity(c.conv_channels.len());
        let mut channels = in_channels;
        for &out in &c.conv_channels {
            convs.push(
                Conv2dConfig::new([channels, out], [k, k])
                    .with_stride([STRIDE, STRIDE])
                    .with_padding(PaddingConfig2d::Explicit(k / 2, k / 2, k / 2, k / 2))
                    .init(device),
            );
            channels = out;
        }
        let n = c.conv_out_cells();
        Self {
            convs,
            fc: LinearConfig::new(channels * n * n, c.branch_units).init(device),
        }
    }

    /// `[N, C, H, W]` → `[N, branch_units]`.
    pub fn forward(&self, x: Tensor<4>) -> Tensor<2> {
        let x = self.convs.iter().fold(x, |x, conv| relu(conv.forward(x)));
        let [n, c, h, w] = x.dims();
        relu(self.fc.forward(x.reshape([n, c * h * w])))
    }

    /// The convolutions as a [`SparseStack`] over `cells × cells` inputs (none without
    /// convolutions).
    pub fn sparse_stack(&self, cells: usize) -> Option<SparseStack> {
        SparseStack::new(&self.convs, STRIDE, cells)
    }

    /// [`Self::forward`] over a batch's active cells ([`super::active`]): the same values
    /// and gradients, without convolving the rasters' zeros.
    pub fn forward_active(&self, plan: &ActivePlan, device: &Device) -> Tensor<2> {
        self.forward_after_convs(super::active::forward(&self.convs, plan, device))
    }

    /// [`Self::forward`] after the convolutions and their ReLUs: `[N, C, H', W']` →
    /// `[N, branch_units]`.
    pub fn forward_after_convs(&self, x: Tensor<4>) -> Tensor<2> {
        let [n, c, h, w] = x.dims();
        relu(self.fc.forward(x.reshape([n, c * h * w])))
    }
}

/// X4's branch: the LSTM's last hidden state (MAIP) or two fully connected layers over the
/// flattened history (CNN-CVAE), then FC4.
#[derive(Module, Debug)]
pub struct StateBranch {
    pub(super) lstm: Option<Lstm>,
    flat: Option<Linear>,
    pub(super) fc: Linear,
}

impl StateBranch {
    fn new(c: &ModelConfig, device: &Device) -> Self {
        let (lstm, flat, width) = if c.kind.uses_lstm() {
            let lstm = LstmConfig::new(c.state_features, c.lstm_hidden, true).init(device);
            (Some(lstm), None, c.lstm_hidden)
        } else {
            let flat = LinearConfig::new(c.history * c.state_features, c.cvae_hidden).init(device);
            (None, Some(flat), c.cvae_hidden)
        };
        Self {
            lstm,
            flat,
            fc: LinearConfig::new(width, c.branch_units).init(device),
        }
    }

    /// `[B, T, F]` → `[B, branch_units]`.
    pub fn forward(&self, x4: Tensor<3>) -> Tensor<2> {
        let h = match (&self.lstm, &self.flat) {
            (Some(lstm), _) => lstm.forward(x4, None).1.hidden,
            (None, Some(flat)) => {
                let [b, t, f] = x4.dims();
                relu(flat.forward(x4.reshape([b, t * f])))
            }
            (None, None) => unreachable!("StateBranch::new builds one of the two"),
        };
        relu(self.fc.forward(h))
    }
}

/// Two fully connected layers of `hidden` units (ReLU) and a linear output layer.
#[derive(Module, Debug)]
pub struct Mlp {
    pub(super) hidden: Vec<Linear>,
    pub(super) out: Linear,
}

impl Mlp {
    fn new(input: usize, hidden: usize, output: usize, device: &Device) -> Self {
        Self {
            hidden: vec![
                LinearConfig::new(input, hidden).init(device),
                LinearConfig::new(hidden, hidden).init(device),
            ],
            out: LinearConfig::new(hidden, output).init(device),
        }
    }

    pub fn forward(&self, x: Tensor<2>) -> Tensor<2> {
        let x = self.hidden.iter().fold(x, |x, l| relu(l.forward(x)));
        self.out.forward(x)
    }
}

/// The cached output of the static branch, `g(W1 f1(X1) + b1)`: `[1, branch_units]`.
#[derive(Debug, Clone)]
pub struct StaticFeatures(pub Tensor<2>);

impl StaticFeatures {
    /// Its size in memory (f32 elements).
    pub fn bytes(&self) -> usize {
        self.0.shape().num_elements() * std::mem::size_of::<f32>()
    }
}

/// What the CVAE's encoder gives for a batch: the latent's mean and log-variance, `[B, L]`.
#[derive(Debug, Clone)]
pub struct Posterior {
    pub mean: Tensor<2>,
    pub log_var: Tensor<2>,
}

/// MAIP and its variants (which parts exist is decided by `ModelConfig::kind`).
#[derive(Module, Debug)]
pub struct Maip {
    pub(super) cnn1: ConvBranch,
    pub(super) cnn2: ConvBranch,
    pub(super) cnn3: ConvBranch,
    pub(super) state: StateBranch,
    pub(super) fc5: Linear,
    /// Q(z | X_out, Y) → [μ, log σ²] (generative variants only; unused at inference).
    encoder: Option<Mlp>,
    /// P(Y | X_out, z) (or X_out alone for the deterministic CNN-LSTM) → `[B, S·2]`.
    pub(super) decoder: Mlp,
    latent: usize,
    steps: usize,
}

/// burn's CPU backends draw initial weights from one process-wide generator: seeding it and
/// drawing from it must not interleave with another thread's. Hold it while building a module
/// and [`materialise`] the module before letting go.
pub(crate) static SEEDED_INIT: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Draws a module's initial weights now. burn initialises parameters lazily, on their first
/// use: a model built under [`SEEDED_INIT`] would otherwise draw during its first forward
/// pass, interleaved with whatever other threads draw then (a seeded training run was not
/// reproducible beside concurrent tests).
pub(crate) fn materialise<M: Module>(module: &M) {
    struct Touch;
    impl burn::module::ModuleVisitor for Touch {
        fn visit_float<const D: usize>(&mut self, param: &burn::module::Param<Tensor<D>>) {
            let _ = param.val();
        }
    }
    module.visit(&mut Touch);
}

impl ModelConfig {
    /// Builds the network with fresh weights drawn from `seed`: the same seed gives the same
    /// weights, whatever other threads do.
    pub fn init_seeded(&self, device: &Device, seed: u64) -> Maip {
        let _guard = SEEDED_INIT.lock().unwrap_or_else(|e| e.into_inner());
        device.seed(seed);
        let m = self.build(device);
        materialise(&m);
        m
    }

    /// Builds the network with fresh weights from the device's generator as it stands (under
    /// the same lock, so that it cannot draw between another thread's seeding and drawing).
    pub fn init(&self, device: &Device) -> Maip {
        let _guard = SEEDED_INIT.lock().unwrap_or_else(|e| e.into_inner());
        let m = self.build(device);
        materialise(&m);
        m
    }

    fn build(&self, device: &Device) -> Maip {
        let steps = self.net_steps();
        let latent = if self.kind.generative() {
            self.latent
        } else {
            0
        };
        let encoder = self.kind.generative().then(|| {
            Mlp::new(
                self.fused_units + steps * 2,
                self.cvae_hidden,
                2 * latent,
                device,
            )
        });
        Maip {
            cnn1: ConvBranch::new(1, self, device),
            cnn2: ConvBranch::new(self.history, self, device),
            cnn3: ConvBranch::new(self.history, self, device),
            state: StateBranch::new(self, device),
            fc5: LinearConfig::new(self.branch_units, self.fused_units).init(device),
            encoder,
            decoder: Mlp::new(
                self.fused_units + latent,
                self.cvae_hidden,
                steps * 2,
                device,
            ),
            latent,
            steps,
        }
    }
}

impl Maip {
    /// Latent size (0 for the deterministic variant).
    pub fn latent(&self) -> usize {
        self.latent
    }

    /// Frames output per pass.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// CNN1 → FC1 over the map's X1 `[1, 1, H, W]`, computed once per map — or, for
    /// egocentric input, over each vehicle's window `[B, 1, H, W]` (then `[B, units]`, which
    /// [`Self::map_features`] takes as it is).
    pub fn static_features(&self, x1: Tensor<4>) -> StaticFeatures {
        StaticFeatures(self.cnn1.forward(x1))
    }

    /// [`Self::static_features`] over the active cells of `plan`, the maps' X1 `[M, 1, H, W]`
    /// ([`super::active`]): `[M, units]`, for training.
    pub fn static_features_active(&self, plan: &ActivePlan, device: &Device) -> StaticFeatures {
        StaticFeatures(self.cnn1.forward_active(plan, device))
    }

    /// The dynamic maps' part of eq. 4's sum, FC1 (cached) + FC2 + FC3: `[B, branch_units]`.
    /// It does not depend on X4, so a recursive rollout computes it once.
    pub fn map_features(&self, st: &StaticFeatures, x2: Tensor<4>, x3: Tensor<4>) -> Tensor<2> {
        let b = x2.dims()[0];
        let s1 = st.0.clone().expand([b as i64, -1]);
        s1 + self.cnn2.forward(x2) + self.cnn3.forward(x3)
    }

    /// The per-vehicle branches on the host over `cells × cells` rasters: the dynamic
    /// branches' convolutions and the layers after them ([`super::head`]).
    /// `egocentric`: CNN1 too, which then runs per vehicle.
    pub fn sparse_branches(&self, cells: usize, egocentric: bool) -> Option<SparseBranches> {
        let cnn1 = match egocentric {
            true => Some(self.cnn1.sparse_stack(cells)?),
            false => None,
        };
        Some(SparseBranches {
            cnn1,
            cnn2: self.cnn2.sparse_stack(cells)?,
            cnn3: self.cnn3.sparse_stack(cells)?,
            head: std::sync::Arc::new(self.host_head(egocentric)),
        })
    }

    /// [`Self::map_features`] from the map branches computed on the host
    /// ([`SparseBranches::encode`]): their sum, plus X1's cached row `st` where the sum does
    /// not hold CNN1's per-vehicle one.
    pub fn map_features_encoded(
        &self,
        st: &StaticFeatures,
        enc: &Encoded,
        device: &Device,
    ) -> Tensor<2> {
        let [b, u] = [enc.vehicles, enc.maps.len() / enc.vehicles.max(1)];
        let maps = Tensor::<2>::from_data(
            burn::tensor::TensorData::new(enc.maps.clone(), [b, u]),
            device,
        );
        match enc.own_static() {
            true => maps,
            false => maps + st.0.clone().expand([b as i64, -1]),
        }
    }

    /// X_out = g(W5 (maps + FC4(h(X4))) + b5): `[B, fused_units]`.
    pub fn fuse(&self, maps: Tensor<2>, x4: Tensor<3>) -> Tensor<2> {
        relu(self.fc5.forward(maps + self.state.forward(x4)))
    }

    /// X_out with the static branch cached.
    pub fn encode(
        &self,
        st: &StaticFeatures,
        x2: Tensor<4>,
        x3: Tensor<4>,
        x4: Tensor<3>,
    ) -> Tensor<2> {
        self.fuse(self.map_features(st, x2, x3), x4)
    }

    /// [`Self::encode`] with CNN2 and CNN3 over the batch's active cells (the training path):
    /// `x2`, `x3` are the plans of X̂2 and X3.
    pub fn encode_active(
        &self,
        st: &StaticFeatures,
        x2: &ActivePlan,
        x3: &ActivePlan,
        x4: Tensor<3>,
        device: &Device,
    ) -> Tensor<2> {
        let b = x2.vehicles();
        let s1 = st.0.clone().expand([b as i64, -1]);
        let maps = s1 + self.cnn2.forward_active(x2, device) + self.cnn3.forward_active(x3, device);
        self.fuse(maps, x4)
    }

    /// X_out running CNN1 on a per-vehicle X1 `[B, 1, H, W]` (the uncached pass).
    pub fn encode_full(
        &self,
        x1: Tensor<4>,
        x2: Tensor<4>,
        x3: Tensor<4>,
        x4: Tensor<3>,
    ) -> Tensor<2> {
        let maps = self.cnn1.forward(x1) + self.cnn2.forward(x2) + self.cnn3.forward(x3);
        self.fuse(maps, x4)
    }

    /// Q(z | X_out, Y): `x_out [B, fused]`, `y [B, S·2]` → μ, log σ² `[B, L]`. `None` for the
    /// deterministic variant.
    pub fn posterior(&self, x_out: Tensor<2>, y: Tensor<2>) -> Option<Posterior> {
        let enc = self.encoder.as_ref()?;
        let h = enc.forward(Tensor::cat(vec![x_out, y], 1));
        let l = self.latent;
        Some(Posterior {
            mean: h.clone().narrow(1, 0, l),
            log_var: h.narrow(1, l, l),
        })
    }

    /// The same network with its outputs in other units: output i (of `[S·2]`) multiplied by
    /// `factors[i]`, and the encoder's Y input, which comes in the new units, divided by it, so
    /// every prediction and posterior is unchanged. For fine-tuning into other target scales.
    pub fn rescale_outputs(mut self, factors: &[f32]) -> Self {
        /// `param ⊙ per` (broadcast), still a trainable leaf if it was one.
        fn scaled<const D: usize>(
            param: burn::module::Param<Tensor<D>>,
            per: Tensor<D>,
        ) -> burn::module::Param<Tensor<D>> {
            param.map(|w| {
                let grad = w.is_require_grad();
                (w * per).detach().set_require_grad(grad)
            })
        }
        let n = factors.len();
        let device = self.decoder.out.weight.device();
        let cols = Tensor::<1>::from_floats(factors, &device);
        // Linear weights are [in, out]: the decoder's output columns, the encoder's Y rows.
        self.decoder.out.weight = scaled(self.decoder.out.weight, cols.clone().reshape([1, n]));
        self.decoder.out.bias = self.decoder.out.bias.map(|b| scaled(b, cols));
        if let Some(enc) = self.encoder.as_mut() {
            let first = &mut enc.hidden[0];
            let [inputs, _] = first.weight.dims();
            let rows: Vec<f32> = std::iter::repeat_n(1.0, inputs - n)
                .chain(factors.iter().map(|f| 1.0 / f))
                .collect();
            let rows = Tensor::<1>::from_floats(rows.as_slice(), &device).reshape([inputs, 1]);
            first.weight = scaled(first.weight.clone(), rows);
        }
        self
    }

    /// The decoder: `x_out [N, fused]` and `z [N, L]` (ignored, may be `None`, for the
    /// deterministic variant) → `[N, S·2]`, per frame (Δspeed, Δyaw) in target units.
    pub fn decode(&self, x_out: Tensor<2>, z: Option<Tensor<2>>) -> Tensor<2> {
        let input = match z {
            Some(z) if self.latent > 0 => Tensor::cat(vec![x_out, z], 1),
            _ => x_out,
        };
        self.decoder.forward(input)
    }
}
