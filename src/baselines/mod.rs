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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;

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
