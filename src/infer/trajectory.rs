//! Positions from predicted speed and yaw.

use crate::scene::DT;

/// Integrates `(speed, yaw)` per future frame from the current position, the way SUMO moves a
/// vehicle (its default Euler update: the new speed over the step, along the new heading):
/// `p_k = p_{k−1} + v_k · Δt · (cos θ_k, sin θ_k)`. Returns one `(x, y)` per frame.
pub fn integrate(x: f64, y: f64, speed: &[f32], yaw: &[f32]) -> Vec<(f64, f64)> {
    let mut p = (x, y);
    speed
        .iter()
        .zip(yaw)
        .map(|(&v, &th)| {
            p = step(p, v, heading(th));
            p
        })
        .collect()
}

/// `(sin θ, cos θ)` of a predicted yaw, as [`integrate`] and the answer's statistics use it.
pub fn heading(yaw: f32) -> (f64, f64) {
    (yaw as f64).sin_cos()
}

/// One frame of [`integrate`]: from `p`, at `speed` for Δt along the heading `(sin, cos)`.
pub fn step(p: (f64, f64), speed: f32, (sin, cos): (f64, f64)) -> (f64, f64) {
    (p.0 + speed as f64 * DT * cos, p.1 + speed as f64 * DT * sin)
}

/// The heading `yaw` (rad) reached after driving `distance` metres from `start`, limited to
/// what a path of curvature at most `max_curvature` (1/m) allows: `|θ − θ₀| ≤ κ · s`. A
/// vehicle turns only as it moves, so one that stands keeps its heading exactly (SUMO's
/// recorded futures keep this bound at 0.35 m⁻¹ in 99.97 % of the frames of vehicles stopped at
/// t on the training maps' training seeds).
pub fn bounded_turn(start: f32, yaw: f32, distance: f32, max_curvature: f32) -> f32 {
    let limit = (max_curvature * distance) as f64;
    let change = crate::scene::wrap_angle((yaw - start) as f64);
    match change.abs() <= limit {
        true => yaw,
        false => crate::scene::wrap_angle(start as f64 + change.signum() * limit) as f32,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    #[test]
    fn a_vehicle_turns_only_as_far_as_it_drives() {
        // Standing: the heading stays.
        assert_eq!(bounded_turn(0.3, 0.5, 0.0, 0.35), 0.3);
        // 1 m at 0.35 1/m: at most 0.35 rad either way, the seam at ±π included.
        assert!((bounded_turn(0.0, 1.0, 1.0, 0.35) - 0.35).abs() < 1e-6);
        assert!((bounded_turn(0.0, -1.0, 1.0, 0.35) + 0.35).abs() < 1e-6);
        let near_pi = std::f32::consts::PI - 0.1;
        let turned = bounded_turn(near_pi, -near_pi, 0.1, 0.35); // 0.2 rad left, across the seam
        assert!((crate::scene::wrap_angle((turned - near_pi) as f64) - 0.035).abs() < 1e-5);
        // Within the bound nothing changes.
        assert_eq!(bounded_turn(0.0, 0.2, 1.0, 0.35), 0.2);
    }

    #[test]
    fn straight_line_and_a_quarter_turn() {
        let p = integrate(1.0, 2.0, &[5.0, 5.0], &[0.0, 0.0]);
        assert!((p[0].0 - 2.0).abs() < 1e-9 && (p[1].0 - 3.0).abs() < 1e-9);
        assert!((p[1].1 - 2.0).abs() < 1e-9);
        let p = integrate(0.0, 0.0, &[10.0], &[FRAC_PI_2]);
        assert!(p[0].0.abs() < 1e-6 && (p[0].1 - 2.0).abs() < 1e-6);
    }
}
