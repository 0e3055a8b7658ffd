//! The non-learned predictors of Table I: constant velocity and yaw (the floor every learned
//! model must beat), constant turn rate and acceleration (CTRA, a strong one at short
//! horizons) and IDM car following. Each returns one deterministic future per vehicle
//! as `(speed, yaw)` per frame; positions are integrated from them the same way as for the
//! learned models.

pub mod idm;

use crate::scene::{DT, Vehicle, wrap_angle};

/// A deterministic future: T_p frames of speed (m/s) and yaw (rad).
#[derive(Debug, Clone, PartialEq)]
pub struct Future {
    pub speed: Vec<f32>,
    pub yaw: Vec<f32>,
}

/// Constant speed and heading for `steps` frames.
pub fn constant_velocity(v: &Vehicle, steps: usize) -> Future {
    Future {
        speed: vec![v.speed as f32; steps],
        yaw: vec![v.yaw as f32; steps],
    }
}

/// Constant turn rate and acceleration: the yaw rate over the last frame (0 without one, as
/// X4 has it) and the vehicle's longitudinal acceleration held for `steps` frames; the speed
/// stops at 0 (a braking car does not reverse).
pub fn ctra(v: &Vehicle, previous: Option<&Vehicle>, steps: usize) -> Future {
    let rate = previous.map_or(0.0, |p| wrap_angle(v.yaw - p.yaw) / DT);
    let (mut speed, mut yaw) = (Vec::with_capacity(steps), Vec::with_capacity(steps));
    for k in 1..=steps {
        let t = k as f64 * DT;
        speed.push((v.speed + v.accel * t).max(0.0) as f32);
        yaw.push(wrap_angle(v.yaw + rate * t) as f32);
    }
    Future { speed, yaw }
}

/// Frames of history [`ctra_fitted`] fits its turn rate over (1 s).
pub const FIT_FRAMES: usize = 5;
/// Frames whose reported accelerations [`ctra_fitted`] averages.
pub const ACCEL_FRAMES: usize = 3;
/// Time constants (s) with which [`ctra_fitted`]'s turn rate and acceleration fade: a turn
/// ends, a car stops accelerating — held for 3 s, they overshoot.
pub const TURN_FADE_S: f64 = 1.0;
pub const ACCEL_FADE_S: f64 = 1.5;

/// CTRA with its rates read from the history instead of one frame: from the current speed and
/// yaw, the turn rate the slope of a least-squares line through the (unwrapped) yaws of the
/// vehicle's last [`FIT_FRAMES`] states and the acceleration the mean of the last
/// [`ACCEL_FRAMES`] reported ones, both fading exponentially ([`TURN_FADE_S`],
/// [`ACCEL_FADE_S`]). `history`: oldest first, `(seconds before now ≤ 0, state)`, the last now.
/// A single noisy frame moves it little; with one state it holds the current acceleration.
pub fn ctra_fitted(history: &[(f64, &Vehicle)], steps: usize) -> Future {
    let now = history.last().expect("the vehicle now").1;
    let h = &history[history.len().saturating_sub(FIT_FRAMES)..];
    // Unwrap the yaws relative to now so a heading across ±π fits as one line.
    let yaws: Vec<f64> = h
        .iter()
        .map(|(_, v)| now.yaw + wrap_angle(v.yaw - now.yaw))
        .collect();
    let times: Vec<f64> = h.iter().map(|(t, _)| *t).collect();
    let (_, rate) = line_at_zero(&times, &yaws);
    let recent = &history[history.len().saturating_sub(ACCEL_FRAMES)..];
    let accel = recent.iter().map(|(_, v)| v.accel).sum::<f64>() / recent.len() as f64;
    let (mut speed, mut yaw) = (Vec::with_capacity(steps), Vec::with_capacity(steps));
    for k in 1..=steps {
        let t = k as f64 * DT;
        let dv = accel * ACCEL_FADE_S * (1.0 - (-t / ACCEL_FADE_S).exp());
        let dyaw = rate * TURN_FADE_S * (1.0 - (-t / TURN_FADE_S).exp());
        speed.push((now.speed + dv).max(0.0) as f32);
        yaw.push(wrap_angle(now.yaw + dyaw) as f32);
    }
    Future { speed, yaw }
}

