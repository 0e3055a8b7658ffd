//! Multimodality (paper §IV-C2): at a lane that allows going straight and turning, do the K
//! samples cover both the movement the vehicle took and the other one?
//!
//! Cases: a vehicle map-matched at t to an incoming lane whose movements are straight plus one
//! turn (our L2 {F, L} and L3 {F, R} lanes), that is in the junction at t + T_p (it commits to a
//! movement within the horizon), and whose recorded movement is one of the two. A sample's
//! movement is read from its yaw change over the horizon: more than [`TURN_DEG`] to the left
//! is a left turn, to the right a right turn, less either way straight.

use serde::{Deserialize, Serialize};

use super::metrics::Sampled;
use crate::map::Layout;
use crate::map::layout::Role;
use crate::scene::{Movement, Vehicle, wrap_angle};

/// Yaw change (degrees) over the horizon that counts as turning.
pub const TURN_DEG: f64 = 10.0;

/// If `now` is a case — on a straight-or-turn lane, in the junction by `later`, taking one
/// of the lane's two movements — the movement it took and the turn the lane allows besides
/// straight.
pub fn case(layout: &Layout, now: &Vehicle, later: &Vehicle) -> Option<(Movement, Movement)> {
    let pos = layout.locate(now.x, now.y, now.yaw)?;
    let Role::Incoming { movements, .. } = &layout.lane_at(&pos).role else {
        return None;
    };
    let turn = match (movements.len(), movements.contains(&Movement::Straight)) {
        (2, true) => *movements.iter().find(|m| **m != Movement::Straight)?,
        _ => return None,
    };
    let in_junction = layout
        .locate(later.x, later.y, later.yaw)
        .is_some_and(|p| matches!(layout.lane_at(&p).role, Role::Internal { .. }));
    let took = now.movement?;
    (in_junction && (took == Movement::Straight || took == turn)).then_some((took, turn))
}

/// A sample's movement from its yaw change.
pub fn movement_of(yaw_now: f64, s: &Sampled) -> Movement {
    let d = wrap_angle(s.yaw.last().copied().unwrap_or(yaw_now) - yaw_now).to_degrees();
    if d > TURN_DEG {
        Movement::Left
    } else if d < -TURN_DEG {
        Movement::Right
    } else {
        Movement::Straight
    }
}

/// Counts over the cases.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Coverage {
    pub cases: usize,
    /// Samples include the movement taken.
    pub taken: usize,
    /// Samples include both the movement taken and the lane's other one.
    pub both: usize,
}

impl Coverage {
    pub fn add(&mut self, took: Movement, turn: Movement, yaw_now: f64, samples: &[Sampled]) {
        let other = if took == Movement::Straight {
            turn
        } else {
            Movement::Straight
        };
        let moves: Vec<Movement> = samples.iter().map(|s| movement_of(yaw_now, s)).collect();
        self.cases += 1;
        let has_taken = moves.contains(&took);
        self.taken += usize::from(has_taken);
        self.both += usize::from(has_taken && moves.contains(&other));
    }

    pub fn merge(&mut self, o: &Coverage) {
        self.cases += o.cases;
        self.taken += o.taken;
        self.both += o.both;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(yaw_end: f64) -> Sampled {
        Sampled {
            speed: vec![5.0],
            yaw: vec![yaw_end],
            xy: vec![(0.0, 0.0)],
        }
    }

    #[test]
    fn sample_movements_from_the_yaw_change() {
        assert_eq!(movement_of(0.0, &s(0.5)), Movement::Left);
        assert_eq!(movement_of(0.0, &s(-0.5)), Movement::Right);
        assert_eq!(movement_of(0.0, &s(0.1)), Movement::Straight);
        // Across ±180°: from 179° to −171° is 10°+ to the left.
        assert_eq!(
            movement_of(179f64.to_radians(), &s(-170f64.to_radians())),
            Movement::Left
        );
    }

    #[test]
    fn coverage_needs_both_movements() {
        let mut c = Coverage::default();
        c.add(Movement::Left, Movement::Left, 0.0, &[s(0.5), s(0.0)]);
        c.add(Movement::Left, Movement::Left, 0.0, &[s(0.5), s(0.6)]);
        c.add(Movement::Straight, Movement::Right, 0.0, &[s(0.5), s(0.6)]);
        assert_eq!(
            c,
            Coverage {
                cases: 3,
                taken: 2,
                both: 1
            }
        );
    }
}
