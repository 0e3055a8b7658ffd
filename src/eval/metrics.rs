//! The paper's Table I (RMSE of yaw and speed per horizon, mean ± std over samples) and the
//! field's displacement metrics on positions integrated from speed and yaw.

use serde::{Deserialize, Serialize};

use crate::scene::wrap_angle;

/// Distance (m) beyond which a final displacement counts as a miss.
pub const MISS_THRESHOLD_M: f64 = 2.0;

/// The KDE log-density of a recorded position is clipped below at this (Trajectron++'s bound),
/// so one far-off window cannot dominate the mean.
pub const KDE_LOG_PDF_FLOOR: f64 = -20.0;
/// Variance (m²) added to each axis of the KDE's kernel: K samples that coincide (a stopped
/// vehicle) give a singular covariance, which Trajectron++ skips; here they give a 10 cm
/// kernel.
pub const KDE_MIN_VAR_M2: f64 = 0.01;

/// Log-density at `at` of a Gaussian kernel density estimate over `points` with Scott's
/// bandwidth and the points' full covariance (as scipy's `gaussian_kde`), floored at
/// [`KDE_LOG_PDF_FLOOR`].
pub fn kde_log_pdf(points: &[(f64, f64)], at: (f64, f64)) -> f64 {
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p.0 / n, y + p.1 / n));
    let dof = (n - 1.0).max(1.0);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p.0 - mx, p.1 - my);
        sxx += dx * dx / dof;
        syy += dy * dy / dof;
        sxy += dx * dy / dof;
    }
    // Scott's factor in two dimensions: n^(−1/(d+4)).
    let f2 = n.powf(-1.0 / 3.0);
    let (a, b, c) = (
        sxx * f2 + KDE_MIN_VAR_M2,
        syy * f2 + KDE_MIN_VAR_M2,
        sxy * f2,
    );
    let det = a * b - c * c;
    let (ia, ib, ic) = (b / det, a / det, -c / det);
    let log_norm = -(2.0 * std::f64::consts::PI * det.sqrt()).ln() - n.ln();
    let q: Vec<f64> = points
        .iter()
        .map(|p| {
            let (dx, dy) = (at.0 - p.0, at.1 - p.1);
            -0.5 * (ia * dx * dx + 2.0 * ic * dx * dy + ib * dy * dy)
        })
        .collect();
    let top = q.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let sum: f64 = q.iter().map(|v| (v - top).exp()).sum();
    (log_norm + top + sum.ln()).max(KDE_LOG_PDF_FLOOR)
}

/// One vehicle's true future: T_p frames of speed (m/s), yaw (rad) and position (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Truth {
    pub speed: Vec<f64>,
    pub yaw: Vec<f64>,
    pub xy: Vec<(f64, f64)>,
}

/// One sampled future of the same vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    pub speed: Vec<f64>,
    pub yaw: Vec<f64>,
    pub xy: Vec<(f64, f64)>,
}

/// Mean and standard deviation over the samples (std `None` for a single one).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanStd {
    pub mean: f64,
    pub std: Option<f64>,
}

