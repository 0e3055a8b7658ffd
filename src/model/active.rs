//! A branch's convolution stack over a batch's *active* cells, as burn tensor ops: the
//! training path, which autodiff differentiates.
//!
//! [`super::sparse`] computes the same stacks on the host for serving, as "background +
//! sparse deviation": with an all-zero input every layer's output is a fixed map (the biases
//! propagated, zero padding shaping the borders), and a raster's non-zero cells change only
//! the outputs they reach. Here the same decomposition is written in tensor ops so that the
//! weights get their gradients:
//!
//! - the background runs densely over *one* all-zero raster (`[1, C, m, m]` per layer, not
//!   `[B, C, m, m]`): layer 0's is its bias at every cell;
//! - layer 0 at its active output cells is one matrix product: each active cell's 3 × 3 ×
//!   C_in input patch, gathered on the host from the non-zero cells ([`ActivePlan::new`]),
//!   times the kernel as a `[k·k·C_in, C_out]` matrix; its weight gradient is then a product
//!   over those patches only, and no input gradient exists (the rasters are data);
//! - each deeper layer gathers, for its active cells, the deviations of the 3 × 3 cells below
//!   (`select` over the layer below's active rows, a zero row where a tap reads an inactive
//!   cell or the padding) and multiplies them by its kernel;
//! - a layer's output deviation is `ReLU(background + Δpre) − ReLU(background)`, so the last
//!   layer's dense output is the background plus the deviations scattered to their cells.
//!
//! The active cells of layer l + 1 are those that an active cell of layer l reaches — a
//! function of where the rasters are non-zero, not of the weights — so the host lays the
//! whole plan out before the tensors exist. Outside them every deviation is exactly zero, so
//! the result is the dense stack's, up to the order of float summation (tested against burn's
//! dense convolutions, values and gradients).
//!
//! Sizes: B vehicles, N_l active cells of layer l over the batch, C_l its channels, k the
//! kernel, m_l its grid.

use burn::nn::conv::Conv2d;
use burn::tensor::activation::relu;
use burn::tensor::{Device, IndexingUpdateOp, Int, Tensor, TensorData};

use super::config::ModelConfig;
use crate::features::SparseRasters;

/// The geometry of one layer of a stack: `n × n × cin` in, `m × m × out` out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LayerShape {
    pub n: usize,
    pub m: usize,
    pub cin: usize,
    pub out: usize,
    pub k: usize,
    pub stride: usize,
    pub pad: usize,
}

impl LayerShape {
    /// The output indices `[first, last]` that input index `i` reaches: output o reads
    /// inputs o·stride − pad + t for taps t in 0..k.
    fn span(&self, i: usize) -> std::ops::RangeInclusive<usize> {
        let first = (i + self.pad + 1)
            .saturating_sub(self.k)
            .div_ceil(self.stride);
        let last = ((i + self.pad) / self.stride).min(self.m - 1);
        first..=last
    }

    /// The input index that output `o` reads through tap `t`, if inside the grid.
    #[inline]
    fn source(&self, o: usize, t: usize) -> Option<usize> {
        (o * self.stride + t)
            .checked_sub(self.pad)
            .filter(|&i| i < self.n)
    }
}

/// The layer shapes of a branch's stack over `c.grid_cells` cells a side with `in_channels`
/// input planes, as [`super::network`] builds it (stride 2, padding k / 2).
pub fn stack_shapes(c: &ModelConfig, in_channels: usize) -> Vec<LayerShape> {
    let (k, stride) = (c.kernel_size, super::network::STRIDE);
    let (mut n, mut cin) = (c.grid_cells, in_channels);
    c.conv_channels
        .iter()
        .map(|&out| {
            let pad = k / 2;
            let m = (n + 2 * pad - k) / stride + 1;
            let shape = LayerShape {
                n,
                m,
                cin,
                out,
                k,
                stride,
                pad,
            };
            (n, cin) = (m, out);
            shape
        })
        .collect()
}

