//! A vehicle's predicted futures read one way whichever layout the server answered in
//! (`PredictOptions.layout`): the POINTS messages or the PACKED arrays.

use crate::v1::{PackedFutures, StepStats, VehiclePrediction};

/// K futures of T_p steps as flat arrays, sample by sample: `[k * steps + s]` is sample `k`
/// at step `s`, `t = (s + 1) · dt` after the current frame. Numbers as the answer gave them
/// (the packed layout's f32s widened, its displacements added to its origin); an array the
/// request left out is empty.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Futures {
    pub samples: usize,
    pub steps: usize,
    /// s.
    pub dt: f64,
    /// m/s.
    pub speed: Vec<f64>,
    /// rad.
    pub yaw: Vec<f64>,
    /// The map's frame, m.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

impl Futures {
    /// Sample `k`'s values at its steps, of one of the arrays (empty where the array is).
    pub fn sample<'a>(&self, values: &'a [f64], k: usize) -> &'a [f64] {
        values
            .get(k * self.steps..(k + 1) * self.steps)
            .unwrap_or(&[])
    }
}

impl VehiclePrediction {
    /// The futures, from `packed` where the answer has it, else from `samples`.
    pub fn futures(&self) -> Futures {
        match &self.packed {
            Some(p) => p.futures(),
            None => {
                let points = || self.samples.iter().flat_map(|t| &t.points);
                let first = self.samples.first().map_or(&[][..], |t| &t.points);
                Futures {
                    samples: self.samples.len(),
                    steps: first.len(),
                    dt: first.first().map_or(0.0, |p| p.t),
                    speed: points().map(|p| p.speed).collect(),
                    yaw: points().map(|p| p.yaw).collect(),
                    x: points().map(|p| p.x).collect(),
                    y: points().map(|p| p.y).collect(),
                }
            }
        }
    }

    /// The per-step statistics over the samples, from `packed` where the answer has it.
    pub fn step_stats(&self) -> Vec<StepStats> {
        match &self.packed {
            Some(p) => p.step_stats(),
            None => self.stats.clone(),
        }
    }
}

impl PackedFutures {
    /// The arrays widened to f64, positions in the map's frame.
    pub fn futures(&self) -> Futures {
        let wide = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<_>>();
        let from = |o: f64, d: &[f32]| d.iter().map(|&x| o + f64::from(x)).collect::<Vec<_>>();
        Futures {
            samples: self.samples as usize,
            steps: self.steps as usize,
            dt: self.dt,
            speed: wide(&self.speed),
            yaw: wide(&self.yaw),
            x: from(self.origin_x, &self.dx),
            y: from(self.origin_y, &self.dy),
        }
    }

    /// The statistics as `StepStats` messages (empty when the request left them out).
    pub fn step_stats(&self) -> Vec<StepStats> {
        (0..self.speed_mean.len())
            .map(|s| StepStats {
                t: step_time(s, self.dt),
                speed_mean: f64::from(self.speed_mean[s]),
                speed_std: f64::from(self.speed_std[s]),
                yaw_mean: f64::from(self.yaw_mean[s]),
                yaw_std: f64::from(self.yaw_std[s]),
            })
            .collect()
    }
}

/// `(s + 1) · dt`, exactly the points' `t` where `1 / dt` is a whole number of frames per second
/// (0.6, not 0.6000000000000001).
fn step_time(s: usize, dt: f64) -> f64 {
    let per_second = 1.0 / dt;
    if per_second.fract() == 0.0 {
        (s + 1) as f64 / per_second
    } else {
        (s + 1) as f64 * dt
    }
}
