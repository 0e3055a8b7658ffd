//! CNN2's and CNN3's convolutions computed from the rasters' non-zero cells.
//!
//! X̂2 and X3 are almost all zeros: a few entity footprints and light cells in each of T_h
//! frames of 100 × 100 cells. The dense 3×3 stride-2 first convolution spends T_h · 9
//! multiply-adds per output cell and channel (60 % of the branch's work with channels
//! 8-16-16-16); here each non-zero input cell adds its kernel taps to the at most 2 × 2 output
//! cells it reaches ([`SparseConv`]), and deeper layers do the same from the cells whose
//! values differ from what an empty raster gives ([`SparseStack`]). Equal to the dense
//! convolutions up to float summation order (tested).

use burn::nn::conv::Conv2d;

use crate::features::SparseRasters;

/// One convolution (groups 1, dilation 1, square kernel, symmetric padding) with its ReLU, as
/// host arrays.
#[derive(Debug, Clone)]
pub struct SparseConv {
    out: usize,
    cin: usize,
    k: usize,
    stride: usize,
    pad: usize,
    /// `[cin, k, k, out]`: the output channels innermost, as the scatter walks them.
    taps: Vec<f32>,
    bias: Vec<f32>,
}

impl SparseConv {
    /// From a burn convolution whose geometry the caller states (the branch built it so).
    pub fn new(conv: &Conv2d, stride: usize, pad: usize) -> Self {
        let [out, cin, k, k2] = conv.weight.val().dims();
        assert_eq!(k, k2, "square kernels");
        let w = conv
            .weight
            .val()
            .into_data()
            .try_to_vec::<f32>()
            .expect("f32 weights");
        // [out, cin, k, k] → [cin, k, k, out]
        let mut taps = vec![0.0; w.len()];
        for o in 0..out {
            for c in 0..cin {
                for t in 0..k * k {
                    taps[(c * k * k + t) * out + o] = w[(o * cin + c) * k * k + t];
                }
            }
        }
        let bias = match &conv.bias {
            Some(b) => b.val().into_data().try_to_vec::<f32>().expect("f32 bias"),
            None => vec![0.0; out],
        };
        Self {
            out,
            cin,
            k,
            stride,
            pad,
            taps,
            bias,
        }
    }

    /// Output cells per side for `n` input cells.
    pub fn out_size(&self, n: usize) -> usize {
        (n + 2 * self.pad - self.k) / self.stride + 1
    }
}

impl SparseConv {
    /// The first and last output index that input index `i` reaches, on an axis of `m`
    /// outputs: output o reads inputs o·stride − pad + t for taps t in 0..k.
    fn span(&self, i: usize, m: usize) -> [u32; 2] {
        let first = (i + self.pad + 1)
            .saturating_sub(self.k)
            .div_ceil(self.stride);
        let last = ((i + self.pad) / self.stride).min(m - 1);
        [first as u32, last as u32]
    }

    /// The (output index, tap) pairs through which input index `i` reaches the output, given
    /// its [`span`](Self::span).
    fn reach(&self, i: usize, [first, last]: [u32; 2]) -> impl Iterator<Item = (usize, usize)> {
        let (pad, stride) = (self.pad, self.stride);
        (first as usize..=last as usize).map(move |o| (o, i + pad - o * stride))
    }

    /// Dense convolution without ReLU of a channels-last map `[n, n, cin]` →
    /// `[m, m, out]`, bias included: the background the sparse stack deviates from.
    fn dense_channels_last(&self, x: &[f32], n: usize) -> Vec<f32> {
        let (m, out, k, cin) = (self.out_size(n), self.out, self.k, self.cin);
        let mut y: Vec<f32> = std::iter::repeat_n(&self.bias, m * m)
            .flatten()
            .copied()
            .collect();
        for i in 0..n {
            for j in 0..n {
                let v = &x[(i * n + j) * cin..][..cin];
                for (oi, ti) in self.reach(i, self.span(i, m)) {
                    for (oj, tj) in self.reach(j, self.span(j, m)) {
                        let acc = &mut y[(oi * m + oj) * out..][..out];
                        for (c, &vc) in v.iter().enumerate() {
                            let taps = &self.taps[((c * k + ti) * k + tj) * out..][..out];
                            for (a, &w) in acc.iter_mut().zip(taps) {
                                *a += vc * w;
                            }
                        }
                    }
                }
            }
        }
        y
    }
}

