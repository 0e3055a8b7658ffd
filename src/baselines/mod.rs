//! The non-learned predictors of Table I: constant velocity and yaw (the floor every learned
//! model must beat) and IDM car following. Each returns one deterministic future per vehicle
//! as `(speed, yaw)` per frame; positions are integrated from them the same way as for the
//! learned models.

pub mod idm;

use crate::scene::Vehicle;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;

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