impl MeanStd {
    /// Population standard deviation over `values` (the spread of the K samples' scores).
    pub fn of(values: &[f64]) -> Self {
        let n = values.len().max(1) as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = (values.len() > 1)
            .then(|| (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt());
        Self { mean, std }
    }
}

/// The scores of one method on one set of windows.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Scores {
    pub windows: usize,
    pub samples: usize,
    /// Per horizon step: RMSE of yaw (degrees, wrapped difference), each sample index scored
    /// over all windows, then mean ± std over the sample indices.
    pub yaw_rmse_deg: Vec<MeanStd>,
    /// Per horizon step: RMSE of speed (m/s), likewise.
    pub speed_rmse: Vec<MeanStd>,
    /// Mean over windows of the best sample's average displacement (m).
    pub min_ade: f64,
    /// Mean over windows of the best sample's final displacement (m).
    pub min_fde: f64,
    /// Share of windows whose best final displacement exceeds [`MISS_THRESHOLD_M`].
    pub miss_rate: f64,
    /// ADE and FDE of the mean of the samples' positions.
    pub mean_ade: f64,
    pub mean_fde: f64,
    /// Per horizon step: RMSE of the K samples' mean (circular for yaw), and the samples'
    /// spread (RMS over windows of their standard deviation). For speed, the mean over
    /// samples of each sample's MSE is exactly mean² + spread²: what sampling adds to the
    /// paper's per-sample RMSE.
    #[serde(default)]
    pub mean_yaw_rmse_deg: Vec<f64>,
    #[serde(default)]
    pub mean_speed_rmse: Vec<f64>,
    #[serde(default)]
    pub spread_yaw_deg: Vec<f64>,
    #[serde(default)]
    pub spread_speed: Vec<f64>,
    /// Trajectron++'s KDE negative log-likelihood of the recorded positions under the K
    /// samples, averaged over the horizon's steps and the windows; `None` for one sample.
    #[serde(default)]
    pub kde_nll: Option<f64>,
    /// Per horizon step: minFDE as if the horizon ended there (the best sample at that step,
    /// mean over windows), and the displacement of the samples' mean position there (m).
    #[serde(default)]
    pub min_fde_at: Vec<f64>,
    #[serde(default)]
    pub mean_fde_at: Vec<f64>,
    /// minADE / minFDE / miss rate over the first [`FIELD_K`] samples (the field's K = 6);
    /// `None` for a method with fewer samples.
    #[serde(default)]
    pub min_ade_6: Option<f64>,
    #[serde(default)]
    pub min_fde_6: Option<f64>,
    #[serde(default)]
    pub miss_rate_6: Option<f64>,
    /// Calibration at the horizon: the share of windows whose recorded final position lies
    /// inside the samples' 50 % and 90 % highest-density regions (of their KDE, the region's
    /// level set by the samples' own densities); `None` for one sample.
    #[serde(default)]
    pub inside_50: Option<f64>,
    #[serde(default)]
    pub inside_90: Option<f64>,
}

/// The field's K for minADE / minFDE (Argoverse, nuScenes).
pub const FIELD_K: usize = 6;

/// Whether `at` lies inside the region of highest KDE density of `points` holding a share
/// `p` of the probability: its density under the KDE at least that of the `⌈p·(n+1)⌉`-th
/// densest point, each point's density taken under the KDE of the others (leave one out, so
/// the truth and the samples are ranked alike: were the truth one more draw of the same
/// distribution, it would be inside with probability ≈ p).
pub fn inside_hdr(points: &[(f64, f64)], at: (f64, f64), p: f64) -> bool {
    let n = points.len();
    if n < 3 {
        return false;
    }
    let mut own: Vec<f64> = (0..n)
        .map(|i| {
            let others: Vec<(f64, f64)> = (0..n).filter(|&j| j != i).map(|j| points[j]).collect();
            kde_log_pdf(&others, points[i])
        })
        .collect();
    own.sort_by(|a, b| b.total_cmp(a));
    let k = ((p * (n + 1) as f64).ceil() as usize).clamp(1, n);
    kde_log_pdf(points, at) >= own[k - 1]
}

/// Accumulates windows; every window must come with the same number of samples.
#[derive(Debug, Clone)]
pub struct Accumulator {
    samples: usize,
    steps: usize,
    /// `[sample][step]` sums of squared errors.
    sq_yaw: Vec<Vec<f64>>,
    sq_speed: Vec<Vec<f64>>,
    windows: usize,
    min_ade: f64,
    min_fde: f64,
    misses: usize,
    mean_ade: f64,
    mean_fde: f64,
    /// `[step]` sums over windows: squared error of the samples' mean, their variance.
    sq_mean_yaw: Vec<f64>,
    sq_mean_speed: Vec<f64>,
    var_yaw: Vec<f64>,
    var_speed: Vec<f64>,
    /// Sum over windows of the mean over steps of −log p̂(truth).
    kde_nll: f64,
    /// `[step]` sums over windows: the best sample's displacement, the mean position's.
    min_de: Vec<f64>,
    mean_de: Vec<f64>,
    /// Sums over windows over the first [`FIELD_K`] samples: best ADE, best FDE, misses.
    min_ade_6: f64,
    min_fde_6: f64,
    misses_6: usize,
    /// Windows whose final position lies inside the 50 % / 90 % regions.
    inside_50: usize,
    inside_90: usize,
}

