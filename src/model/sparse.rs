//! The first convolution of CNN2 and CNN3 computed from the rasters' non-zero cells.
//!
//! X̂2 and X3 are almost all zeros: a few entity footprints and light cells in each of T_h
//! frames of 100 × 100 cells. The dense 3×3 stride-2 convolution spends T_h · 9 multiply-adds
//! per output cell and channel (60 % of the branch's work with channels 8-16-16-16); here each
//! non-zero input cell adds its kernel taps to the at most 2 × 2 output cells it reaches. The
//! result equals the dense convolution up to float summation order (tested).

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
        // Output index o reaches input o·stride − pad + t for taps t in 0..k: for input i,
        // the (o, t) pairs with t = i + pad − o·stride in 0..k.
        let reach = |i: usize| {
            let first = (i + self.pad + 1).saturating_sub(k).div_ceil(self.stride);
            let last = ((i + self.pad) / self.stride).min(m - 1);
            (first..=last).map(move |o| (o, i + self.pad - o * self.stride))
        };
        for bi in 0..b {
            for c in 0..self.cin {
                let plane = &x[(bi * self.cin + c) * n * n..][..n * n];
                for (cell, &v) in plane.iter().enumerate() {
                    if v == 0.0 {
                        continue;
                    }
                    let (i, j) = (cell / n, cell % n);
                    for (oi, ti) in reach(i) {
                        for (oj, tj) in reach(j) {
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

/// The sparse first layers of the two dynamic branches, taken from a model once.
#[derive(Debug, Clone)]
pub struct SparseFirstLayers {
    pub cnn2: SparseConv,
    pub cnn3: SparseConv,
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
                Conv2dConfig::new([cin, out], [3, 3])
                    .with_stride([2, 2])
                    .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                    .init(&d)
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