/// One layer of a [`SparseStack`]: its convolution, its grid sizes and the background its
/// pre-activation takes where no input deviates (`[m, m, out]`, channels last).
#[derive(Debug, Clone)]
struct StackLayer {
    conv: SparseConv,
    n: usize,
    m: usize,
    /// `[first, last]` output index reached by each input index (see [`SparseConv::reach`]),
    /// looked up rather than recomputed: its divisions were a fifth of the stack's own time.
    spans: Vec<[u32; 2]>,
    background_pre: Vec<f32>,
    background: Vec<f32>,
}

/// A whole stride-2 convolution stack (each layer with its ReLU) computed as "background +
/// sparse deviation". With an all-zero input every layer's output is a fixed map (the biases
/// propagated, zero padding shaping the borders), computed once; a raster's non-zero cells
/// change only the outputs they reach, layer by layer, so each layer works on the cells
/// whose inputs deviate from the background instead of the whole grid. Exact up to float
/// summation order.
#[derive(Debug, Clone)]
pub struct SparseStack {
    layers: Vec<StackLayer>,
}

impl SparseStack {
    /// From the convolutions of a branch (stride and padding as the branch built them) over
    /// `n × n` inputs. `None` without convolutions.
    pub fn new(convs: &[Conv2d], stride: usize, n: usize) -> Option<Self> {
        let mut layers: Vec<StackLayer> = Vec::with_capacity(convs.len());
        let mut size = n;
        for conv in convs {
            let c = SparseConv::new(conv, stride, conv.kernel_size[0] / 2);
            let m = c.out_size(size);
            let input = match layers.last() {
                Some(prev) => prev.background.clone(),
                None => vec![0.0; size * size * c.cin],
            };
            let background_pre = c.dense_channels_last(&input, size);
            let background = background_pre.iter().map(|v| v.max(0.0)).collect();
            let spans = (0..size).map(|i| c.span(i, m)).collect();
            layers.push(StackLayer {
                conv: c,
                n: size,
                m,
                spans,
                background_pre,
                background,
            });
            size = m;
        }
        (!layers.is_empty()).then_some(Self { layers })
    }

    /// The last layer's output: `[channels, cells, cells]`.
    pub fn out_shape(&self) -> [usize; 3] {
        let l = self.layers.last().expect("at least one layer");
        [l.conv.out, l.m, l.m]
    }

    /// The stack with its ReLUs over `x`, `b` vehicles of `cin` planes of `n × n` cells each
    /// (`[b, cin, n, n]` as non-zero cells) → `[b, channels, cells, cells]` dense.
    pub fn forward(&self, x: &SparseRasters, b: usize) -> Vec<f32> {
        let first = &self.layers[0];
        assert_eq!(
            (x.planes(), x.plane_len()),
            (b * first.conv.cin, first.n * first.n),
            "input [b, cin, n, n]"
        );
        let [co, cm, _] = self.out_shape();
        let per = co * cm * cm;
        let mut out = vec![0.0; b * per];
        let mut scratch = Scratch::new(&self.layers);
        for (bi, y) in out.chunks_exact_mut(per).enumerate() {
            self.forward_one(x, bi * first.conv.cin, &mut scratch, y);
            scratch.reset();
        }
        out
    }