/// One layer's active output cells over the batch.
#[derive(Debug, Clone, Default, PartialEq)]
struct ActiveLayer {
    /// Each active row's cell in the layer's `m × m` output grid: `[N_l]`.
    cells: Vec<i64>,
    /// Its vehicle's first row: vehicle b's rows are `starts[b]..starts[b + 1]`.
    starts: Vec<usize>,
    /// Layers after the first: per row and tap (`k·k`, row-major over the kernel), the row of
    /// the layer below that it reads, or `N_{l−1}` (a zero row) where it reads an inactive
    /// cell or the padding: `[N_l · k·k]`.
    taps: Vec<i64>,
}

impl ActiveLayer {
    fn rows(&self) -> usize {
        self.cells.len()
    }
}

/// Where a batch's rasters are non-zero, laid out for [`forward`]: each layer's active cells
/// and how they read the layer below, and layer 0's input patches. Built on the host from a
/// [`SparseRasters`] of `[B, C_in, n, n]`, beside the compute (it does not need the weights).
#[derive(Debug, Clone, PartialEq)]
pub struct ActivePlan {
    vehicles: usize,
    shapes: Vec<LayerShape>,
    layers: Vec<ActiveLayer>,
    /// Layer 0's input patch of each active cell, `[N_0, k·k·C_in]`: tap (ti, tj), channel c
    /// at column `(ti·k + tj)·C_in + c`, zeros for the padding.
    patches: Vec<f32>,
}

/// Reusable per-vehicle marks over one layer's output grid.
struct Marks {
    /// The row of the cell in the current vehicle's layer, valid where `stamp` matches.
    row: Vec<usize>,
    stamp: Vec<u32>,
}

impl Marks {
    fn new(cells: usize) -> Self {
        Self {
            row: vec![0; cells],
            stamp: vec![0; cells],
        }
    }
}

impl ActivePlan {
    /// The plan of `x` (`[b, C_in, n, n]` as non-zero cells) through a stack of `shapes`.
    pub fn new(x: &SparseRasters, b: usize, shapes: &[LayerShape]) -> Self {
        let first = shapes.first().expect("a stack has a layer");
        let (cin, n) = (first.cin, first.n);
        assert_eq!(
            (x.planes(), x.plane_len()),
            (b * cin, n * n),
            "input [b, cin, n, n]"
        );
        let mut layers: Vec<ActiveLayer> = shapes
            .iter()
            .map(|_| ActiveLayer {
                starts: vec![0],
                ..ActiveLayer::default()
            })
            .collect();
        let mut patches = Vec::new();
        // Layer 0's input as a dense `[n·n, cin]` map, zero but at the current vehicle's
        // non-zero cells (and cleared there again after it).
        let mut input = vec![0f32; n * n * cin];
        let mut input_cells: Vec<usize> = Vec::new();
        let mut marks: Vec<Marks> = shapes.iter().map(|s| Marks::new(s.m * s.m)).collect();
        // The active cells of the layer below (for layer 0, the input's non-zero cells) and
        // of the layer in hand.
        let (mut below, mut reached): (Vec<usize>, Vec<usize>) = (Vec::new(), Vec::new());
        let row_len = first.k * first.k * cin;
        for v in 0..b {
            let stamp = v as u32 + 1;
            for c in 0..cin {
                let (cells, values) = x.plane(v * cin + c);
                for (&cell, &value) in cells.iter().zip(values) {
                    let cell = cell as usize;
                    if input[cell * cin..][..cin].iter().all(|&e| e == 0.0) {
                        input_cells.push(cell);
                    }
                    input[cell * cin + c] = value;
                }
            }
            below.clear();
            below.extend_from_slice(&input_cells);
            for (l, s) in shapes.iter().enumerate() {
                // This layer's active cells: those an active cell of the layer below reaches.
                reached.clear();
                let m = &mut marks[l];
                for &cell in &below {
                    let (i, j) = (cell / s.n, cell % s.n);
                    for oi in s.span(i) {
                        for oj in s.span(j) {
                            let o = oi * s.m + oj;
                            if m.stamp[o] != stamp {
                                m.stamp[o] = stamp;
                                reached.push(o);
                            }
                        }
                    }
                }
                reached.sort_unstable();
                let layer = &mut layers[l];
                for &o in &reached {
                    m.row[o] = layer.cells.len();
                    layer.cells.push(o as i64);
                }
                layer.starts.push(layer.cells.len());
                // How each of them reads the layer below: layer 0 its input patch, deeper
                // layers the rows of the layer below's active cells.
                if l == 0 {
                    for &o in &reached {
                        let at = patches.len();
                        patches.resize(at + row_len, 0.0);
                        let row = &mut patches[at..];
                        for ti in 0..s.k {
                            let Some(ii) = s.source(o / s.m, ti) else {
                                continue;
                            };
                            for tj in 0..s.k {
                                let Some(jj) = s.source(o % s.m, tj) else {
                                    continue;
                                };
                                let src = &input[(ii * s.n + jj) * cin..][..cin];
                                row[(ti * s.k + tj) * cin..][..cin].copy_from_slice(src);
                            }
                        }
                    }
                } else {
                    let prev = &marks[l - 1];
                    for &o in &reached {
                        for ti in 0..s.k {
                            for tj in 0..s.k {
                                let cell = s.source(o / s.m, ti).zip(s.source(o % s.m, tj));
                                let row = cell
                                    .map(|(ii, jj)| ii * s.n + jj)
                                    .filter(|&c| prev.stamp[c] == stamp)
                                    .map_or(-1, |c| prev.row[c] as i64);
                                layers[l].taps.push(row);
                            }
                        }
                    }
                }
                std::mem::swap(&mut below, &mut reached);
            }
            for &cell in &input_cells {
                input[cell * cin..][..cin].fill(0.0);
            }
            input_cells.clear();
        }
        // A tap that reads nothing reads the zero row appended after the layer below's rows.
        for l in 1..layers.len() {
            let zero = layers[l - 1].rows() as i64;
            for t in &mut layers[l].taps {
                if *t < 0 {
                    *t = zero;
                }
            }
        }
        Self {
            vehicles: b,
            shapes: shapes.to_vec(),
            layers,
            patches,
        }
    }
}

