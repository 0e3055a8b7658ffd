//! X4: the predicted vehicle's state per frame, and its normalisation.
//!
//! Features, in order: x, y (m, relative to the map's centre — its junction — so that a map
//! and its scenes in another frame, a city's, give the same features), cos yaw, sin yaw (yaw enters as a unit vector so the
//! LSTM never sees the ±π jump), speed (m/s), acceleration (m/s²), yaw rate (rad/s: the wrapped
//! yaw change since the previous frame of the scene, 0 where the vehicle was not in it — an
//! LSTM over unit vectors hardly sees a turn of 3° a frame, and without it the model learned no
//! yaw change at all), and the state of the signal that controls it — 0 red, 0.5 yellow, 1 green; 1 too when no signal holds it (past the
//! junction, or a free right turn). The controlling signal is the head at the end of its
//! map-matched incoming lane, or the group of the movement whose path it is on.

use serde::{Deserialize, Serialize};

use super::FeatureError;
use crate::map::layout::{Colours, Layout, Position, Role};
use crate::scene::{DT, SignalColour, Vehicle, wrap_angle};

/// Columns of X4.
pub const STATE_FEATURES: usize = 8;
pub const STATE_NAMES: [&str; STATE_FEATURES] = [
    "x", "y", "cos_yaw", "sin_yaw", "speed", "accel", "yaw_rate", "signal",
];

/// One row of X4 by name, not normalised. [`X4Row::to_array`] and [`X4Row::from_array`] are
/// the one place the columns get their positions ([`STATE_NAMES`]'s order): the features
/// pipeline writes rows through it and the sampler reads and advances them through it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct X4Row {
    /// m, from the map's centre.
    pub x: f32,
    pub y: f32,
    pub cos_yaw: f32,
    pub sin_yaw: f32,
    /// m/s
    pub speed: f32,
    /// m/s²
    pub accel: f32,
    /// rad/s
    pub yaw_rate: f32,
    /// 0 red, 0.5 yellow, 1 green or none.
    pub signal: f32,
}

impl X4Row {
    pub fn to_array(self) -> [f32; STATE_FEATURES] {
        [
            self.x,
            self.y,
            self.cos_yaw,
            self.sin_yaw,
            self.speed,
            self.accel,
            self.yaw_rate,
            self.signal,
        ]
    }

    pub fn from_array(
        [x, y, cos_yaw, sin_yaw, speed, accel, yaw_rate, signal]: [f32; STATE_FEATURES],
    ) -> Self {
        Self {
            x,
            y,
            cos_yaw,
            sin_yaw,
            speed,
            accel,
            yaw_rate,
            signal,
        }
    }

    /// rad, (−π, π].
    pub fn yaw(&self) -> f32 {
        self.sin_yaw.atan2(self.cos_yaw)
    }
}

pub fn signal_value(c: SignalColour) -> f32 {
    match c {
        SignalColour::Red => 0.0,
        SignalColour::Yellow => 0.5,
        SignalColour::Green | SignalColour::Off => 1.0,
    }
}

/// The colour of the signal that controls a vehicle at `pos` (its map-matched position), if one
/// does, under the frame's `colours`.
pub fn controlling_signal(
    layout: &Layout,
    pos: Option<Position<'_>>,
    colours: &Colours,
) -> Option<SignalColour> {
    let p = pos?;
    match &layout.lane_at(&p).role {
        // With several heads (a shared lane whose movements have their own signals), the most
        // permissive: the vehicle's movement is not known, and it may go if any shows green.
        Role::Incoming { .. } => layout
            .heads_of(p.index)
            .map(|h| colours.of(h.group))
            .max_by_key(|c| permissiveness(*c)),
        Role::Internal { link } => layout.links[*link].group.map(|g| colours.of(g)),
        Role::Outgoing | Role::Other { .. } => None,
    }
}

/// Red < yellow < green; a head switched off lets traffic go as a green one does.
fn permissiveness(c: SignalColour) -> u8 {
    match c {
        SignalColour::Red => 0,
        SignalColour::Yellow => 1,
        SignalColour::Green | SignalColour::Off => 2,
    }
}

/// Yaw rate (rad/s) from the yaw one frame (Δt) earlier, if the vehicle was seen then.
pub fn yaw_rate(yaw: f64, previous: Option<f64>) -> f64 {
    previous.map_or(0.0, |p| wrap_angle(yaw - p) / DT)
}

/// One row of X4, not normalised; `pos` is `layout.locate(..)` of `v`, `previous_yaw` its yaw
/// in the scene's previous frame.
pub fn state_row(
    layout: &Layout,
    v: &Vehicle,
    pos: Option<Position<'_>>,
    previous_yaw: Option<f64>,
    colours: &Colours,
) -> X4Row {
    let [cx, cy] = layout.centre();
    X4Row {
        x: (v.x - cx) as f32,
        y: (v.y - cy) as f32,
        cos_yaw: v.yaw.cos() as f32,
        sin_yaw: v.yaw.sin() as f32,
        speed: v.speed as f32,
        accel: v.accel as f32,
        yaw_rate: yaw_rate(v.yaw, previous_yaw) as f32,
        signal: controlling_signal(layout, pos, colours).map_or(1.0, signal_value),
    }
}

/// Per-feature mean and standard deviation of X4 on the training split; stored with the model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Normalizer {
    pub mean: Vec<f32>,
    pub std: Vec<f32>,
}