fn dist(a: (f64, f64), b: (f64, f64)) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

impl Accumulator {
    pub fn new(samples: usize, steps: usize) -> Self {
        Self {
            samples,
            steps,
            sq_yaw: vec![vec![0.0; steps]; samples],
            sq_speed: vec![vec![0.0; steps]; samples],
            windows: 0,
            min_ade: 0.0,
            min_fde: 0.0,
            misses: 0,
            mean_ade: 0.0,
            mean_fde: 0.0,
            sq_mean_yaw: vec![0.0; steps],
            sq_mean_speed: vec![0.0; steps],
            var_yaw: vec![0.0; steps],
            var_speed: vec![0.0; steps],
            kde_nll: 0.0,
            min_de: vec![0.0; steps],
            mean_de: vec![0.0; steps],
            min_ade_6: 0.0,
            min_fde_6: 0.0,
            misses_6: 0,
            inside_50: 0,
            inside_90: 0,
        }
    }

    pub fn add(&mut self, truth: &Truth, samples: &[Sampled]) {
        assert_eq!(samples.len(), self.samples, "samples per window");
        let t = self.steps;
        let (mut best_ade, mut best_fde) = (f64::INFINITY, f64::INFINITY);
        for (k, s) in samples.iter().enumerate() {
            for i in 0..t {
                let dy = wrap_angle(s.yaw[i] - truth.yaw[i]).to_degrees();
                self.sq_yaw[k][i] += dy * dy;
                self.sq_speed[k][i] += (s.speed[i] - truth.speed[i]).powi(2);
            }
            let ade = (0..t).map(|i| dist(s.xy[i], truth.xy[i])).sum::<f64>() / t as f64;
            best_ade = best_ade.min(ade);
            best_fde = best_fde.min(dist(s.xy[t - 1], truth.xy[t - 1]));
            if k + 1 == FIELD_K {
                self.min_ade_6 += best_ade;
                self.min_fde_6 += best_fde;
                self.misses_6 += usize::from(best_fde > MISS_THRESHOLD_M);
            }
        }
        if samples.len() > 1 {
            let last: Vec<(f64, f64)> = samples.iter().map(|s| s.xy[t - 1]).collect();
            self.inside_50 += usize::from(inside_hdr(&last, truth.xy[t - 1], 0.5));
            self.inside_90 += usize::from(inside_hdr(&last, truth.xy[t - 1], 0.9));
        }
        let n = samples.len() as f64;
        for i in 0..t {
            let speed = samples.iter().map(|s| s.speed[i]).sum::<f64>() / n;
            let (sin, cos) = samples.iter().fold((0.0, 0.0), |(a, b), s| {
                (a + s.yaw[i].sin(), b + s.yaw[i].cos())
            });
            let yaw = sin.atan2(cos);
            self.sq_mean_speed[i] += (speed - truth.speed[i]).powi(2);
            self.sq_mean_yaw[i] += wrap_angle(yaw - truth.yaw[i]).to_degrees().powi(2);
            self.var_speed[i] += samples
                .iter()
                .map(|s| (s.speed[i] - speed).powi(2))
                .sum::<f64>()
                / n;
            self.var_yaw[i] += samples
                .iter()
                .map(|s| wrap_angle(s.yaw[i] - yaw).to_degrees().powi(2))
                .sum::<f64>()
                / n;
        }
        let mean: Vec<(f64, f64)> = (0..t)
            .map(|i| {
                let (x, y) = samples
                    .iter()
                    .fold((0.0, 0.0), |(x, y), s| (x + s.xy[i].0, y + s.xy[i].1));
                (x / n, y / n)
            })
            .collect();
        if samples.len() > 1 {
            let nll: f64 = (0..t)
                .map(|i| {
                    let pts: Vec<(f64, f64)> = samples.iter().map(|s| s.xy[i]).collect();
                    -kde_log_pdf(&pts, truth.xy[i])
                })
                .sum();
            self.kde_nll += nll / t as f64;
        }
        for (i, m) in mean.iter().enumerate() {
            self.min_de[i] += samples
                .iter()
                .map(|s| dist(s.xy[i], truth.xy[i]))
                .fold(f64::INFINITY, f64::min);
            self.mean_de[i] += dist(*m, truth.xy[i]);
        }
        self.mean_ade += (0..t).map(|i| dist(mean[i], truth.xy[i])).sum::<f64>() / t as f64;
        self.mean_fde += dist(mean[t - 1], truth.xy[t - 1]);
        self.min_ade += best_ade;
        self.min_fde += best_fde;
        self.misses += usize::from(best_fde > MISS_THRESHOLD_M);
        self.windows += 1;
    }