impl ActivePlan {
    /// Vehicles in the batch.
    pub fn vehicles(&self) -> usize {
        self.vehicles
    }

    /// Active cells per layer over the batch (`N_l`).
    pub fn active_cells(&self) -> Vec<usize> {
        self.layers.iter().map(ActiveLayer::rows).collect()
    }

    /// Cells per layer over the batch, active or not (`B · m_l²`).
    pub fn all_cells(&self) -> Vec<usize> {
        self.shapes
            .iter()
            .map(|s| self.vehicles * s.m * s.m)
            .collect()
    }
}

/// `[len]` indices on `device`.
fn indices(v: &[i64], device: &Device) -> Tensor<1, Int> {
    Tensor::from_data(TensorData::new(v.to_vec(), [v.len()]), device)
}

/// A convolution's bias `[out]` (zeros without one).
fn bias(conv: &Conv2d, out: usize, device: &Device) -> Tensor<1> {
    conv.bias
        .as_ref()
        .map_or_else(|| Tensor::zeros([out], device), |b| b.val())
}

/// The stack of `convs` (each with its ReLU) over the batch `plan` describes: the dense
/// output `[B, C_L, m_L, m_L]`, equal to running the convolutions over the densified
/// rasters.
pub fn forward(convs: &[Conv2d], plan: &ActivePlan, device: &Device) -> Tensor<4> {
    assert_eq!(convs.len(), plan.shapes.len(), "a plan of this stack");
    let b = plan.vehicles;
    // The background of each layer: its pre-activation channels last, `[m², C]`, and its
    // output `[1, C, m, m]`. Layer 0 reads zeros: its bias at every cell.
    let s0 = plan.shapes[0];
    let b0 = bias(&convs[0], s0.out, device);
    let mut bg_pre: Vec<Tensor<2>> = Vec::with_capacity(convs.len());
    bg_pre.push(
        b0.clone()
            .reshape([1, s0.out])
            .expand([(s0.m * s0.m) as i64, -1]),
    );
    let mut bg =
        Tensor::<4>::ones([1, 1, s0.m, s0.m], device) * relu(b0).reshape([1, s0.out, 1, 1]);
    for (conv, s) in convs.iter().zip(&plan.shapes).skip(1) {
        let pre = conv.forward(bg);
        bg_pre.push(pre.clone().reshape([s.out, s.m * s.m]).swap_dims(0, 1));
        bg = relu(pre);
    }
    let last = *plan.shapes.last().expect("a stack has a layer");
    let background = bg.expand([b as i64, -1, -1, -1]);
    if plan.layers[0].rows() == 0 {
        // No raster of the batch has a non-zero cell, so layer 0's kernel reads only zeros.
        // It stays in the graph with the zero gradient the dense stack gives it: an
        // optimiser treats a missing gradient otherwise (Adam would skip the step its
        // moments still take).
        let unused = convs[0].weight.val().sum().reshape([1, 1, 1, 1]) * 0.0;
        return background + unused;
    }
    // Each layer's deviation from the background at its active cells, `[N_l, C_l]`.
    let mut dev: Option<Tensor<2>> = None;
    for (l, ((conv, s), layer)) in convs.iter().zip(&plan.shapes).zip(&plan.layers).enumerate() {
        let rows = layer.rows();
        let taps = s.k * s.k;
        // [C_out, C_in, k, k] → [k, k, C_in, C_out] → [k·k·C_in, C_out], the patches' order.
        let kernel = conv
            .weight
            .val()
            .permute([2, 3, 1, 0])
            .reshape([taps * s.cin, s.out]);
        let delta = match dev.take() {
            None => {
                let patches = TensorData::new(plan.patches.clone(), [rows, taps * s.cin]);
                Tensor::<2>::from_data(patches, device).matmul(kernel)
            }
            Some(below) => {
                let below = Tensor::cat(vec![below, Tensor::zeros([1, s.cin], device)], 0);
                below
                    .select(0, indices(&layer.taps, device))
                    .reshape([rows, taps * s.cin])
                    .matmul(kernel)
            }
        };
        let background = bg_pre[l].clone().select(0, indices(&layer.cells, device));
        dev = Some(relu(background.clone() + delta) - relu(background));
    }
    // The last layer: the background everywhere, plus the deviations at their cells.
    let mm = last.m * last.m;
    let layer = plan.layers.last().expect("a stack has a layer");
    let mut at = Vec::with_capacity(layer.rows());
    for (v, rows) in layer.starts.windows(2).enumerate() {
        at.extend(
            layer.cells[rows[0]..rows[1]]
                .iter()
                .map(|&c| (v * mm) as i64 + c),
        );
    }
    let deviations = Tensor::<2>::zeros([b * mm, last.out], device)
        .select_assign(
            0,
            indices(&at, device),
            dev.expect("at least one layer"),
            IndexingUpdateOp::Add,
        )
        .reshape([b, last.m, last.m, last.out])
        .permute([0, 3, 1, 2]);
    background + deviations
}

