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

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    #[test]
    fn straight_line_and_a_quarter_turn() {
        let p = integrate(1.0, 2.0, &[5.0, 5.0], &[0.0, 0.0]);
        assert!((p[0].0 - 2.0).abs() < 1e-9 && (p[1].0 - 3.0).abs() < 1e-9);
        assert!((p[1].1 - 2.0).abs() < 1e-9);
        let p = integrate(0.0, 0.0, &[10.0], &[FRAC_PI_2]);
        assert!(p[0].0.abs() < 1e-6 && (p[0].1 - 2.0).abs() < 1e-6);
    }
}