    /// One vehicle, its input planes `first_plane..first_plane + cin` of `x`, into `y`
    /// `[channels, cells, cells]`. Leaves its deviations in `s` (see [`Scratch::reset`]).
    fn forward_one(&self, x: &SparseRasters, first_plane: usize, s: &mut Scratch, y: &mut [f32]) {
        // Layer 1: the deviation is the raster itself (its background is zero).
        let l0 = &self.layers[0];
        let (n, m, k, out) = (l0.n, l0.m, l0.conv.k, l0.conv.out);
        let d0 = &mut s.layers[0];
        for c in 0..l0.conv.cin {
            let (cells, values) = x.plane(first_plane + c);
            for (&cell, &v) in cells.iter().zip(values) {
                let (i, j) = (cell as usize / n, cell as usize % n);
                for (oi, ti) in l0.conv.reach(i, l0.spans[i]) {
                    for (oj, tj) in l0.conv.reach(j, l0.spans[j]) {
                        let o = oi * m + oj;
                        d0.touch(o);
                        let taps = &l0.conv.taps[((c * k + ti) * k + tj) * out..][..out];
                        for (a, &w) in d0.dev[o * out..][..out].iter_mut().zip(taps) {
                            *a += v * w;
                        }
                    }
                }
            }
        }
        deviate(l0, &mut d0.dev, &d0.active);
        // Deeper layers: the same scatter, from the input cells that deviate from the
        // background (the active cells of the layer before) and their channels that do: an
        // output cell's deviation is the sum over the inputs it reads of their deviations
        // times the taps, and inputs that do not deviate add nothing. (Gathering each active
        // output's whole 3 × 3 × cin patch into one matrix product instead multiplied those
        // zeros too, and packing the small matrices cost as much as the product.)
        for (li, l) in self.layers.iter().enumerate().skip(1) {
            let (n, m, k, out, cin) = (l.n, l.m, l.conv.k, l.conv.out, l.conv.cin);
            let (before, after) = s.layers.split_at_mut(li);
            let (input, here) = (&before[li - 1], &mut after[0]);
            for &cell in &input.active {
                let (i, j) = (cell / n, cell % n);
                let v = &input.dev[cell * cin..][..cin];
                for (oi, ti) in l.conv.reach(i, l.spans[i]) {
                    for (oj, tj) in l.conv.reach(j, l.spans[j]) {
                        let o = oi * m + oj;
                        here.touch(o);
                        let acc = &mut here.dev[o * out..][..out];
                        for (c, &vc) in v.iter().enumerate() {
                            if vc == 0.0 {
                                continue;
                            }
                            let taps = &l.conv.taps[((c * k + ti) * k + tj) * out..][..out];
                            for (a, &w) in acc.iter_mut().zip(taps) {
                                *a += vc * w;
                            }
                        }
                    }
                }
            }
            deviate(l, &mut here.dev, &here.active);
        }
        // The last layer's output: background plus deviations, channels first.
        let l = self.layers.last().expect("at least one layer");
        let last = s.layers.last().expect("one scratch per layer");
        let (m, out) = (l.m, l.conv.out);
        for cell in 0..m * m {
            for o in 0..out {
                y[o * m * m + cell] = l.background[cell * out + o] + last.dev[cell * out + o];
            }
        }
    }
}

/// Per-layer deviation maps, reused vehicle after vehicle: zero everywhere but at the active
/// cells of the vehicle in hand, and zeroed there again afterwards ([`Scratch::reset`]) rather
/// than allocated and cleared whole (a 50 × 50 × 8 first layer is 80 kB per vehicle).
struct Scratch {
    layers: Vec<LayerScratch>,
}

struct LayerScratch {
    /// `[m, m, out]` channels last.
    dev: Vec<f32>,
    touched: Vec<bool>,
    active: Vec<usize>,
}

impl LayerScratch {
    /// Marks output cell `o` active (once).
    fn touch(&mut self, o: usize) {
        if !self.touched[o] {
            self.touched[o] = true;
            self.active.push(o);
        }
    }
}

impl Scratch {
    fn new(layers: &[StackLayer]) -> Self {
        Self {
            layers: layers
                .iter()
                .map(|l| LayerScratch {
                    dev: vec![0.0; l.m * l.m * l.conv.out],
                    touched: vec![false; l.m * l.m],
                    active: Vec::new(),
                })
                .collect(),
        }
    }

    /// Back to all zeros, touching only the cells the last vehicle made active.
    fn reset(&mut self) {
        for l in &mut self.layers {
            let out = l.dev.len() / l.touched.len();
            for &o in &l.active {
                l.dev[o * out..][..out].fill(0.0);
                l.touched[o] = false;
            }
            l.active.clear();
        }
    }
}

/// Turns a layer's accumulated input deviations at the active cells into its output's
/// deviation from the background: ReLU(background_pre + acc) − ReLU(background_pre).
fn deviate(l: &StackLayer, acc: &mut [f32], active: &[usize]) {
    let out = l.conv.out;
    for &o in active {
        let at = o * out..(o + 1) * out;
        let (pre, bg) = (&l.background_pre[at.clone()], &l.background[at.clone()]);
        for ((a, &p), &b) in acc[at].iter_mut().zip(pre).zip(bg) {
            *a = (p + *a).max(0.0) - b;
        }
    }
}

/// The convolution stacks of the two dynamic branches, taken from a model once.
#[derive(Debug, Clone)]
pub struct SparseBranches {
    pub cnn2: SparseStack,
    pub cnn3: SparseStack,
}