#[cfg(all(test, feature = "train"))]
mod tests {
    use super::*;
    use burn::nn::PaddingConfig2d;
    use burn::nn::conv::Conv2dConfig;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    fn device() -> Device {
        Device::flex().autodiff()
    }

    /// The largest difference between `a` and `b` relative to the largest magnitude in `b`.
    fn relative(a: &[f32], b: &[f32]) -> f32 {
        assert_eq!(a.len(), b.len());
        let scale = b.iter().fold(0f32, |m, v| m.max(v.abs())).max(1e-12);
        a.iter().zip(b).fold(0f32, |m, (x, y)| m.max((x - y).abs())) / scale
    }

    fn values<const D: usize>(t: Tensor<D>) -> Vec<f32> {
        t.into_data().try_to_vec::<f32>().unwrap()
    }

    /// A stack of `out` channels per layer over `b` rasters of `cin × n × n`, about `density`
    /// of their cells non-zero: the active path's output and the gradients of a random
    /// linear function of it against burn's dense convolutions + ReLUs.
    fn check(seed: u64, cin: usize, n: usize, out: &[usize], b: usize, density: f32) {
        let d = device();
        let mut rng = StdRng::seed_from_u64(seed);
        let convs: Vec<Conv2d> = {
            let _guard = crate::model::network::SEEDED_INIT
                .lock()
                .unwrap_or_else(|e| e.into_inner());
            d.seed(seed);
            let mut c = cin;
            out.iter()
                .map(|&o| {
                    let conv = Conv2dConfig::new([c, o], [3, 3])
                        .with_stride([2, 2])
                        .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
                        .init(&d);
                    crate::model::network::materialise(&conv);
                    c = o;
                    conv
                })
                .collect()
        };
        // Biases of both signs, so that backgrounds are clipped by the ReLUs in places.
        let x: Vec<f32> = (0..b * cin * n * n)
            .map(|_| {
                if rng.random::<f32>() < density {
                    rng.random::<f32>() * 2.0 - 0.5
                } else {
                    0.0
                }
            })
            .collect();
        let config = ModelConfig::new()
            .with_grid_cells(n)
            .with_conv_channels(out.to_vec());
        let plan = ActivePlan::new(
            &SparseRasters::from_dense(&x, n * n),
            b,
            &stack_shapes(&config, cin),
        );
        let active = forward(&convs, &plan, &d);
        let mut dense = Tensor::<4>::from_data(TensorData::new(x, [b, cin, n, n]), &d);
        for c in &convs {
            dense = relu(c.forward(dense));
        }
        assert_eq!(active.dims(), dense.dims());
        let weights: Vec<f32> = (0..dense.shape().num_elements())
            .map(|_| rng.random::<f32>() - 0.5)
            .collect();
        let r = Tensor::<4>::from_data(TensorData::new(weights, dense.dims()), &d);
        let (ga, gd) = (
            (active.clone() * r.clone()).sum().backward(),
            (dense.clone() * r).sum().backward(),
        );
        let e = relative(&values(active.inner()), &values(dense.inner()));
        assert!(e <= 1e-5, "output: relative error {e}");
        for (l, conv) in convs.iter().enumerate() {
            let w = |g| values(conv.weight.val().grad(g).expect("a weight gradient"));
            let e = relative(&w(&ga), &w(&gd));
            assert!(e <= 1e-4, "layer {l}'s weight gradient: relative error {e}");
            let bias = conv.bias.as_ref().expect("biased").val();
            let e = relative(
                &values(bias.grad(&ga).expect("a bias gradient")),
                &values(bias.grad(&gd).expect("a bias gradient")),
            );
            assert!(e <= 1e-4, "layer {l}'s bias gradient: relative error {e}");
        }
    }