/// The least-squares line through `(t, y)`: its value at t = 0 and its slope; for one point,
/// the point and 0.
fn line_at_zero(t: &[f64], y: &[f64]) -> (f64, f64) {
    let n = t.len() as f64;
    let (mt, my) = (t.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let stt: f64 = t.iter().map(|a| (a - mt).powi(2)).sum();
    if stt < 1e-12 {
        return (*y.last().expect("a point"), 0.0);
    }
    let sty: f64 = t.iter().zip(y).map(|(a, b)| (a - mt) * (b - my)).sum();
    let slope = sty / stt;
    (my - slope * mt, slope)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;

    /// On a clean constant turn the fit finds the rate and fades it, and the reported
    /// acceleration fades too; on one state it keeps its heading; a single outlier frame moves
    /// it far less than the one-frame CTRA.
    #[test]
    fn fitted_ctra_reads_the_history_and_fades_its_turn() {
        let states: Vec<Vehicle> = (0..10)
            .map(|k| {
                let mut v = vehicle("a");
                (v.yaw, v.speed, v.accel) =
                    (wrap_angle(3.0 + 0.04 * k as f64), 5.0 + 0.2 * k as f64, 0.5);
                v
            })
            .collect();
        let hist: Vec<(f64, &Vehicle)> = states
            .iter()
            .enumerate()
            .map(|(k, v)| ((k as f64 - 9.0) * DT, v))
            .collect();
        let f = ctra_fitted(&hist, 15);
        // 0.2 rad/s, faded over 1 s: 0.2 · (1 − e^{−3}) after 3 s; across the ±π seam.
        let want = wrap_angle(3.36 + 0.2 * TURN_FADE_S * (1.0 - (-3.0f64).exp()));
        assert!(
            (f.yaw[14] as f64 - want).abs() < 1e-4,
            "{} vs {want}",
            f.yaw[14]
        );
        // The reported acceleration (0.5 m/s²), faded over 1.5 s.
        let want = 6.8 + 0.5 * ACCEL_FADE_S * (1.0 - (-3.0f64 / ACCEL_FADE_S).exp());
        assert!((f.speed[14] as f64 - want).abs() < 1e-4);
        // One state: its heading held (no turn rate to fit), its acceleration fading.
        let one = ctra_fitted(&hist[9..], 3);
        assert_eq!(one.yaw, constant_velocity(&states[9], 3).yaw);
        // A 5° outlier in the current frame of a straight drive: the fit starts from it, but
        // turns on by a fraction of what one frame's difference, held for 3 s, turns.
        let mut straight: Vec<Vehicle> = (0..10).map(|_| vehicle("a")).collect();
        straight[9].yaw += 5f64.to_radians();
        let hist: Vec<(f64, &Vehicle)> = straight
            .iter()
            .enumerate()
            .map(|(k, v)| ((k as f64 - 9.0) * DT, v))
            .collect();
        let fitted = ctra_fitted(&hist, 15).yaw[14] as f64 - straight[0].yaw;
        let raw = ctra(&straight[9], Some(&straight[8]), 15).yaw[14] as f64 - straight[0].yaw;
        assert!(fitted.abs() < raw.abs() / 5.0, "{fitted} vs {raw}");
        assert!(fitted.abs() < 2.0 * 5f64.to_radians(), "{fitted}");
    }

    #[test]
    fn ctra_holds_the_turn_rate_and_the_acceleration() {
        let mut prev = vehicle("a");
        prev.yaw = 3.1;
        let mut v = prev.clone();
        (v.yaw, v.speed, v.accel) = (-3.1, 4.0, -2.0);
        let f = ctra(&v, Some(&prev), 15);
        // 2π − 6.2 rad a frame, across the ±π seam.
        let rate = (2.0 * std::f64::consts::PI - 6.2) / DT;
        assert!((f.yaw[0] as f64 - wrap_angle(-3.1 + rate * DT)).abs() < 1e-6);
        assert!((f.yaw[4] as f64 - wrap_angle(-3.1 + rate * 1.0)).abs() < 1e-5);
        assert!((f.speed[4] - 2.0).abs() < 1e-6, "4 m/s − 2 m/s² · 1 s");
        assert_eq!(f.speed[14], 0.0, "stopped, not reversing");
        let alone = ctra(&v, None, 3);
        assert_eq!(
            alone.yaw,
            vec![-3.1f32; 3],
            "no turn rate without a previous frame"
        );
    }

    #[test]
    fn constant_velocity_repeats_the_current_state() {
        let mut v = vehicle("a");
        v.speed = 7.5;
        v.yaw = 1.0;
        let f = constant_velocity(&v, 3);
        assert_eq!(f.speed, vec![7.5; 3]);
        assert_eq!(f.yaw, vec![1.0; 3]);
    }
}
