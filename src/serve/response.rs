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

/// The vehicles of one answered job, in `targets` order (the order of the job's batch). Every
/// number of an answer is finite, or there is no answer.
pub fn vehicles(
    frames: &[Frame],
    targets: &[String],
    p: &Prediction,
    history: usize,
) -> Result<Vec<pb::VehiclePrediction>, NonFinite> {
    let current = frames.last().expect("a validated scene has frames");
    targets
        .iter()
        .enumerate()
        .map(|(b, id)| {
            let v = current
                .vehicle(id)
                .expect("targets are in the current frame");
            // Each point's heading once, for its position (as `integrate` moves it) and for
            // the step's circular statistics: Σ sin, Σ cos over the samples.
            let mut sums = vec![(0.0, 0.0); p.steps];
            let samples: Vec<pb::Trajectory> = (0..p.samples)
                .map(|k| {
                    let (speed, yaw) = (p.speed(b, k), p.yaw(b, k));
                    let mut at = (v.x, v.y);
                    pb::Trajectory {
                        points: (0..p.steps)
                            .map(|s| {
                                let h = heading(yaw[s]);
                                sums[s].0 += h.0;
                                sums[s].1 += h.1;
                                at = step(at, speed[s], h);
                                // Integration goes on from the unrounded position.
                                pb::TrajectoryPoint {
                                    t: offset(s),
                                    speed: rounded(speed[s] as f64, PER_METRE),
                                    yaw: rounded(yaw[s] as f64, PER_RADIAN),
                                    x: rounded(at.0, PER_METRE),
                                    y: rounded(at.1, PER_METRE),
                                }
                            })
                            .collect(),
                    }
                })
                .collect();
            let stats: Vec<pb::StepStats> = (0..p.steps)
                .map(|s| {
                    let speeds = (0..p.samples).map(|k| p.speed(b, k)[s] as f64);
                    let (speed_mean, speed_std) = mean_std(speeds);
                    let (yaw_mean, yaw_std) = circular_from_sums(sums[s].0, sums[s].1, p.samples);
                    pb::StepStats {
                        t: offset(s),
                        speed_mean: rounded(speed_mean, PER_METRE),
                        speed_std: rounded(speed_std, PER_METRE),
                        yaw_mean: rounded(yaw_mean, PER_RADIAN),
                        yaw_std: rounded(yaw_std, PER_RADIAN),
                    }
                })
                .collect();
            let finite = samples.iter().flat_map(|t| &t.points).all(|q| {
                q.speed.is_finite() && q.yaw.is_finite() && q.x.is_finite() && q.y.is_finite()
            }) && stats.iter().all(|q: &pb::StepStats| {
                q.speed_mean.is_finite()
                    && q.speed_std.is_finite()
                    && q.yaw_mean.is_finite()
                    && q.yaw_std.is_finite()
            });
            if !finite {
                return Err(NonFinite(id.clone()));
            }
            Ok(pb::VehiclePrediction {
                vehicle_id: id.clone(),
                samples,
                stats,
                history_frames: history_frames(frames, id, history),
            })
        })
        .collect()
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
        let ok = vehicles(&frames, &["a".into()], &prediction(5.0), 10).unwrap();
        assert_eq!(ok[0].samples[1].points[2].x, 1.0 + 3.0);
        for bad in [f32::INFINITY, f32::NAN] {
            assert_eq!(
                vehicles(&frames, &["a".into()], &prediction(bad), 10),
                Err(NonFinite("a".into()))
            );
        }
    }
}
