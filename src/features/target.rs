//! Y: what the network predicts, and the way back to speed and yaw.
//!
//! For the T_p future frames t+1..t+T_p the label of a vehicle is its change from the current frame
//! t: `(v_{t+k} − v_t, wrap(θ_{t+k} − θ_t))`, each divided by a scale fitted on the training split
//! (one for all frames, or one per frame: [`TargetScale::fit_steps`]). Predicting yaw as a change
//! from the current yaw means no label ever jumps at ±180° (a vehicle turns well under 180° in T_p
//! ≤ 3 s); an output of all zeros is the constant speed and heading prediction, which the network
//! learns corrections to. Decoding adds the change back, wraps the yaw into (−π, π] and clamps
//! speed at 0 (SUMO's vehicles never reverse).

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

    /// One scale per output frame: [`Self::fit`] over the rows of each frame, from `rows`
    /// laid out `steps` per window (as training's `WindowSet::label_rows` gives
    /// them). Frame 1's changes are a tenth of frame 15's; scaled by one divisor for all, the
    /// loss is frame 15's and the network's precision at 0.2 s is a tenth of what it needs to
    /// stay within extrapolation's error there.
    pub fn fit_steps(rows: &[[f32; TARGET_CHANNELS]], steps: usize) -> Vec<Self> {
        (0..steps)
            .map(|k| Self::fit(rows.iter().skip(k).step_by(steps.max(1))))
            .collect()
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

/// Scales raw label rows into the network's target units, flattened `[T_p · 2]`: row k by
/// `scales[k]` (one per output frame; see [`TargetScale::fit_steps`]).
pub fn encode(rows: &[[f32; TARGET_CHANNELS]], scales: &[TargetScale]) -> Vec<f32> {
    rows.iter()
        .zip(scales)
        .flat_map(|([dv, dy], s)| [dv / s.speed, dy / s.yaw])
        .collect()
}

/// A recorded speed below this (m/s) is a vehicle standing: what [`decode`]'s clamp at 0 gives.
pub const STANDING_MPS: f64 = 0.01;

/// No floor: a value below any output, so `max(output, NO_FLOOR)` is the output.
pub const NO_FLOOR: f32 = -1e9;

/// Per output of a window (`[T_p · 2]`, as [`encode`] lays them out), the value at or below
/// which the output decodes to what was recorded — the speed output's clamp `−v_t / scale`
/// where the vehicle stood at t+k ([`STANDING_MPS`]), else [`NO_FLOOR`]. A loss over
/// `max(output, floor)` ([`crate::model::loss`]) counts every output that decodes to standing
/// still as exact there: the network may then put a standing vehicle's samples below the
/// clamp, so they decode to 0 m/s all together, where a loss on the raw output pulls them to the
/// clamp itself and half of them decode above it (biasing the samples' mean up).
pub fn floors(current: &Vehicle, future: &[&Vehicle], scales: &[TargetScale]) -> Vec<f32> {
    future
        .iter()
        .zip(scales)
        .flat_map(|(v, scale)| {
            let speed = match v.speed < STANDING_MPS {
                true => -(current.speed as f32) / scale.speed,
                false => NO_FLOOR,
            };
            [speed, NO_FLOOR]
        })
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

    const SCALE: TargetScale = TargetScale {
        speed: 2.0,
        yaw: 0.5,
    };

    /// Vehicle "a" at `speed` m/s.
    fn at_speed(speed: f64) -> Vehicle {
        let mut v = vehicle("a");
        v.speed = speed;
        v
    }

    #[test]
    fn encode_then_decode_is_the_identity_and_clamps_speed() {
        let scale = SCALE;
        let now = at_speed(3.0);
        let mut later = at_speed(4.0);
        later.yaw = 0.3;
        let y = encode(&label_rows(&now, &[&later]), &[scale]);
        assert_eq!(y, vec![0.5, 0.6]);
        let (v, yaw) = decode(3.0, 0.0, [y[0], y[1]], scale);
        assert!((v - 4.0).abs() < 1e-6 && (yaw - 0.3).abs() < 1e-6);
        assert_eq!(decode(1.0, 0.0, [-5.0, 0.0], scale).0, 0.0);
    }

    #[test]
    fn a_standing_future_floors_its_speed_outputs_at_the_clamp() {
        let scale = SCALE;
        let (now, stands, moves) = (at_speed(3.0), at_speed(0.0), at_speed(0.5));
        let f = floors(&now, &[&stands, &moves], &[scale, scale]);
        assert_eq!(f, vec![-1.5, NO_FLOOR, NO_FLOOR, NO_FLOOR]);
        // The floor is where decoding reaches 0 m/s; anything below it decodes the same.
        assert_eq!(decode(3.0, 0.0, [f[0], 0.0], scale).0, 0.0);
        assert_eq!(decode(3.0, 0.0, [f[0] - 1.0, 0.0], scale).0, 0.0);
    }

    #[test]
    fn each_frame_gets_the_rms_of_its_own_rows() {
        // Two windows of two frames: frame 1's changes are small, frame 2's large.
        let rows = [[0.1, 0.01], [3.0, 0.3], [-0.1, -0.01], [-3.0, -0.3]];
        let s = TargetScale::fit_steps(&rows, 2);
        assert_eq!(s.len(), 2);
        assert!((s[0].speed - 0.1).abs() < 1e-6 && (s[0].yaw - 0.01).abs() < 1e-6);
        assert!((s[1].speed - 3.0).abs() < 1e-6 && (s[1].yaw - 0.3).abs() < 1e-6);
        assert_eq!(encode(&rows[..2], &s), vec![1.0, 1.0, 1.0, 1.0]);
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
