//! Per-vehicle windows: T_h frames of history up to a current frame t, and T_p future frames.
//!
//! A window exists for vehicle v at frame t when v is in the area of interest and not flagged at
//! t and at each of t+1 ..= t+T_p (its labels). Its history is the run of consecutive frames up to
//! t in which v is present, capped at T_h: a vehicle that entered the area less than T_h frames
//! ago still makes windows, with `history_len < T_h` (the feature builder pads them by one
//! documented rule). Frames before the episode's first are never used, so windows never straddle
//! episodes.

use std::collections::BTreeMap;

use crate::scene::Frame;

/// T_h and T_p, in frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct WindowSpec {
    pub history: usize,
    pub future: usize,
}

impl WindowSpec {
    /// The paper's setting at 5 Hz: 2 s of history, 1 s of future.
    pub const DEFAULT: Self = Self {
        history: 10,
        future: 5,
    };
    /// At most 3 s of future (15 frames).
    pub const MAX_FUTURE: usize = 15;

    pub fn new(history: usize, future: usize) -> Result<Self, String> {
        if history == 0 {
            return Err("the history T_h must be at least one frame".into());
        }
        if future == 0 || future > Self::MAX_FUTURE {
            return Err(format!(
                "the future T_p must be 1..={} frames, got {future}",
                Self::MAX_FUTURE
            ));
        }
        Ok(Self { history, future })
    }
}

/// One training / evaluation sample: a vehicle at a current frame.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Window {
    /// Index of the current frame t in the episode.
    pub current: usize,
    pub vehicle: String,
    /// Frames of history available, 1..=T_h (t itself included).
    pub history_len: usize,
}

/// Every window of an episode, ordered by current frame, then vehicle id.
pub fn windows(frames: &[Frame], spec: WindowSpec) -> Vec<Window> {
    // Maximal runs of consecutive frames in which each vehicle is present and not flagged.
    let mut runs: BTreeMap<&str, Vec<(usize, usize)>> = BTreeMap::new();
    for (t, f) in frames.iter().enumerate() {
        for v in f.vehicles.iter().filter(|v| !v.flagged) {
            let r = runs.entry(v.id.as_str()).or_default();
            match r.last_mut() {
                Some((_, end)) if *end == t => *end = t + 1,
                _ => r.push((t, t + 1)),
            }
        }
    }
    let mut out = Vec::new();
    for (id, rs) in runs {
        for (start, end) in rs {
            // t + future must still lie in the run: t <= end - 1 - future.
            for t in start..end.saturating_sub(spec.future) {
                out.push(Window {
                    current: t,
                    vehicle: id.to_owned(),
                    history_len: (t - start + 1).min(spec.history),
                });
            }
        }
    }
    out.sort_by(|a, b| (a.current, &a.vehicle).cmp(&(b.current, &b.vehicle)));
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::scene::{Movement, Vehicle};
    use std::collections::BTreeMap as Map;

    pub(crate) fn vehicle(id: &str) -> Vehicle {
        Vehicle {
            id: id.into(),
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
            speed: 5.0,
            accel: 0.0,
            length: 4.5,
            width: 1.8,
            lane: "N2C_2".into(),
            lane_pos: 10.0,
            movement: Some(Movement::Straight),
            flagged: false,
        }
    }

    /// Frames 0..n where `present(t)` lists the vehicles at t.
    fn frames(n: usize, present: impl Fn(usize) -> Vec<Vehicle>) -> Vec<Frame> {
        (0..n)
            .map(|t| Frame {
                step: t as u32,
                time: t as f64 * 0.2,
                vehicles: present(t),
                pedestrians: vec![],
                signals: Map::new(),
            })
            .collect()
    }

    #[test]
    fn spec_limits() {
        assert!(WindowSpec::new(10, 15).is_ok());
        assert!(WindowSpec::new(10, 16).is_err());
        assert!(WindowSpec::new(0, 5).is_err());
        assert!(WindowSpec::new(10, 0).is_err());
    }

    #[test]
    fn episode_edges_bound_history_and_future() {
        let spec = WindowSpec::new(3, 2).unwrap();
        // "a" is present in all 6 frames: windows at t = 0..=3 (t + 2 <= 5).
        let fs = frames(6, |_| vec![vehicle("a")]);
        let w = windows(&fs, spec);
        assert_eq!(
            w.iter().map(|w| w.current).collect::<Vec<_>>(),
            [0, 1, 2, 3]
        );
        // History is cut at the episode's first frame, then capped at T_h.
        assert_eq!(
            w.iter().map(|w| w.history_len).collect::<Vec<_>>(),
            [1, 2, 3, 3]
        );
    }

    #[test]
    fn gaps_and_flags_end_runs() {
        let spec = WindowSpec::new(4, 1).unwrap();
        // "b" is absent at t = 2; flagged at t = 5.
        let fs = frames(7, |t| {
            let mut b = vehicle("b");
            b.flagged = t == 5;
            if t == 2 { vec![] } else { vec![b] }
        });
        let w = windows(&fs, spec);
        let got: Vec<(usize, usize)> = w.iter().map(|w| (w.current, w.history_len)).collect();
        // Runs [0,2) and [3,5) (t = 5 flagged, t = 6 a run too short for a label).
        assert_eq!(got, [(0, 1), (3, 1)]);
    }

    #[test]
    fn too_short_episode_has_no_windows() {
        let fs = frames(5, |_| vec![vehicle("a")]);
        assert!(windows(&fs, WindowSpec::new(10, 5).unwrap()).is_empty());
        assert_eq!(windows(&fs, WindowSpec::new(10, 4).unwrap()).len(), 1);
    }
}
