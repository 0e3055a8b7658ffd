//! A job's sampled (speed, yaw) futures as the API answers them: positions integrated from
//! the current frame, per-step mean and spread over the K samples.

use maip_api::v1 as pb;

use crate::infer::Prediction;
use crate::infer::trajectory::{heading, step};
use crate::scene::{DT, Frame, wrap_angle};

/// Frames of `id`'s history in `frames` (the run of frames that reaches the last), at most
/// `history`.
pub fn history_frames(frames: &[Frame], id: &str, history: usize) -> u32 {
    frames
        .iter()
        .rev()
        .take(history)
        .take_while(|f| f.vehicle(id).is_some())
        .count() as u32
}

/// Seconds after the current frame of future step `s` (0-based): exact multiples of DT.
fn offset(s: usize) -> f64 {
    (s + 1) as f64 / (1.0 / DT).round()
}

/// What an answer's numbers are rounded to: positions and speeds to 0.1 mm and 0.1 mm/s, yaw
/// to 10⁻⁵ rad (0.0006°) — a thousand times finer than the model's errors. Unrounded, a speed
/// or yaw (an f32 widened to f64) and an integrated position print as up to 17 significant
/// digits: the example scene's 3 s answer (7 vehicles, K = 3) was 48.6 KB of JSON, rounded it
/// is 29.1 KB. (Writing it costs the same either way: `benches/answer.rs`.)
const PER_METRE: f64 = 1e4;
const PER_RADIAN: f64 = 1e5;

/// `v` to the nearest 1 / `per`: the f64 nearest that decimal, which prints as it.
fn rounded(v: f64, per: f64) -> f64 {
    (v * per).round() / per
}

/// Mean and population standard deviation.
fn mean_std(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let n = v.clone().count().max(1) as f64;
    let mean = v.clone().sum::<f64>() / n;
    let var = v.map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    (mean, var.sqrt())
}

/// Circular mean and standard deviation (√(−2 ln R)) of angles, rad.
#[cfg(test)]
fn circular(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let n = v.clone().count();
    let (s, c) = v.fold((0.0, 0.0), |(s, c), a| (s + a.sin(), c + a.cos()));
    circular_from_sums(s, c, n)
}

/// [`circular`] from the sums of the `n` angles' sines and cosines.
fn circular_from_sums(s: f64, c: f64, n: usize) -> (f64, f64) {
    let n = n.max(1) as f64;
    let r = ((s / n).powi(2) + (c / n).powi(2)).sqrt().min(1.0);
    (
        wrap_angle(s.atan2(c)),
        (-2.0 * r.max(f64::MIN_POSITIVE).ln()).sqrt(),
    )
}

/// A future that is not a number: the answer is withheld (validation bounds every input, so
/// this would be the network's fault).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the model gave vehicle {0:?} a future that is not a finite number; the answer is withheld"
)]
pub struct NonFinite(pub String);

/// What an answer holds and how: `PredictOptions`' layout and what it leaves out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shape {
    /// `PackedFutures` arrays, else a message per point and per step.
    pub packed: bool,
    pub samples: bool,
    pub stats: bool,
    /// Only ever false with `packed` (validation refuses the rest).
    pub positions: bool,
}

impl Default for Shape {
    /// Everything, as points: the answer of a request without the options.
    fn default() -> Self {
        Self {
            packed: false,
            samples: true,
            stats: true,
            positions: true,
        }
    }
}