impl SparseBranches {
    /// CNN2 over X̂2 and CNN3 over X3 for `b` vehicles (`[b, T, n, n]` as non-zero cells).
    pub fn convolve(&self, x2: &SparseRasters, x3: &SparseRasters, b: usize) -> Convolved {
        Convolved {
            vehicles: b,
            cnn2: self.cnn2.forward(x2, b),
            cnn2_shape: self.cnn2.out_shape(),
            cnn3: self.cnn3.forward(x3, b),
            cnn3_shape: self.cnn3.out_shape(),
        }
    }
}

/// CNN2's and CNN3's outputs (after their ReLUs) for a batch's vehicles, computed on the host
/// ahead of the forward pass: `[B, C, m, m]` each, channels first, as the branches' FC layers
/// read them. Batches of one model concatenate.
#[derive(Debug, Clone, PartialEq)]
pub struct Convolved {
    pub vehicles: usize,
    pub cnn2: Vec<f32>,
    /// `[C, m, m]` per vehicle.
    pub cnn2_shape: [usize; 3],
    pub cnn3: Vec<f32>,
    pub cnn3_shape: [usize; 3],
}

impl Convolved {
    /// Appends `other`'s vehicles after these.
    pub fn extend(&mut self, other: Convolved) {
        assert_eq!(
            (self.cnn2_shape, self.cnn3_shape),
            (other.cnn2_shape, other.cnn3_shape),
            "outputs of one model's convolutions"
        );
        self.vehicles += other.vehicles;
        self.cnn2.extend(other.cnn2);
        self.cnn3.extend(other.cnn3);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::nn::PaddingConfig2d;
    use burn::nn::conv::Conv2dConfig;
    use burn::tensor::{Device, Tensor, TensorData};
    use rand::{RngExt, SeedableRng};

    #[allow(deprecated)] // the service's CPU backend
    fn device() -> Device {
        Device::ndarray()
    }

    /// `convs` (cin, out) channel pairs, 3×3, stride 2, padding 1, over `b` inputs of
    /// `cin × n × n` with about `density` of their cells non-zero: the stack against burn's
    /// convolutions + ReLUs.
    fn check(
        rng: &mut rand::rngs::StdRng,
        cin: usize,
        n: usize,
        channels: &[(usize, usize)],
        b: usize,
        density: f32,
    ) -> [usize; 3] {
        let d = device();
        // burn's initialiser draws from its global generator, which seeded tests seed under
        // this lock: draw under it too, never between their seeding and drawing.
        let convs: Vec<_> = {
            let _guard = crate::model::network::SEEDED_INIT
                .lock()
                .unwrap_or_else(|e| e.into_inner());
            channels
                .iter()
                .map(|&(i, o)| {
                    let conv = Conv2dConfig::new([i, o], [3, 3])
                        .with_stride([2, 2])
                        .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                        .init(&d);
                    crate::model::network::materialise(&conv);
                    conv
                })
                .collect()
        };
        let x: Vec<f32> = (0..b * cin * n * n)
            .map(|_| {
                if rng.random::<f32>() < density {
                    rng.random::<f32>()
                } else {
                    0.0
                }
            })
            .collect();
        let mut t = Tensor::<4>::from_data(TensorData::new(x.clone(), [b, cin, n, n]), &d);
        for c in &convs {
            t = burn::tensor::activation::relu(c.forward(t));
        }
        let dense = t.into_data().try_to_vec::<f32>().unwrap();
        let stack = SparseStack::new(&convs, 2, n).unwrap();
        let got = stack.forward(&SparseRasters::from_dense(&x, n * n), b);
        assert_eq!(got.len(), dense.len());
        for (i, (a, e)) in got.iter().zip(&dense).enumerate() {
            assert!((a - e).abs() < 1e-4, "{cin}x{n}: cell {i}: {a} vs {e}");
        }
        stack.out_shape()
    }

    /// The whole stack at the model's sizes: 10 frames of 100 × 100, channels 8-16-16-16.
    #[test]
    fn the_stack_equals_the_dense_convolutions() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(4);
        let channels = [(10, 8), (8, 16), (16, 16), (16, 16)];
        assert_eq!(check(&mut rng, 10, 100, &channels, 2, 0.01), [16, 7, 7]);
    }

    /// Against burn's convolutions + ReLUs at odd and even sizes, and with empty inputs.
    #[test]
    fn equals_the_dense_convolutions_at_other_sizes() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        for (cin, n, density) in [(3, 9, 0.05), (2, 8, 0.1), (4, 17, 0.0)] {
            check(&mut rng, cin, n, &[(cin, 5), (5, 4)], 3, density);
        }
    }
}