    /// Merges another accumulator of the same shape (parallel evaluation).
    pub fn merge(&mut self, o: &Accumulator) {
        for k in 0..self.samples {
            for i in 0..self.steps {
                self.sq_yaw[k][i] += o.sq_yaw[k][i];
                self.sq_speed[k][i] += o.sq_speed[k][i];
            }
        }
        self.windows += o.windows;
        self.min_ade += o.min_ade;
        self.min_fde += o.min_fde;
        self.misses += o.misses;
        self.mean_ade += o.mean_ade;
        self.mean_fde += o.mean_fde;
        self.kde_nll += o.kde_nll;
        self.min_ade_6 += o.min_ade_6;
        self.min_fde_6 += o.min_fde_6;
        self.misses_6 += o.misses_6;
        self.inside_50 += o.inside_50;
        self.inside_90 += o.inside_90;
        for i in 0..self.steps {
            self.sq_mean_yaw[i] += o.sq_mean_yaw[i];
            self.sq_mean_speed[i] += o.sq_mean_speed[i];
            self.var_yaw[i] += o.var_yaw[i];
            self.var_speed[i] += o.var_speed[i];
            self.min_de[i] += o.min_de[i];
            self.mean_de[i] += o.mean_de[i];
        }
    }

    pub fn scores(&self) -> Scores {
        let n = self.windows.max(1) as f64;
        let root = |v: &Vec<f64>| v.iter().map(|x| (x / n).sqrt()).collect::<Vec<f64>>();
        let per_step = |sq: &Vec<Vec<f64>>| -> Vec<MeanStd> {
            (0..self.steps)
                .map(|i| {
                    let rmse: Vec<f64> = sq.iter().map(|s| (s[i] / n).sqrt()).collect();
                    MeanStd::of(&rmse)
                })
                .collect()
        };
        Scores {
            windows: self.windows,
            samples: self.samples,
            yaw_rmse_deg: per_step(&self.sq_yaw),
            speed_rmse: per_step(&self.sq_speed),
            min_ade: self.min_ade / n,
            min_fde: self.min_fde / n,
            miss_rate: self.misses as f64 / n,
            mean_ade: self.mean_ade / n,
            mean_fde: self.mean_fde / n,
            mean_yaw_rmse_deg: root(&self.sq_mean_yaw),
            mean_speed_rmse: root(&self.sq_mean_speed),
            spread_yaw_deg: root(&self.var_yaw),
            spread_speed: root(&self.var_speed),
            kde_nll: (self.samples > 1).then(|| self.kde_nll / n),
            min_fde_at: self.min_de.iter().map(|x| x / n).collect(),
            mean_fde_at: self.mean_de.iter().map(|x| x / n).collect(),
            min_ade_6: (self.samples >= FIELD_K).then(|| self.min_ade_6 / n),
            min_fde_6: (self.samples >= FIELD_K).then(|| self.min_fde_6 / n),
            miss_rate_6: (self.samples >= FIELD_K).then(|| self.misses_6 as f64 / n),
            inside_50: (self.samples > 1).then(|| self.inside_50 as f64 / n),
            inside_90: (self.samples > 1).then(|| self.inside_90 as f64 / n),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Truths drawn from the samples' own distribution fall inside the 50 % and 90 % regions
    /// about half and nine tenths of the time; a far-off truth is outside both.
    #[test]
    fn the_density_regions_hold_their_share_of_the_truths() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, StandardNormal};
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let mut draw = || -> (f64, f64) {
            let (a, b): (f64, f64) = (
                StandardNormal.sample(&mut rng),
                StandardNormal.sample(&mut rng),
            );
            (3.0 * a, b)
        };
        let (mut in50, mut in90, n) = (0, 0, 3000);
        for _ in 0..n {
            let pts: Vec<(f64, f64)> = (0..20).map(|_| draw()).collect();
            let truth = draw();
            in50 += usize::from(inside_hdr(&pts, truth, 0.5));
            in90 += usize::from(inside_hdr(&pts, truth, 0.9));
        }
        let (a, b) = (in50 as f64 / n as f64, in90 as f64 / n as f64);
        assert!((a - 0.5).abs() < 0.06, "50 %: {a}");
        assert!((b - 0.9).abs() < 0.04, "90 %: {b}");
        let pts: Vec<(f64, f64)> = (0..20).map(|_| draw()).collect();
        assert!(!inside_hdr(&pts, (40.0, 0.0), 0.9));
    }