impl Normalizer {
    /// The identity (mean 0, std 1).
    pub fn identity() -> Self {
        Self {
            mean: vec![0.0; STATE_FEATURES],
            std: vec![1.0; STATE_FEATURES],
        }
    }

    /// Fits on rows of X4 (computed in f64; a constant feature gets std 1, not 0).
    pub fn fit<'a>(rows: impl IntoIterator<Item = &'a [f32; STATE_FEATURES]>) -> Self {
        let (mut n, mut sum, mut sq) = (0usize, [0f64; STATE_FEATURES], [0f64; STATE_FEATURES]);
        for r in rows {
            n += 1;
            for k in 0..STATE_FEATURES {
                sum[k] += r[k] as f64;
                sq[k] += (r[k] as f64).powi(2);
            }
        }
        let n = n.max(1) as f64;
        let mean: Vec<f64> = sum.iter().map(|s| s / n).collect();
        let std = sq
            .iter()
            .zip(&mean)
            .map(|(q, m)| {
                let var = (q / n - m * m).max(0.0);
                if var > 1e-12 { var.sqrt() as f32 } else { 1.0 }
            })
            .collect();
        Self {
            mean: mean.into_iter().map(|m| m as f32).collect(),
            std,
        }
    }

    pub fn check(&self) -> Result<(), FeatureError> {
        if self.mean.len() != STATE_FEATURES || self.std.len() != STATE_FEATURES {
            return Err(FeatureError::Normaliser {
                got: self.mean.len().min(self.std.len()),
                want: STATE_FEATURES,
            });
        }
        Ok(())
    }

    pub fn apply(&self, row: &mut [f32]) {
        for (k, v) in row.iter_mut().enumerate() {
            *v = (*v - self.mean[k]) / self.std[k];
        }
    }

    pub fn invert(&self, row: &mut [f32]) {
        for (k, v) in row.iter_mut().enumerate() {
            *v = *v * self.std[k] + self.mean[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::map::layout::tests::shipped;

    #[test]
    fn yaw_rate_wraps_and_is_zero_without_a_previous_frame() {
        use std::f64::consts::PI;
        assert_eq!(yaw_rate(1.0, None), 0.0);
        assert!((yaw_rate(-PI + 0.01, Some(PI - 0.01)) - 0.02 / DT).abs() < 1e-9);
        assert!((yaw_rate(0.0, Some(0.1)) + 0.1 / DT).abs() < 1e-9);
    }

    #[test]
    fn a_row_by_name_sits_in_the_columns_its_names_give() {
        let row = X4Row {
            x: 1.0,
            y: 2.0,
            cos_yaw: 0.6,
            sin_yaw: 0.8,
            speed: 5.0,
            accel: 6.0,
            yaw_rate: 7.0,
            signal: 0.5,
        };
        let a = row.to_array();
        let at = |name: &str| a[STATE_NAMES.iter().position(|n| *n == name).unwrap()];
        assert_eq!(
            [at("x"), at("y"), at("cos_yaw"), at("sin_yaw")],
            [1.0, 2.0, 0.6, 0.8]
        );
        assert_eq!(
            [at("speed"), at("accel"), at("yaw_rate"), at("signal")],
            [5.0, 6.0, 7.0, 0.5]
        );
        assert_eq!(X4Row::from_array(a), row);
        assert!((row.yaw() - 0.8f32.atan2(0.6)).abs() < 1e-7);
    }

    #[test]
    fn normalisation_round_trip() {
        let rows = [
            [1.0, 2.0, 1.0, 0.0, 5.0, -1.0, 0.5, 1.0],
            [3.0, 6.0, 0.0, 1.0, 7.0, 1.0, -0.5, 1.0],
        ];
        let n = Normalizer::fit(rows.iter());
        assert_eq!(n.mean[0], 2.0);
        assert_eq!(n.std[1], 2.0);
        assert_eq!(n.std[7], 1.0, "constant feature: the signal");
        let mut r = rows[1];
        n.apply(&mut r);
        assert_eq!(r[0], 1.0);
        assert_eq!(r[4], 1.0);
        n.invert(&mut r);
        assert_eq!(r, rows[1]);
        assert!(
            Normalizer {
                mean: vec![0.0; 3],
                std: vec![1.0; 3]
            }
            .check()
            .is_err()
        );
        let json = serde_json::to_string(&n).unwrap();
        assert_eq!(serde_json::from_str::<Normalizer>(&json).unwrap(), n);
    }

    #[test]
    fn the_controlling_signal() {
        let l = shipped(1.0);
        let s = l.colours(
            &[
                ("ns".to_owned(), SignalColour::Red),
                ("ew".to_owned(), SignalColour::Green),
            ]
            .into(),
        );
        let mut v = vehicle("v");
        (v.x, v.y, v.yaw) = (-4.8, 30.0, -std::f64::consts::FRAC_PI_2);
        assert_eq!(
            state_row(&l, &v, l.locate(v.x, v.y, v.yaw), None, &s).signal,
            0.0,
            "N2C under the red north–south group"
        );
        (v.x, v.y, v.yaw) = (-30.0, -4.8, 0.0);
        assert_eq!(
            state_row(&l, &v, l.locate(v.x, v.y, v.yaw), None, &s).signal,
            1.0,
            "W2C under green"
        );
        (v.x, v.y, v.yaw) = (4.8, 30.0, std::f64::consts::FRAC_PI_2);
        assert_eq!(
            controlling_signal(&l, l.locate(v.x, v.y, v.yaw), &s),
            None,
            "leaving northwards"
        );
    }
}
