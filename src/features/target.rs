//! Y: what the network predicts, and the way back to speed and yaw.
//!
//! For the T_p future frames t+1..t+T_p the label of a vehicle is its change from the current
//! frame t: `(v_{t+k} − v_t, wrap(θ_{t+k} − θ_t))`, each divided by a scale fitted on the training
//! split. Predicting yaw as a change from the current yaw means no label ever jumps at ±180°
//! (a vehicle turns well under 180° in T_p ≤ 3 s); an output of all zeros is the constant
//! speed and heading prediction, which the network learns corrections to. Decoding adds the
//! change back, wraps the yaw into (−π, π] and clamps speed at 0 (SUMO's vehicles never
//! reverse).

use serde::{Deserialize, Serialize};

use super::FeatureError;
use crate::scene::{Vehicle, wrap_angle};

/// Values per predicted frame: Δspeed, Δyaw.
pub const TARGET_CHANNELS: usize = 2;

/// Divisors of Δspeed (m/s) and Δyaw (rad); stored with the model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TargetScale {
    pub speed: f32,
    pub yaw: f32,
}

impl TargetScale {
    pub const IDENTITY: Self = Self {
        speed: 1.0,
        yaw: 1.0,
    };

    /// Root mean square of each channel over raw (unscaled) label rows; a channel that is
    /// always zero gets scale 1.
    pub fn fit<'a>(rows: impl IntoIterator<Item = &'a [f32; TARGET_CHANNELS]>) -> Self {
        let (mut n, mut sq) = (0usize, [0f64; TARGET_CHANNELS]);
        for r in rows {
            n += 1;
            for (s, v) in sq.iter_mut().zip(r) {
                *s += (*v as f64).powi(2);
            }
        }
        let rms = |s: f64| {
            let r = (s / n.max(1) as f64).sqrt();
            if r > 1e-9 { r as f32 } else { 1.0 }
        };
        Self {
            speed: rms(sq[0]),
            yaw: rms(sq[1]),
        }
    }

    pub fn check(&self) -> Result<(), FeatureError> {
        let ok = |v: f32| v.is_finite() && v > 0.0;
        if ok(self.speed) && ok(self.yaw) {
            Ok(())
        } else {
            Err(FeatureError::TargetScale(*self))
        }
    }
}

/// The raw label rows of a vehicle: `current` at t and the same vehicle at t+1..t+T_p.
pub fn label_rows(current: &Vehicle, future: &[&Vehicle]) -> Vec<[f32; TARGET_CHANNELS]> {
    future
        .iter()
        .map(|v| {
            [
                (v.speed - current.speed) as f32,
                wrap_angle(v.yaw - current.yaw) as f32,
            ]
        })
        .collect()
}

/// Scales raw label rows into the network's target units, flattened `[T_p · 2]`.
pub fn encode(rows: &[[f32; TARGET_CHANNELS]], scale: TargetScale) -> Vec<f32> {
    rows.iter()
        .flat_map(|[dv, dy]| [dv / scale.speed, dy / scale.yaw])
        .collect()
}

/// One output frame back to absolute `(speed m/s, yaw rad)` from the current speed and yaw.
pub fn decode(speed: f32, yaw: f32, out: [f32; TARGET_CHANNELS], scale: TargetScale) -> (f32, f32) {
    let v = (speed + out[0] * scale.speed).max(0.0);
    let y = wrap_angle((yaw + out[1] * scale.yaw) as f64) as f32;
    (v, y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use std::f64::consts::PI;

    #[test]
    fn yaw_labels_do_not_jump_at_180_degrees() {
        let mut now = vehicle("a");
        now.yaw = PI - 0.05;
        let mut next = vehicle("a");
        next.yaw = -PI + 0.05; // turned 0.1 rad left across the ±π seam
        let rows = label_rows(&now, &[&next]);
        assert!((rows[0][1] - 0.1).abs() < 1e-6, "{rows:?}");
        let (_, yaw) = decode(
            now.speed as f32,
            now.yaw as f32,
            [0.0, 0.1],
            TargetScale::IDENTITY,
        );
        assert!((yaw as f64 - next.yaw).abs() < 1e-6);
    }

    #[test]
    fn encode_then_decode_is_the_identity_and_clamps_speed() {
        let scale = TargetScale {
            speed: 2.0,
            yaw: 0.5,
        };
        let mut now = vehicle("a");
        now.speed = 3.0;
        let mut later = vehicle("a");
        later.speed = 4.0;
        later.yaw = 0.3;
        let y = encode(&label_rows(&now, &[&later]), scale);
        assert_eq!(y, vec![0.5, 0.6]);
        let (v, yaw) = decode(3.0, 0.0, [y[0], y[1]], scale);
        assert!((v - 4.0).abs() < 1e-6 && (yaw - 0.3).abs() < 1e-6);
        assert_eq!(decode(1.0, 0.0, [-5.0, 0.0], scale).0, 0.0);
    }

    #[test]
    fn scale_is_the_rms_and_never_zero() {
        let s = TargetScale::fit([[3.0, 0.0], [-4.0, 0.0]].iter());
        assert!((s.speed - 12.5f32.sqrt()).abs() < 1e-6);
        assert_eq!(s.yaw, 1.0);
        assert!(
            TargetScale {
                speed: 0.0,
                yaw: 1.0
            }
            .check()
            .is_err()
        );
    }
}