    #[test]
    fn kde_log_density_is_a_density_and_is_floored() {
        // Samples on a ring of radius 1: the density integrates to 1 over the plane (a 0.05 m
        // grid over ±6 m) and is higher at the samples than far from them.
        let pts: Vec<(f64, f64)> = (0..20)
            .map(|k| {
                let a = k as f64 * 0.314;
                (a.cos(), a.sin())
            })
            .collect();
        let h = 0.05;
        let mut mass = 0.0;
        for i in -120..=120 {
            for j in -120..=120 {
                mass += kde_log_pdf(&pts, (i as f64 * h, j as f64 * h)).exp() * h * h;
            }
        }
        assert!((mass - 1.0).abs() < 1e-3, "{mass}");
        assert!(kde_log_pdf(&pts, (1.0, 0.0)) > kde_log_pdf(&pts, (3.0, 0.0)));
        assert_eq!(kde_log_pdf(&pts, (100.0, 0.0)), KDE_LOG_PDF_FLOOR);
        // Coincident samples: a 10 cm kernel, not a singular one.
        let same = vec![(2.0, 3.0); 5];
        let at = kde_log_pdf(&same, (2.0, 3.0));
        assert!((at + (2.0 * PI * KDE_MIN_VAR_M2).ln()).abs() < 1e-9, "{at}");
    }

    /// Per-sample MSE = (error of the mean)² + spread², on a hand-computed case: truth 10 m/s,
    /// samples 9 and 13 → per-sample squared errors 1 and 9 (mean 5), mean 11 (error² 1),
    /// spread² 4.
    #[test]
    fn per_sample_error_splits_into_the_mean_and_the_spread() {
        let truth = Truth {
            speed: vec![10.0],
            yaw: vec![PI - 0.01],
            xy: vec![(0.0, 0.0)],
        };
        let mut acc = Accumulator::new(2, 1);
        acc.add(
            &truth,
            &[one(9.0, PI - 0.02, 0.0), one(13.0, -PI + 0.02, 0.0)],
        );
        let s = acc.scores();
        assert!((s.mean_speed_rmse[0] - 1.0).abs() < 1e-12);
        assert!((s.spread_speed[0] - 2.0).abs() < 1e-12);
        // Table I's cell is the mean of the per-sample RMSEs, (1 + 3) / 2; the identity holds
        // for the per-sample MSEs, (1 + 9) / 2 = 1² + 2².
        assert_eq!(s.speed_rmse[0].mean, 2.0);
        assert!((s.mean_speed_rmse[0].powi(2) + s.spread_speed[0].powi(2) - 5.0).abs() < 1e-12);
        // Yaw across the ±180° seam: the samples straddle it 0.04 rad apart, their circular
        // mean is π (0.01 rad = 0.573° from the truth), each is 0.02 rad (1.146°) from it.
        assert!((s.mean_yaw_rmse_deg[0] - 0.01f64.to_degrees()).abs() < 1e-9);
        assert!((s.spread_yaw_deg[0] - 0.02f64.to_degrees()).abs() < 1e-9);
    }