/// The vehicles of one answered job, in `targets` order (the order of the job's batch), in
/// `shape`. Every number of an answer is finite, or there is no answer.
pub fn vehicles(
    frames: &[Frame],
    targets: &[String],
    p: &Prediction,
    history: usize,
    shape: Shape,
) -> Result<Vec<pb::VehiclePrediction>, NonFinite> {
    let current = frames.last().expect("a validated scene has frames");
    targets
        .iter()
        .enumerate()
        .map(|(b, id)| {
            let v = current
                .vehicle(id)
                .expect("targets are in the current frame");
            let (speed, yaw) = p.of_vehicle(b);
            if !speed.iter().chain(yaw).all(|x| x.is_finite()) {
                return Err(NonFinite(id.clone()));
            }
            let futures = Futures::of(speed, yaw, p.samples, p.steps, (v.x, v.y), shape);
            let mut answer = pb::VehiclePrediction {
                vehicle_id: id.clone(),
                history_frames: history_frames(frames, id, history),
                ..Default::default()
            };
            if shape.packed {
                let packed = futures.packed(shape);
                // Narrowed to f32, a displacement or a spread of absurd f32 outputs could
                // overflow where the f64 points would not.
                let arrays = [
                    &packed.dx,
                    &packed.dy,
                    &packed.speed_mean,
                    &packed.speed_std,
                ];
                if !arrays.iter().all(|a| a.iter().all(|x| x.is_finite())) {
                    return Err(NonFinite(id.clone()));
                }
                answer.packed = Some(packed);
            } else {
                if shape.samples {
                    answer.samples = futures.points();
                }
                if shape.stats {
                    answer.stats = futures.step_stats();
                }
            }
            Ok(answer)
        })
        .collect()
}

/// One vehicle's K futures, `[K × T_p]` sample by sample, with what both layouts derive from
/// them: positions integrated from the current one (f64), and per step the speed's mean and
/// spread and the yaw's circular ones.
struct Futures<'a> {
    speed: &'a [f32],
    yaw: &'a [f32],
    samples: usize,
    steps: usize,
    origin: (f64, f64),
    /// `[K × T_p]`; empty where the shape has no positions.
    at: Vec<(f64, f64)>,
    /// `[T_p]` each: (speed mean, speed std, yaw mean, yaw std); empty where it has no stats.
    stats: Vec<(f64, f64, f64, f64)>,
}

impl<'a> Futures<'a> {
    fn of(
        speed: &'a [f32],
        yaw: &'a [f32],
        samples: usize,
        steps: usize,
        origin: (f64, f64),
        shape: Shape,
    ) -> Self {
        let positions = shape.samples && shape.positions;
        let mut at = Vec::with_capacity(if positions { samples * steps } else { 0 });
        // Each point's heading once, for its position (as `integrate` moves it) and for the
        // step's circular statistics: Σ sin, Σ cos over the samples.
        let mut sums = vec![(0.0, 0.0); if shape.stats { steps } else { 0 }];
        if steps > 0 && (positions || shape.stats) {
            for (speeds, yaws) in speed.chunks_exact(steps).zip(yaw.chunks_exact(steps)) {
                let mut q = origin;
                for (s, (&v, &y)) in speeds.iter().zip(yaws).enumerate() {
                    let h = heading(y);
                    // Empty without statistics.
                    if let Some(sum) = sums.get_mut(s) {
                        sum.0 += h.0;
                        sum.1 += h.1;
                    }
                    if positions {
                        q = step(q, v, h);
                        at.push(q);
                    }
                }
            }
        }
        let stats = sums
            .iter()
            .enumerate()
            .map(|(s, &(sin, cos))| {
                let (speed_mean, speed_std) =
                    mean_std((0..samples).map(|k| speed[k * steps + s] as f64));
                let (yaw_mean, yaw_std) = circular_from_sums(sin, cos, samples);
                (speed_mean, speed_std, yaw_mean, yaw_std)
            })
            .collect();
        Self {
            speed,
            yaw,
            samples,
            steps,
            origin,
            at,
            stats,
        }
    }

    /// The POINTS layout's samples: numbers rounded (integration went on unrounded).
    fn points(&self) -> Vec<pb::Trajectory> {
        (0..self.samples)
            .map(|k| pb::Trajectory {
                points: (0..self.steps)
                    .map(|s| {
                        let i = k * self.steps + s;
                        pb::TrajectoryPoint {
                            t: offset(s),
                            speed: rounded(self.speed[i] as f64, PER_METRE),
                            yaw: rounded(self.yaw[i] as f64, PER_RADIAN),
                            x: rounded(self.at[i].0, PER_METRE),
                            y: rounded(self.at[i].1, PER_METRE),
                        }
                    })
                    .collect(),
            })
            .collect()
    }

    fn step_stats(&self) -> Vec<pb::StepStats> {
        self.stats
            .iter()
            .enumerate()
            .map(
                |(s, &(speed_mean, speed_std, yaw_mean, yaw_std))| pb::StepStats {
                    t: offset(s),
                    speed_mean: rounded(speed_mean, PER_METRE),
                    speed_std: rounded(speed_std, PER_METRE),
                    yaw_mean: rounded(yaw_mean, PER_RADIAN),
                    yaw_std: rounded(yaw_std, PER_RADIAN),
                },
            )
            .collect()
    }

