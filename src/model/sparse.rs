//! CNN2's and CNN3's convolutions computed from the rasters' non-zero cells.
//!
//! X̂2 and X3 are almost all zeros: a few entity footprints and light cells in each of T_h
//! frames of 100 × 100 cells. The dense 3×3 stride-2 first convolution spends T_h · 9
//! multiply-adds per output cell and channel (60 % of the branch's work with channels
//! 8-16-16-16); here each non-zero input cell adds its kernel taps to the at most 2 × 2 output
//! cells it reaches ([`SparseConv`]), and deeper layers work on the cells that differ from
//! what an empty raster gives ([`SparseStack`]). Equal to the dense convolutions up to float
//! summation order (tested).

use burn::nn::conv::Conv2d;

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

    pub fn out_channels(&self) -> usize {
        self.out
    }

    /// Output cells per side for `n` input cells.
    pub fn out_size(&self, n: usize) -> usize {
        (n + 2 * self.pad - self.k) / self.stride + 1
    }

    /// ReLU(conv(x)) for `x` `[b, cin, n, n]` → `[b, out, m, m]`, m = [`Self::out_size`].
    pub fn forward_relu(&self, x: &[f32], b: usize, n: usize) -> Vec<f32> {
        assert_eq!(x.len(), b * self.cin * n * n, "input [b, cin, n, n]");
        let (m, out, k) = (self.out_size(n), self.out, self.k);
        // Accumulate channels-last `[b, m, m, out]` (the inner loop contiguous), from the bias.
        let mut acc: Vec<f32> = std::iter::repeat_n(&self.bias, b * m * m)
            .flatten()
            .copied()
            .collect();
        for bi in 0..b {
            for c in 0..self.cin {
                let plane = &x[(bi * self.cin + c) * n * n..][..n * n];
                for (cell, &v) in plane.iter().enumerate() {
                    if v == 0.0 {
                        continue;
                    }
                    let (i, j) = (cell / n, cell % n);
                    for (oi, ti) in self.reach(i, m) {
                        for (oj, tj) in self.reach(j, m) {
                            let taps = &self.taps[((c * k + ti) * k + tj) * out..][..out];
                            let a = &mut acc[((bi * m + oi) * m + oj) * out..][..out];
                            for (a, &w) in a.iter_mut().zip(taps) {
                                *a += v * w;
                            }
                        }
                    }
                }
            }
        }
        // ReLU, and back to channels-first `[b, out, m, m]`.
        let mut y = vec![0.0; b * out * m * m];
        for bi in 0..b {
            for cell in 0..m * m {
                for o in 0..out {
                    y[(bi * out + o) * m * m + cell] = acc[(bi * m * m + cell) * out + o].max(0.0);
                }
            }
        }
        y
    }
}

