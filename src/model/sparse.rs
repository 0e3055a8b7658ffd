//! CNN2's and CNN3's convolutions computed from the rasters' non-zero cells.
//!
//! X̂2 and X3 are almost all zeros: a few entity footprints and light cells in each of T_h
//! frames of 100 × 100 cells. The dense 3×3 stride-2 first convolution spends T_h · 9
//! multiply-adds per output cell and channel (60 % of the branch's work with channels
//! 8-16-16-16); here each raster cell with a non-zero frame adds its frames × kernel taps to
//! the at most 2 × 2 output cells it reaches ([`SparseConv`]), and deeper layers do the same
//! from the cells whose values differ from what an empty raster gives ([`SparseStack`]).
//! Equal to the dense convolutions up to float summation order (tested).

use std::cell::RefCell;
use std::sync::Arc;

use burn::nn::conv::Conv2d;

use super::head::{Encoded, HostHead};
use super::simd::Simd;
use crate::features::SparseRasters;

/// A burn parameter's values on the host, row-major in its logical shape.
pub(super) fn host_values<const D: usize>(
    p: &burn::module::Param<burn::tensor::Tensor<D>>,
) -> Vec<f32> {
    p.val()
        .into_data()
        .try_to_vec::<f32>()
        .expect("the model computes in f32")
}