    /// The model's stack: 10 frames of 100 × 100, channels 8-16-16-16.
    #[test]
    fn values_and_gradients_equal_the_dense_stack() {
        check(1, 10, 100, &[8, 16, 16, 16], 3, 0.01);
    }

    /// Odd and even sizes, dense input, and a batch with nothing non-zero.
    #[test]
    fn equal_the_dense_stack_at_other_sizes() {
        check(2, 3, 9, &[5, 4], 3, 0.05);
        check(3, 2, 8, &[4, 3, 2], 2, 0.3);
        check(4, 2, 7, &[3, 3], 2, 1.0);
        check(5, 4, 17, &[5, 4], 3, 0.0);
    }

    #[test]
    fn the_plan_marks_what_each_cell_reaches() {
        // One non-zero cell in the middle of a 9 × 9 raster: it reaches the outputs of
        // layer 0's 5 × 5 grid whose 3 × 3 windows hold it.
        let mut x = vec![0.0; 81];
        x[4 * 9 + 4] = 1.0;
        let config = ModelConfig::new()
            .with_grid_cells(9)
            .with_conv_channels(vec![2, 2]);
        let plan = ActivePlan::new(
            &SparseRasters::from_dense(&x, 81),
            1,
            &stack_shapes(&config, 1),
        );
        // Cell 4 is read by outputs o with 2o − 1 ≤ 4 ≤ 2o + 1: o = 2 only, on each axis.
        assert_eq!(plan.layers[0].cells, vec![2 * 5 + 2]);
        // Layer 1 (3 × 3) reads layer 0's cell 2 from its outputs 1 (2·1 − 1 ≤ 2 ≤ 3).
        assert_eq!(plan.layers[1].cells, vec![4]);
        assert_eq!(plan.active_cells(), vec![1, 1]);
        assert_eq!(plan.all_cells(), vec![25, 9]);
        // Its centre tap reads row 0; every other tap the zero row (1).
        let mut taps = vec![1; 9];
        taps[4] = 0;
        assert_eq!(plan.layers[1].taps, taps);
        // Layer 0's patch holds the value at its centre tap.
        let mut patch = vec![0.0; 9];
        patch[4] = 1.0;
        assert_eq!(plan.patches, patch);
    }
}