    fn one(speed: f64, yaw: f64, x: f64) -> Sampled {
        Sampled {
            speed: vec![speed],
            yaw: vec![yaw],
            xy: vec![(x, 0.0)],
        }
    }

    #[test]
    fn rmse_per_sample_then_mean_and_std() {
        let mut acc = Accumulator::new(2, 1);
        let truth = |s| Truth {
            speed: vec![s],
            yaw: vec![0.0],
            xy: vec![(0.0, 0.0)],
        };
        // Sample 0 errs by 1 and 3 m/s (RMSE √5), sample 1 by 0 and 0 (RMSE 0).
        acc.add(&truth(5.0), &[one(6.0, 0.0, 0.0), one(5.0, 0.0, 0.0)]);
        acc.add(&truth(5.0), &[one(2.0, 0.0, 0.0), one(5.0, 0.0, 0.0)]);
        let s = acc.scores();
        let r = 5f64.sqrt();
        assert!((s.speed_rmse[0].mean - r / 2.0).abs() < 1e-12);
        assert!((s.speed_rmse[0].std.unwrap() - r / 2.0).abs() < 1e-12);
        assert_eq!(s.yaw_rmse_deg[0].mean, 0.0);
    }

    #[test]
    fn yaw_error_wraps_around_180_degrees() {
        let mut acc = Accumulator::new(1, 1);
        let truth = Truth {
            speed: vec![0.0],
            yaw: vec![PI - 0.01],
            xy: vec![(0.0, 0.0)],
        };
        acc.add(&truth, &[one(0.0, -PI + 0.01, 0.0)]);
        let s = acc.scores();
        assert!((s.yaw_rmse_deg[0].mean - 0.02f64.to_degrees()).abs() < 1e-9);
        assert_eq!(s.yaw_rmse_deg[0].std, None);
    }

    #[test]
    fn displacement_metrics_pick_the_best_sample_and_count_misses() {
        let mut acc = Accumulator::new(2, 2);
        let truth = Truth {
            speed: vec![0.0; 2],
            yaw: vec![0.0; 2],
            xy: vec![(1.0, 0.0), (2.0, 0.0)],
        };
        let s = |a: f64, b: f64| Sampled {
            speed: vec![0.0; 2],
            yaw: vec![0.0; 2],
            xy: vec![(a, 0.0), (b, 0.0)],
        };
        // Errors: sample 0 (1, 3) → ADE 2, FDE 3; sample 1 (−1, −1) → ADE 1, FDE 1.
        acc.add(&truth, &[s(2.0, 5.0), s(0.0, 1.0)]);
        // Mean positions (1, 3): errors (0, 1) → ADE 0.5, FDE 1.
        let sc = acc.scores();
        assert_eq!((sc.min_ade, sc.min_fde, sc.miss_rate), (1.0, 1.0, 0.0));
        assert_eq!((sc.mean_ade, sc.mean_fde), (0.5, 1.0));
        acc.add(&truth, &[s(5.0, 9.0), s(5.0, 9.0)]);
        assert_eq!(acc.scores().miss_rate, 0.5);

        // Per step, the best sample may differ: step 0 sample 0 (error 0), step 1 sample 1
        // (error 1); the mean (0.5, 3) is 0.5 and 1 away.
        let mut acc = Accumulator::new(2, 2);
        acc.add(&truth, &[s(1.0, 5.0), s(0.0, 1.0)]);
        let sc = acc.scores();
        assert_eq!(sc.min_fde_at, vec![0.0, 1.0]);
        assert_eq!(sc.mean_fde_at, vec![0.5, 1.0]);
        assert_eq!(sc.min_fde, *sc.min_fde_at.last().unwrap());
    }
}