/// A layer's bias on the host, zeros for a layer without one.
pub(super) fn host_bias(
    b: &Option<burn::module::Param<burn::tensor::Tensor<1>>>,
    n: usize,
) -> Vec<f32> {
    b.as_ref().map_or_else(|| vec![0.0; n], host_values)
}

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
        let w = host_values(&conv.weight);
        // [out, cin, k, k] → [cin, k, k, out]
        let mut taps = vec![0.0; w.len()];
        for o in 0..out {
            for c in 0..cin {
                for t in 0..k * k {
                    taps[(c * k * k + t) * out + o] = w[(o * cin + c) * k * k + t];
                }
            }
        }
        let bias = host_bias(&conv.bias, out);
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
    #[inline(always)]
    fn reach(&self, i: usize, [first, last]: [u32; 2]) -> impl Iterator<Item = (usize, usize)> {
        let (pad, stride) = (self.pad, self.stride);
        (first as usize..=last as usize).map(move |o| (o, i + pad - o * stride))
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
    /// The last layer's background channels first (`[out, m, m]`), as [`Self::forward`]
    /// returns it: each vehicle's output starts as a copy and adds its few active cells.
    output_background: Vec<f32>,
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
            let spans = (0..size).map(|i| c.span(i, m)).collect();
            let mut layer = StackLayer {
                conv: c,
                n: size,
                m,
                spans,
                background_pre: Vec::new(),
                background: Vec::new(),
            };
            // The background: this layer over the one before's (zeros for the first), every
            // cell of it active, onto the bias.
            let input = LayerScratch::dense(
                match layers.last() {
                    Some(prev) => prev.background.clone(),
                    None => vec![0.0; size * size * layer.conv.cin],
                },
                size * size,
            );
            let mut pre = LayerScratch::new(m * m, layer.conv.out);
            pre.dev = std::iter::repeat_n(&layer.conv.bias, m * m)
                .flatten()
                .copied()
                .collect();
            scatter::<false>(&layer, &input, &mut pre);
            layer.background = pre.dev.iter().map(|v| v.max(0.0)).collect();
            layer.background_pre = pre.dev;
            layers.push(layer);
            size = m;
        }
        let last = layers.last()?;
        let (m, out) = (last.m, last.conv.out);
        let mut output_background = vec![0.0; out * m * m];
        for cell in 0..m * m {
            for o in 0..out {
                output_background[o * m * m + cell] = last.background[cell * out + o];
            }
        }
        Some(Self {
            layers,
            output_background,
        })
    }

    /// The last layer's output: `[channels, cells, cells]`.
    pub fn out_shape(&self) -> [usize; 3] {
        let l = self.layers.last().expect("at least one layer");
        [l.conv.out, l.m, l.m]
    }

    /// The stack with its ReLUs over `x`, `b` vehicles of `cin` planes of `n × n` cells each
    /// (`[b, cin, n, n]` as non-zero cells) → `[b, channels, cells, cells]` dense; compiled
    /// for the instruction set [`Simd::selected`] names.
    pub fn forward(&self, x: &SparseRasters, b: usize) -> Vec<f32> {
        self.forward_with(Simd::selected(), x, b)
    }

    /// [`Self::forward`] on the path `simd`, which this CPU must have.
    #[allow(unsafe_code)]
    pub fn forward_with(&self, simd: Simd, x: &SparseRasters, b: usize) -> Vec<f32> {
        assert!(simd.available(), "{} on a CPU without it", simd.name());
        match simd {
            // SAFETY: the CPU has the features (asserted above).
            #[cfg(target_arch = "x86_64")]
            Simd::Avx512 => unsafe { self.forward_avx512(x, b) },
            #[cfg(target_arch = "x86_64")]
            Simd::Avx2 => unsafe { self.forward_avx2(x, b) },
            _ => self.forward_body::<false>(x, b),
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn forward_avx2(&self, x: &SparseRasters, b: usize) -> Vec<f32> {
        self.forward_body::<true>(x, b)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
    fn forward_avx512(&self, x: &SparseRasters, b: usize) -> Vec<f32> {
        self.forward_body::<true>(x, b)
    }

    /// The loops, inlined into each path's function to be compiled for its instruction set;
    /// `FMA`: fused multiply-adds (only where the CPU has them: elsewhere `mul_add` is a
    /// library call).
    #[inline(always)]
    fn forward_body<const FMA: bool>(&self, x: &SparseRasters, b: usize) -> Vec<f32> {
        let first = &self.layers[0];
        assert_eq!(
            (x.planes(), x.plane_len()),
            (b * first.conv.cin, first.n * first.n),
            "input [b, cin, n, n]"
        );
        let per = self.output_background.len();
        // Every vehicle's output starts as the background; `forward_one` adds its deviations.
        let mut out = self.output_background.repeat(b);
        let mut scratch = Scratch::take(&self.layers);
        for (bi, y) in out.chunks_exact_mut(per).enumerate() {
            self.forward_one::<FMA>(x, bi * first.conv.cin, &mut scratch, y);
            scratch.reset();
        }
        scratch.give_back();
        out
    }

    /// One vehicle, its input planes `first_plane..first_plane + cin` of `x`, into `y`
    /// `[channels, cells, cells]`, which holds the background. Leaves its deviations in `s`
    /// (see [`Scratch::reset`]).
    #[inline(always)]
    fn forward_one<const FMA: bool>(
        &self,
        x: &SparseRasters,
        first_plane: usize,
        s: &mut Scratch,
        y: &mut [f32],
    ) {
        // Layer 1's deviation is the raster itself (its background is zero): its non-zero
        // cells, each with its `cin` planes' values, channels last as the deeper layers'.
        let cin = self.layers[0].conv.cin;
        for c in 0..cin {
            let (cells, values) = x.plane(first_plane + c);
            for (&cell, &v) in cells.iter().zip(values) {
                let cell = cell as usize;
                s.input.touch(cell);
                s.input.dev[cell * cin + c] = v;
            }
        }
        // Each layer: every output cell's deviation is the sum over the inputs it reads of
        // their deviations times the taps, and inputs that do not deviate add nothing, so the
        // active inputs scatter into the outputs they reach. (Gathering each active output's
        // whole 3 × 3 × cin patch into one matrix product instead multiplied those zeros
        // too, and packing the small matrices cost as much as the product.)
        for (li, l) in self.layers.iter().enumerate() {
            let (before, after) = s.layers.split_at_mut(li);
            let input = before.last().unwrap_or(&s.input);
            let here = &mut after[0];
            scatter::<FMA>(l, input, here);
            deviate(l, &mut here.dev, &here.active);
        }
        // The last layer's output, channels first: the background (copied in by `forward`),
        // plus the deviations of the few cells that have one. (A strided pass over every
        // cell instead cost ~7 % of the stack's time.)
        let l = self.layers.last().expect("at least one layer");
        let last = s.layers.last().expect("one scratch per layer");
        let (mm, out) = (l.m * l.m, l.conv.out);
        for &cell in &last.active {
            for (o, &d) in last.dev[cell * out..][..out].iter().enumerate() {
                y[o * mm + cell] += d;
            }
        }
    }
}

/// Adds layer `l`'s pre-activation deviations from `input`'s active cells (`[n, n, cin]`
/// channels last) into `here` (`[m, m, out]`), marking the output cells they reach active.
#[inline(always)]
fn scatter<const FMA: bool>(l: &StackLayer, input: &LayerScratch, here: &mut LayerScratch) {
    let (n, m, k, out, cin) = (l.n, l.m, l.conv.k, l.conv.out, l.conv.cin);
    for &cell in &input.active {
        let (i, j) = (cell / n, cell % n);
        let v = &input.dev[cell * cin..][..cin];
        for (oi, ti) in l.conv.reach(i, l.spans[i]) {
            for (oj, tj) in l.conv.reach(j, l.spans[j]) {
                let o = oi * m + oj;
                here.touch(o);
                let acc = &mut here.dev[o * out..][..out];
                // Channel c's taps for (ti, tj) start at ((c·k + ti)·k + tj)·out.
                let (base, step) = ((ti * k + tj) * out, k * k * out);
                match out {
                    8 => add_taps::<8, FMA>(acc, v, &l.conv.taps, base, step),
                    16 => add_taps::<16, FMA>(acc, v, &l.conv.taps, base, step),
                    _ => add_taps_any::<FMA>(acc, v, &l.conv.taps, base, step),
                }
            }
        }
    }
}

thread_local! {
    /// Scratch maps kept between calls, all zeros: allocating them per call (a first layer's
    /// 100 × 100 × 10 input is 400 kB) cost fresh pages, zeroed by the kernel, every request.
    static SCRATCH: RefCell<Vec<Scratch>> = const { RefCell::new(Vec::new()) };
}

/// Per-layer deviation maps, reused vehicle after vehicle: zero everywhere but at the active
/// cells of the vehicle in hand, and zeroed there again afterwards ([`Scratch::reset`]) rather
/// than allocated and cleared whole (a 50 × 50 × 8 first layer is 80 kB per vehicle).
struct Scratch {
    /// Layer 1's input, `[n, n, cin]` channels last.
    input: LayerScratch,
    layers: Vec<LayerScratch>,
}

struct LayerScratch {
    /// `[cells, channels]` channels last.
    dev: Vec<f32>,
    touched: Vec<bool>,
    active: Vec<usize>,
}

impl LayerScratch {
    fn new(cells: usize, channels: usize) -> Self {
        Self {
            dev: vec![0.0; cells * channels],
            touched: vec![false; cells],
            active: Vec::new(),
        }
    }

    /// `dev` (`[cells, channels]`) with every cell active.
    fn dense(dev: Vec<f32>, cells: usize) -> Self {
        Self {
            dev,
            touched: vec![true; cells],
            active: (0..cells).collect(),
        }
    }

    /// Back to all zeros, touching only the active cells.
    fn reset(&mut self) {
        let channels = self.dev.len() / self.touched.len();
        for &o in &self.active {
            self.dev[o * channels..][..channels].fill(0.0);
            self.touched[o] = false;
        }
        self.active.clear();
    }

    /// Marks output cell `o` active (once).
    #[inline(always)]
    fn touch(&mut self, o: usize) {
        if !self.touched[o] {
            self.touched[o] = true;
            self.active.push(o);
        }
    }
}

impl Scratch {
    /// This thread's kept scratch for `layers`, or a new one.
    fn take(layers: &[StackLayer]) -> Self {
        SCRATCH
            .with_borrow_mut(|kept| {
                let at = kept.iter().position(|s| s.fits(layers))?;
                Some(kept.swap_remove(at))
            })
            .unwrap_or_else(|| Self::new(layers))
    }

    /// Keeps this (reset) scratch for the thread's next call; a few shapes at most.
    fn give_back(self) {
        SCRATCH.with_borrow_mut(|kept| {
            if kept.len() < 4 {
                kept.push(self);
            }
        });
    }

    fn fits(&self, layers: &[StackLayer]) -> bool {
        let first = &layers[0];
        self.input.dev.len() == first.n * first.n * first.conv.cin
            && self.layers.len() == layers.len()
            && self
                .layers
                .iter()
                .zip(layers)
                .all(|(s, l)| s.dev.len() == l.m * l.m * l.conv.out && s.touched.len() == l.m * l.m)
    }

    fn new(layers: &[StackLayer]) -> Self {
        let first = &layers[0];
        Self {
            input: LayerScratch::new(first.n * first.n, first.conv.cin),
            layers: layers
                .iter()
                .map(|l| LayerScratch::new(l.m * l.m, l.conv.out))
                .collect(),
        }
    }

    /// Back to all zeros, touching only the cells the last vehicle made active.
    fn reset(&mut self) {
        self.input.reset();
        for l in &mut self.layers {
            l.reset();
        }
    }
}

/// `acc[..OUT] += Σ_c v[c] · taps[base + c·step..][..OUT]`: one input cell's deviations
/// through one tap position into one output cell. With the width known the accumulator stays
/// in registers over the channels instead of being loaded and stored once per channel.
#[inline(always)]
fn add_taps<const OUT: usize, const FMA: bool>(
    acc: &mut [f32],
    v: &[f32],
    taps: &[f32],
    base: usize,
    step: usize,
) {
    let acc: &mut [f32; OUT] = (&mut acc[..OUT]).try_into().expect("OUT channels");
    let mut a = *acc;
    for (c, &vc) in v.iter().enumerate() {
        let t: &[f32; OUT] = taps[base + c * step..][..OUT].try_into().expect("OUT taps");
        for (a, &w) in a.iter_mut().zip(t) {
            *a = multiply_add::<FMA>(vc, w, *a);
        }
    }
    *acc = a;
}

/// [`add_taps`] for any width.
#[inline(always)]
fn add_taps_any<const FMA: bool>(
    acc: &mut [f32],
    v: &[f32],
    taps: &[f32],
    base: usize,
    step: usize,
) {
    let out = acc.len();
    for (c, &vc) in v.iter().enumerate() {
        for (a, &w) in acc.iter_mut().zip(&taps[base + c * step..][..out]) {
            *a = multiply_add::<FMA>(vc, w, *a);
        }
    }
}

/// `a · b + c`, fused (one rounding) with `FMA`.
#[inline(always)]
fn multiply_add<const FMA: bool>(a: f32, b: f32, c: f32) -> f32 {
    if FMA { a.mul_add(b, c) } else { a * b + c }
}

/// Turns a layer's accumulated input deviations at the active cells into its output's
/// deviation from the background: ReLU(background_pre + acc) − ReLU(background_pre).
#[inline(always)]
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

/// The per-vehicle branches on the host, taken from a model once: the two dynamic convolution
/// stacks, CNN1's for a model of egocentric input (whose X1 is per vehicle), and the layers
/// after them ([`HostHead`]).
#[derive(Debug, Clone)]
pub struct SparseBranches {
    pub cnn1: Option<SparseStack>,
    pub cnn2: SparseStack,
    pub cnn3: SparseStack,
    /// The layers after the convolutions.
    pub head: Arc<HostHead>,
}

impl SparseBranches {
    /// CNN2 over X̂2 and CNN3 over X3 for `b` vehicles (`[b, T, n, n]` as non-zero cells),
    /// and CNN1 over their X1 windows (`[b, 1, n, n]`) where the model takes them.
    pub fn convolve(
        &self,
        x1: Option<&SparseRasters>,
        x2: &SparseRasters,
        x3: &SparseRasters,
        b: usize,
    ) -> Convolved {
        let cnn1 = match (&self.cnn1, x1) {
            (Some(stack), Some(x1)) => Some((stack.forward(x1, b), stack.out_shape())),
            (None, None) => None,
            _ => panic!("X1 windows are given exactly for a model of egocentric input"),
        };
        Convolved {
            vehicles: b,
            cnn1,
            cnn2: self.cnn2.forward(x2, b),
            cnn2_shape: self.cnn2.out_shape(),
            cnn3: self.cnn3.forward(x3, b),
            cnn3_shape: self.cnn3.out_shape(),
        }
    }
}

impl SparseBranches {
    /// The per-vehicle part of the forward pass for `b` vehicles: [`Self::convolve`], the map
    /// branches' FC layers over its outputs, and X4's branch over `x4` `[b, T, F]`
    /// (normalised) where the head decodes in one pass.
    pub fn encode(
        &self,
        x1: Option<&SparseRasters>,
        x2: &SparseRasters,
        x3: &SparseRasters,
        x4: &[f32],
        b: usize,
    ) -> Encoded {
        self.head.encode(&self.convolve(x1, x2, x3, b), x4)
    }
}

/// CNN2's and CNN3's outputs (after their ReLUs) for a batch's vehicles, computed on the host
/// ahead of the forward pass: `[B, C, m, m]` each, channels first, as the branches' FC layers
/// read them. Batches of one model concatenate.
#[derive(Debug, Clone, PartialEq)]
pub struct Convolved {
    pub vehicles: usize,
    /// Egocentric input: CNN1's output and its `[C, m, m]` per vehicle.
    pub cnn1: Option<(Vec<f32>, [usize; 3])>,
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
        match (&mut self.cnn1, other.cnn1) {
            (Some((a, _)), Some((b, _))) => a.extend(b),
            (None, None) => {}
            _ => panic!("outputs of one model's convolutions"),
        }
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
        let mut draw = || -> Vec<f32> {
            (0..b * cin * n * n)
                .map(|_| {
                    if rng.random::<f32>() < density {
                        rng.random::<f32>()
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        let (x, before) = (draw(), draw());
        let mut t = Tensor::<4>::from_data(TensorData::new(x.clone(), [b, cin, n, n]), &d);
        for c in &convs {
            t = burn::tensor::activation::relu(c.forward(t));
        }
        let dense = t.into_data().try_to_vec::<f32>().unwrap();
        let stack = SparseStack::new(&convs, 2, n).unwrap();
        // A call before, on other input: the thread's kept scratch must come back all zeros.
        stack.forward(&SparseRasters::from_dense(&before, n * n), b);
        let sparse = SparseRasters::from_dense(&x, n * n);
        let got = stack.forward_with(Simd::Portable, &sparse, b);
        assert_eq!(got.len(), dense.len());
        for (i, (a, e)) in got.iter().zip(&dense).enumerate() {
            assert!((a - e).abs() < 1e-4, "{cin}x{n}: cell {i}: {a} vs {e}");
        }
        // Every path this CPU has gives the portable path's numbers, to rounding (fused
        // multiply-adds round once where the portable path rounds twice).
        for simd in Simd::all_available() {
            let other = stack.forward_with(simd, &sparse, b);
            let worst = got
                .iter()
                .zip(&other)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f32::max);
            assert!(worst <= 1e-5, "{}: {worst}", simd.name());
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