impl SparseConv {
    /// The (output index, tap) pairs through which input index `i` reaches the output, on an
    /// axis of `m` outputs: output o reads inputs o·stride − pad + t for taps t in 0..k.
    fn reach(&self, i: usize, m: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        let first = (i + self.pad + 1)
            .saturating_sub(self.k)
            .div_ceil(self.stride);
        let last = ((i + self.pad) / self.stride).min(m - 1);
        (first..=last).map(move |o| (o, i + self.pad - o * self.stride))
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
                for (oi, ti) in self.reach(i, m) {
                    for (oj, tj) in self.reach(j, m) {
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
            layers.push(StackLayer {
                conv: c,
                n: size,
                m,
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

    /// The stack with its ReLUs over `x` `[b, cin, n, n]` → `[b, channels, cells, cells]`.
    pub fn forward(&self, x: &[f32], b: usize) -> Vec<f32> {
        let first = &self.layers[0];
        let plane = first.n * first.n;
        assert_eq!(x.len(), b * first.conv.cin * plane, "input [b, cin, n, n]");
        let [co, cm, _] = self.out_shape();
        let mut out = Vec::with_capacity(b * co * cm * cm);
        for bi in 0..b {
            out.extend(
                self.forward_one(&x[bi * first.conv.cin * plane..][..first.conv.cin * plane]),
            );
        }
        out
    }

    fn forward_one(&self, x: &[f32]) -> Vec<f32> {
        // Layer 1: the deviation is the raster itself (its background is zero).
        let l0 = &self.layers[0];
        let (n, m, k, out) = (l0.n, l0.m, l0.conv.k, l0.conv.out);
        let mut acc = vec![0.0f32; m * m * out];
        let mut touched = vec![false; m * m];
        let mut active: Vec<usize> = Vec::new();
        for c in 0..l0.conv.cin {
            for (cell, &v) in x[c * n * n..][..n * n].iter().enumerate() {
                if v == 0.0 {
                    continue;
                }
                let (i, j) = (cell / n, cell % n);
                for (oi, ti) in l0.conv.reach(i, m) {
                    for (oj, tj) in l0.conv.reach(j, m) {
                        let o = oi * m + oj;
                        if !touched[o] {
                            touched[o] = true;
                            active.push(o);
                        }
                        let taps = &l0.conv.taps[((c * k + ti) * k + tj) * out..][..out];
                        for (a, &w) in acc[o * out..][..out].iter_mut().zip(taps) {
                            *a += v * w;
                        }
                    }
                }
            }
        }
        deviate(l0, &mut acc, &active);
        // Deeper layers: scatter each active input cell's deviation vector.
        for l in &self.layers[1..] {
            let (n, m, k, out, cin) = (l.n, l.m, l.conv.k, l.conv.out, l.conv.cin);
            let mut next = vec![0.0f32; m * m * out];
            let mut touched = vec![false; m * m];
            let mut next_active = Vec::new();
            for &cell in &active {
                let d = &acc[cell * cin..][..cin];
                let (i, j) = (cell / n, cell % n);
                for (oi, ti) in l.conv.reach(i, m) {
                    for (oj, tj) in l.conv.reach(j, m) {
                        let o = oi * m + oj;
                        if !touched[o] {
                            touched[o] = true;
                            next_active.push(o);
                        }
                        let a = &mut next[o * out..][..out];
                        for (c, &v) in d.iter().enumerate() {
                            if v == 0.0 {
                                continue;
                            }
                            let taps = &l.conv.taps[((c * k + ti) * k + tj) * out..][..out];
                            for (a, &w) in a.iter_mut().zip(taps) {
                                *a += v * w;
                            }
                        }
                    }
                }
            }
            deviate(l, &mut next, &next_active);
            acc = next;
            active = next_active;
        }
        // The last layer's output: background plus deviations, channels first.
        let l = self.layers.last().expect("at least one layer");
        let (m, out) = (l.m, l.conv.out);
        let mut y = vec![0.0f32; out * m * m];
        for cell in 0..m * m {
            for o in 0..out {
                y[o * m * m + cell] = l.background[cell * out + o] + acc[cell * out + o];
            }
        }
        y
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

    /// The whole stack against burn's convolutions + ReLUs, at the model's sizes.
    #[test]
    fn the_stack_equals_the_dense_convolutions() {
        let d = device();
        let mut rng = rand::rngs::StdRng::seed_from_u64(4);
        let (cin, n, b) = (10, 100, 2);
        let convs: Vec<_> = {
            let _guard = crate::model::network::SEEDED_INIT
                .lock()
                .unwrap_or_else(|e| e.into_inner());
            [(cin, 8), (8, 16), (16, 16), (16, 16)]
                .into_iter()
                .map(|(i, o)| {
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
                if rng.random::<f32>() < 0.01 {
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
        assert_eq!(stack.out_shape(), [16, 7, 7]);
        let got = stack.forward(&x, b);
        assert_eq!(got.len(), dense.len());
        for (i, (a, e)) in got.iter().zip(&dense).enumerate() {
            assert!((a - e).abs() < 1e-4, "cell {i}: {a} vs {e}");
        }
    }

    /// Against burn's dense convolution + ReLU on a sparse random input, odd and even sizes.
    #[test]
    fn equals_the_dense_convolution() {
        let d = device();
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        for (cin, out, n) in [(10, 8, 100), (3, 5, 9), (2, 4, 8)] {
            // burn's initialiser draws from its global generator, which seeded tests seed
            // under this lock: draw under it too, never between their seeding and drawing.
            let conv = {
                let _guard = crate::model::network::SEEDED_INIT
                    .lock()
                    .unwrap_or_else(|e| e.into_inner());
                let conv = Conv2dConfig::new([cin, out], [3, 3])
                    .with_stride([2, 2])
                    .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                    .init(&d);
                crate::model::network::materialise(&conv);
                conv
            };
            let b = 3;
            let x: Vec<f32> = (0..b * cin * n * n)
                .map(|_| {
                    if rng.random::<f32>() < 0.02 {
                        rng.random::<f32>() * 2.0 - 1.0
                    } else {
                        0.0
                    }
                })
                .collect();
            let dense = burn::tensor::activation::relu(conv.forward(Tensor::<4>::from_data(
                TensorData::new(x.clone(), [b, cin, n, n]),
                &d,
            )));
            let [_, _, m, _] = dense.dims();
            let dense = dense.into_data().try_to_vec::<f32>().unwrap();
            let sparse = SparseConv::new(&conv, 2, 1);
            assert_eq!(sparse.out_size(n), m);
            let got = sparse.forward_relu(&x, b, n);
            assert_eq!(got.len(), dense.len());
            for (i, (a, e)) in got.iter().zip(&dense).enumerate() {
                assert!((a - e).abs() < 1e-5, "{cin}x{n}: cell {i}: {a} vs {e}");
            }
        }
    }
}