    /// The PACKED layout: the network's f32s as they are, displacements and statistics
    /// narrowed to f32.
    fn packed(&self, shape: Shape) -> pb::PackedFutures {
        let stat = |f: fn(&(f64, f64, f64, f64)) -> f64| -> Vec<f32> {
            self.stats.iter().map(|q| f(q) as f32).collect()
        };
        let (x0, y0) = self.origin;
        let mut p = pb::PackedFutures {
            samples: self.samples as u32,
            steps: self.steps as u32,
            dt: offset(0),
            origin_x: self.origin.0,
            origin_y: self.origin.1,
            speed_mean: stat(|q| q.0),
            speed_std: stat(|q| q.1),
            yaw_mean: stat(|q| q.2),
            yaw_std: stat(|q| q.3),
            ..Default::default()
        };
        if shape.samples {
            p.speed = self.speed.to_vec();
            p.yaw = self.yaw.to_vec();
            p.dx = self.at.iter().map(|q| (q.0 - x0) as f32).collect();
            p.dy = self.at.iter().map(|q| (q.1 - y0) as f32).collect();
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circular_statistics_across_the_pi_seam() {
        let pi = std::f64::consts::PI;
        let (m, s) = circular([pi - 0.1, -pi + 0.1].into_iter());
        assert!((m.abs() - pi).abs() < 1e-9, "{m}");
        assert!((s - 0.1).abs() < 1e-3, "{s}");
        let (m, s) = circular([0.3; 4].into_iter());
        assert!((m - 0.3).abs() < 1e-12 && s < 1e-6);
        let (m, s) = mean_std([1.0, 3.0].into_iter());
        assert_eq!((m, s), (2.0, 1.0));
    }

    #[test]
    fn answers_are_rounded_below_the_models_error_and_print_short() {
        // A position as integrated, a speed and a yaw as the network gives them (f32).
        let (x, v, yaw) = (
            17.096777961462355,
            0.021110194_f32 as f64,
            -3.1412675_f32 as f64,
        );
        for (value, per, printed) in [
            (x, PER_METRE, "17.0968"),
            (v, PER_METRE, "0.0211"),
            (yaw, PER_RADIAN, "-3.14127"),
        ] {
            let r = rounded(value, per);
            assert!((r - value).abs() <= 0.5 / per + 1e-12, "{value} → {r}");
            assert_eq!(serde_json::to_string(&r).unwrap(), printed);
        }
        // The seam: ±π stay within (−π, π].
        let pi = std::f64::consts::PI;
        assert!(rounded(pi, PER_RADIAN) <= pi && rounded(-pi, PER_RADIAN) >= -pi);
    }

    #[test]
    fn an_answer_with_a_non_finite_number_is_withheld() {
        let v = crate::scene::Vehicle {
            id: "a".into(),
            x: 1.0,
            y: 2.0,
            yaw: 0.0,
            speed: 5.0,
            accel: 0.0,
            length: 5.0,
            width: 1.8,
            lane: String::new(),
            lane_pos: 0.0,
            movement: None,
            flagged: false,
        };
        let frames = [Frame {
            step: 0,
            time: 0.0,
            vehicles: vec![v],
            pedestrians: vec![],
            signals: Default::default(),
        }];
        let prediction = |last: f32| Prediction {
            vehicles: 1,
            samples: 2,
            steps: 3,
            speed: vec![5.0, 5.0, 5.0, 5.0, 5.0, last],
            yaw: vec![0.0; 6],
        };
        let ok = vehicles(
            &frames,
            &["a".into()],
            &prediction(5.0),
            10,
            Shape::default(),
        )
        .unwrap();
        assert_eq!(ok[0].samples[1].points[2].x, 1.0 + 3.0);
        for bad in [f32::INFINITY, f32::NAN] {
            assert_eq!(
                vehicles(
                    &frames,
                    &["a".into()],
                    &prediction(bad),
                    10,
                    Shape::default()
                ),
                Err(NonFinite("a".into()))
            );
        }
    }
}
