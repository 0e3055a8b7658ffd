//! A scene's history as a tracker would report it rather than as the simulator recorded it:
//! positions, headings, speeds and accelerations with noise, vehicles missing from a frame now
//! and then, tracks that begin late (a late detection, or an id that switched). Training draws
//! it on part of its windows ([`SensorSchedule`]); `maip eval --noise tracker` scores every
//! method on histories perturbed at [`TrackerNoise::TRACKER`], the truth kept clean.
//!
//! The current frame's vehicles stay present (a tracker reports what it tracks now); only the
//! frames before it lose vehicles.

use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::scene::{Frame, wrap_angle};

/// Standard deviations of a tracker's errors, and how often it loses a vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackerNoise {
    /// Position, per axis, m.
    pub position_m: f64,
    /// Heading, degrees.
    pub yaw_deg: f64,
    /// Speed, m/s (a reported speed stays ≥ 0).
    pub speed_mps: f64,
    /// Longitudinal acceleration, m/s².
    pub accel_mps2: f64,
    /// Chance that a vehicle is missing from one frame before the current one.
    pub drop_frame: f64,
    /// Chance that a vehicle's track begins late: it is seen only in the last 1 … T−1 frames
    /// of the history.
    pub late_track: f64,
}

impl TrackerNoise {
    /// A tracker's output after a good detector (the level issue 47 measures against): σ 0.3 m
    /// position, 2° yaw, 0.3 m/s speed, 0.5 m/s² acceleration; 2 % of frames dropped, 5 % of
    /// tracks late.
    pub const TRACKER: Self = Self {
        position_m: 0.3,
        yaw_deg: 2.0,
        speed_mps: 0.3,
        accel_mps2: 0.5,
        drop_frame: 0.02,
        late_track: 0.05,
    };

    /// Every deviation and chance times `s`.
    pub fn scaled(self, s: f64) -> Self {
        Self {
            position_m: self.position_m * s,
            yaw_deg: self.yaw_deg * s,
            speed_mps: self.speed_mps * s,
            accel_mps2: self.accel_mps2 * s,
            drop_frame: (self.drop_frame * s).min(1.0),
            late_track: (self.late_track * s).min(1.0),
        }
    }

    /// `history` (oldest first, the last the current frame) as the tracker reports it.
    pub fn perturb(&self, history: &[Frame], rng: &mut impl Rng) -> Vec<Frame> {
        let Some(now) = history.last() else {
            return Vec::new();
        };
        let n = history.len();
        // Per vehicle of the current frame, the first history frame it is seen in.
        let first: Vec<(String, usize)> = now
            .vehicles
            .iter()
            .map(|v| {
                let start = if n > 1 && rng.random::<f64>() < self.late_track {
                    n - rng.random_range(1..n)
                } else {
                    0
                };
                (v.id.clone(), start)
            })
            .collect();
        history
            .iter()
            .enumerate()
            .map(|(k, f)| {
                let mut f = f.clone();
                let current = k + 1 == n;
                f.vehicles.retain(|v| {
                    let late = first
                        .iter()
                        .find(|(id, _)| *id == v.id)
                        .is_some_and(|(_, s)| k < *s);
                    current || (!late && rng.random::<f64>() >= self.drop_frame)
                });
                let mut z = |sigma: f64| -> f64 {
                    let g: f64 = StandardNormal.sample(rng);
                    g * sigma
                };
                for v in &mut f.vehicles {
                    v.x += z(self.position_m);
                    v.y += z(self.position_m);
                    v.yaw = wrap_angle(v.yaw + z(self.yaw_deg.to_radians()));
                    v.speed = (v.speed + z(self.speed_mps)).max(0.0);
                    v.accel += z(self.accel_mps2);
                }
                f
            })
            .collect()
    }
}

/// How training mixes clean and perturbed windows: a share stays clean, the rest get
/// [`TrackerNoise`] scaled by a draw from 0 to `max_scale` (the model sees every level from
/// perfect to worse than the evaluation's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SensorSchedule {
    pub noise: TrackerNoise,
    pub clean_share: f64,
    pub max_scale: f64,
}

impl SensorSchedule {
    /// Half the windows clean, the others at up to 1.5× [`TrackerNoise::TRACKER`].
    pub const DEFAULT: Self = Self {
        noise: TrackerNoise::TRACKER,
        clean_share: 0.5,
        max_scale: 1.5,
    };

    /// One window's noise, or `None` for a clean one.
    pub fn draw(&self, rng: &mut impl Rng) -> Option<TrackerNoise> {
        if rng.random::<f64>() < self.clean_share {
            return None;
        }
        Some(self.noise.scaled(rng.random_range(0.0..self.max_scale)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::scene::Vehicle;
    use rand::SeedableRng;
    use rand::rngs::StdRng;

    fn history(n: usize, vehicles: usize) -> Vec<Frame> {
        (0..n)
            .map(|t| Frame {
                step: t as u32,
                time: t as f64 * 0.2,
                vehicles: (0..vehicles)
                    .map(|i| Vehicle {
                        x: t as f64,
                        y: i as f64 * 4.0,
                        speed: 5.0,
                        ..vehicle(&format!("v{i}"))
                    })
                    .collect(),
                pedestrians: vec![],
                signals: Default::default(),
            })
            .collect()
    }

    /// The errors have the stated deviations; the current frame keeps every vehicle; earlier
    /// frames lose about the stated shares.
    #[test]
    fn the_noise_has_the_stated_size_and_the_current_frame_stays_whole() {
        let clean = history(10, 50);
        let mut rng = StdRng::seed_from_u64(3);
        let n = TrackerNoise::TRACKER;
        let (mut dx, mut dyaw, mut dv, mut count) = (0.0, 0.0, 0.0, 0usize);
        let (mut seen, mut possible) = (0usize, 0usize);
        for _ in 0..200 {
            let noisy = n.perturb(&clean, &mut rng);
            assert_eq!(noisy.len(), clean.len());
            assert_eq!(noisy[9].vehicles.len(), 50);
            for (f, g) in noisy.iter().zip(&clean) {
                for v in &f.vehicles {
                    let truth = g.vehicle(&v.id).unwrap();
                    dx += (v.x - truth.x).powi(2);
                    dyaw += wrap_angle(v.yaw - truth.yaw).to_degrees().powi(2);
                    dv += (v.speed - truth.speed).powi(2);
                    count += 1;
                }
            }
            for f in &noisy[..9] {
                seen += f.vehicles.len();
                possible += 50;
            }
        }
        let rms = |s: f64| (s / count as f64).sqrt();
        assert!((rms(dx) - 0.3).abs() < 0.01, "{}", rms(dx));
        assert!((rms(dyaw) - 2.0).abs() < 0.05, "{}", rms(dyaw));
        assert!((rms(dv) - 0.3).abs() < 0.01, "{}", rms(dv));
        // Dropped: 2 % of frames, and late tracks miss on average half their history.
        let lost = 1.0 - seen as f64 / possible as f64;
        assert!((0.02..0.07).contains(&lost), "{lost}");
    }

    #[test]
    fn a_schedule_keeps_its_clean_share() {
        let mut rng = StdRng::seed_from_u64(1);
        let s = SensorSchedule::DEFAULT;
        let draws: Vec<_> = (0..4000).map(|_| s.draw(&mut rng)).collect();
        let clean = draws.iter().filter(|d| d.is_none()).count() as f64 / 4000.0;
        assert!((clean - 0.5).abs() < 0.03, "{clean}");
        assert!(
            draws
                .iter()
                .flatten()
                .all(|n| n.position_m <= 0.3 * 1.5 + 1e-12)
        );
    }
}
