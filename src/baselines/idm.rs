//! The Intelligent Driver Model (Treiber, Hennecke & Helbing 2000) as a predictor.
//!
//! Car following with the vehicle ahead on the same map-matched lane or junction path only
//! (no signals, no pedestrians: that is what the paper's IDM baseline lacks). The leader keeps
//! its current speed over the horizon. The predicted vehicle moves along its lane's centre
//! line and takes that line's heading as its yaw; past the lane's end it keeps the end's
//! heading. A vehicle matched to no lane follows no one and keeps its yaw.
//!
//! Parameters: SUMO's IDM defaults (accel 2.6 m/s², decel 4.5 m/s², minGap 2.5 m, τ 1 s,
//! δ 4) — our vehicle types vary around them — and a desired speed fitted on the training split
//! ([`IdmParams::fit_desired_speed`]).

use serde::{Deserialize, Serialize};

use super::Future;
use crate::map::Layout;
use crate::map::grid::heading_at;
use crate::scene::{DT, Frame, Vehicle};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IdmParams {
    /// Desired speed v0, m/s.
    pub desired_speed: f64,
    /// Maximum acceleration a, m/s².
    pub accel: f64,
    /// Comfortable deceleration b, m/s².
    pub decel: f64,
    /// Minimum gap s0, m.
    pub min_gap: f64,
    /// Time headway T, s.
    pub headway: f64,
    pub delta: f64,
}

impl Default for IdmParams {
    fn default() -> Self {
        Self {
            desired_speed: 13.89,
            accel: 2.6,
            decel: 4.5,
            min_gap: 2.5,
            headway: 1.0,
            delta: 4.0,
        }
    }
}

impl IdmParams {
    /// v0 = the 95th percentile of vehicle speeds over the given (training) frames: the speed
    /// drivers keep when nothing holds them up.
    pub fn fit_desired_speed(mut self, frames: &[Frame]) -> Self {
        let mut speeds: Vec<f64> = frames
            .iter()
            .flat_map(|f| f.vehicles.iter().map(|v| v.speed))
            .collect();
        if !speeds.is_empty() {
            speeds.sort_by(f64::total_cmp);
            self.desired_speed = speeds[(speeds.len() * 95 / 100).min(speeds.len() - 1)];
        }
        self
    }

    /// IDM acceleration at speed `v` with a leader `gap` metres ahead (bumper to bumper)
    /// moving at `v_lead`; no leader: `gap = ∞`.
    pub fn acceleration(&self, v: f64, gap: f64, v_lead: f64) -> f64 {
        let free = 1.0 - (v / self.desired_speed).powf(self.delta);
        if !gap.is_finite() {
            return self.accel * free;
        }
        let s_star = self.min_gap
            + (v * self.headway + v * (v - v_lead) / (2.0 * (self.accel * self.decel).sqrt()))
                .max(0.0);
        self.accel * (free - (s_star / gap.max(0.1)).powi(2))
    }
}

/// The nearest vehicle ahead of `ego` on its lane: (bumper-to-bumper gap, its speed).
fn leader(
    layout: &Layout,
    frame: &Frame,
    ego: &Vehicle,
    lane: usize,
    s: f64,
) -> Option<(f64, f64)> {
    frame
        .vehicles
        .iter()
        .filter(|o| o.id != ego.id)
        .filter_map(|o| {
            let p = layout.locate(o.x, o.y, o.yaw)?;
            (p.index == lane && p.s > s)
                .then_some((p.s - s - 0.5 * (o.length + ego.length), o.speed))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// IDM's future for `ego` in the current `frame`, `steps` frames of Δt.
pub fn predict(
    p: &IdmParams,
    layout: &Layout,
    frame: &Frame,
    ego: &Vehicle,
    steps: usize,
) -> Future {
    let Some(pos) = layout.locate(ego.x, ego.y, ego.yaw) else {
        let mut v = ego.speed;
        let mut out = Future {
            speed: Vec::with_capacity(steps),
            yaw: vec![ego.yaw as f32; steps],
        };
        for _ in 0..steps {
            v = (v + p.acceleration(v, f64::INFINITY, 0.0) * DT).max(0.0);
            out.speed.push(v as f32);
        }
        return out;
    };
    let lane = &layout.lane_at(&pos).strip;
    let lead = leader(layout, frame, ego, pos.index, pos.s);
    let (mut v, mut s) = (ego.speed, pos.s);
    // The leader at constant speed: its gap changes by (v_lead − v) Δt per step.
    let (mut gap, v_lead) = lead.unwrap_or((f64::INFINITY, 0.0));
    let mut out = Future {
        speed: Vec::with_capacity(steps),
        yaw: Vec::with_capacity(steps),
    };
    for _ in 0..steps {
        let a = p.acceleration(v, gap, v_lead);
        let v_next = (v + a * DT).max(0.0);
        gap += (v_lead - v_next) * DT;
        s += v_next * DT;
        v = v_next;
        out.speed.push(v as f32);
        out.yaw
            .push(heading_at(&lane.line, s.min(lane.length)) as f32);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_road_accelerates_towards_the_desired_speed() {
        let p = IdmParams::default();
        assert!((p.acceleration(0.0, f64::INFINITY, 0.0) - 2.6).abs() < 1e-12);
        assert!(p.acceleration(p.desired_speed, f64::INFINITY, 0.0).abs() < 1e-12);
        assert!(p.acceleration(20.0, f64::INFINITY, 0.0) < 0.0);
    }

    #[test]
    fn textbook_car_following() {
        let p = IdmParams {
            desired_speed: 30.0,
            accel: 1.0,
            decel: 1.5,
            min_gap: 2.0,
            headway: 1.5,
            delta: 4.0,
        };
        // Equal speeds at the equilibrium gap s_e(v) = (s0 + vT) / sqrt(1 − (v/v0)^δ): a = 0.
        let v: f64 = 20.0;
        let s_e = (2.0 + v * 1.5) / (1.0 - (v / 30.0).powi(4)).sqrt();
        assert!(p.acceleration(v, s_e, v).abs() < 1e-9);
        // Closer than that, or closing in on a slower leader: it brakes; farther: it speeds up.
        assert!(p.acceleration(v, 0.5 * s_e, v) < 0.0);
        assert!(p.acceleration(v, s_e, v - 5.0) < 0.0);
        assert!(p.acceleration(v, 2.0 * s_e, v) > 0.0);
        // Approaching a standing vehicle 10 m ahead at 10 m/s is an emergency: a < −b.
        assert!(p.acceleration(10.0, 10.0, 0.0) < -1.5);
    }

    #[test]
    fn desired_speed_is_the_95th_percentile() {
        use crate::dataset::windows::tests::vehicle;
        let frames: Vec<Frame> = (0..100)
            .map(|i| Frame {
                step: i,
                time: i as f64 * DT,
                vehicles: vec![Vehicle {
                    speed: i as f64,
                    ..vehicle("a")
                }],
                pedestrians: vec![],
                signals: Default::default(),
            })
            .collect();
        assert_eq!(
            IdmParams::default()
                .fit_desired_speed(&frames)
                .desired_speed,
            95.0
        );
    }
}
