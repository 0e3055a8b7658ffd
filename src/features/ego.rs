//! Egocentric input (the paper's stated future work, issue 18): every raster and X4 in the
//! predicted vehicle's own frame — centred on its current position, its current heading up —
//! instead of the map's (allocentric: north up, positions from the junction).
//!
//! A window has the map grid's size and cells (H = W), so the network is the same; only what
//! the cells hold differs. Row 0 is ahead of the vehicle, column 0 on its left, the vehicle's
//! centre at the window's centre. Cells outside the map's area of interest are empty, as beyond
//! the edge of an allocentric raster.
//!
//! - **X1** (per vehicle now, no longer per map): each window cell takes the map cell under its
//!   centre (nearest neighbour). The per-map cache then holds the map's raster, from which each
//!   vehicle's window is taken, and CNN1 runs per vehicle.
//! - **X̂2, X3**: drawn on the map grid exactly as allocentric input is (one code path, one
//!   mask), then each non-zero cell is carried into the window at four sub-points
//!   (±¼ cell): a lattice of half a cell leaves no window cell that a drawn region covers
//!   without a sample inside, whatever the angle. Where several cells land on one window cell
//!   the largest value wins — the classes' values rise with the order they are drawn in
//!   (lights < pedestrians < vehicles), so that is the allocentric covering rule.
//! - **X4**: position relative to the current one in the vehicle's frame (forward, left), yaw
//!   relative to the current yaw; speed, acceleration, yaw rate and signal as they are.
//!
//! A rigid motion of map and scene together (translation and rotation) moves every input only
//! by the map grid's quantisation (tested), where allocentric input changes with any rotation.

use serde::{Deserialize, Serialize};

use crate::map::grid::Grid;
use crate::scene::Vehicle;

use super::state::X4Row;

/// The frame the model's inputs are in; a model's configuration says which it was trained on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum InputFrame {
    /// The map's: north up, positions from the junction (the paper's).
    #[default]
    Allocentric,
    /// The predicted vehicle's: centred on it, its heading up.
    Egocentric,
}

impl std::fmt::Display for InputFrame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Allocentric => "allocentric",
            Self::Egocentric => "egocentric",
        })
    }
}

/// A vehicle's current pose: the origin and axes of its egocentric window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    x: f64,
    y: f64,
    yaw: f64,
    cos: f64,
    sin: f64,
}

impl Pose {
    pub fn of(v: &Vehicle) -> Self {
        Self {
            x: v.x,
            y: v.y,
            yaw: v.yaw,
            cos: v.yaw.cos(),
            sin: v.yaw.sin(),
        }
    }

    /// rad
    pub fn yaw(&self) -> f64 {
        self.yaw
    }

    /// A map point in the vehicle's frame: (forward, left), m.
    pub fn local(&self, x: f64, y: f64) -> [f64; 2] {
        let (dx, dy) = (x - self.x, y - self.y);
        [dx * self.cos + dy * self.sin, dy * self.cos - dx * self.sin]
    }

    /// A map point on the window's plane: (right, forward), m — the coordinates of a grid
    /// centred at 0 whose up is the heading.
    fn image(&self, x: f64, y: f64) -> [f64; 2] {
        let [f, l] = self.local(x, y);
        [-l, f]
    }

    /// The map point at window coordinates (right `u`, forward `w`).
    fn map_point(&self, u: f64, w: f64) -> [f64; 2] {
        [
            self.x + w * self.cos + u * self.sin,
            self.y + w * self.sin - u * self.cos,
        ]
    }

    /// An X4 row (as [`super::state::state_row`] makes it, of `v`) in this pose's frame.
    pub fn row(&self, v: &Vehicle, row: X4Row) -> X4Row {
        let [f, l] = self.local(v.x, v.y);
        let (c, s) = (v.yaw.cos(), v.yaw.sin());
        X4Row {
            x: f as f32,
            y: l as f32,
            cos_yaw: (c * self.cos + s * self.sin) as f32,
            sin_yaw: (s * self.cos - c * self.sin) as f32,
            ..row
        }
    }
}

/// A vehicle's window over a map grid.
#[derive(Debug, Clone, Copy)]
pub struct Window {
    pose: Pose,
    map: Grid,
    /// The window's own grid, centred at 0 on the (right, forward) plane.
    grid: Grid,
}

impl Window {
    pub fn new(map: Grid, pose: Pose) -> Self {
        let size = map.cells as f64 * map.resolution;
        let grid = Grid {
            x0: -0.5 * size,
            y0: -0.5 * size,
            resolution: map.resolution,
            cells: map.cells,
        };
        Self { pose, map, grid }
    }

    /// The window of a dense map raster `[H · W]` (X1): each window cell takes the map cell
    /// under its centre; the non-zero cells, ascending.
    pub fn sample(&self, dense: &[f32]) -> Vec<(usize, f32)> {
        debug_assert_eq!(dense.len(), self.map.len());
        let n = self.grid.cells;
        let mut out = Vec::with_capacity(dense.len() / 2);
        for row in 0..n {
            for col in 0..n {
                let [u, w] = self.grid.centre(row, col);
                let [x, y] = self.pose.map_point(u, w);
                if let Some(c) = self.map.index_of(x, y) {
                    let v = dense[c];
                    if v != 0.0 {
                        out.push((row * n + col, v));
                    }
                }
            }
        }
        out
    }

    /// A plane drawn on the map grid (its non-zero cells) carried into the window: each cell
    /// at its four sub-points, the largest value per window cell; ascending.
    pub fn carry(&self, cells: impl IntoIterator<Item = (usize, f32)>) -> Vec<(usize, f32)> {
        let q = 0.25 * self.map.resolution;
        // The sub-points' offsets from a cell's centre, on the window's plane.
        let offsets = [(q, q), (q, -q), (-q, q), (-q, -q)].map(|(dx, dy)| {
            let [u, w] = self.pose.image(self.pose.x + dx, self.pose.y + dy);
            [u, w]
        });
        let n = self.map.cells;
        super::writes::with(self.grid.len(), |s| {
            for (c, v) in cells {
                let [x, y] = self.map.centre(c / n, c % n);
                let [u, w] = self.pose.image(x, y);
                for [du, dw] in offsets {
                    if let Some(e) = self.grid.index_of(u + du, w + dw) {
                        s.put_max(e, v);
                    }
                }
            }
            s.take()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;

    fn pose(x: f64, y: f64, yaw: f64) -> Pose {
        Pose::of(&Vehicle {
            x,
            y,
            yaw,
            ..vehicle("v")
        })
    }

    #[test]
    fn the_window_puts_the_heading_up_and_the_left_on_the_left() {
        let p = pose(10.0, -5.0, std::f64::consts::FRAC_PI_2); // facing north
        // 3 m north of it is 3 m ahead; 2 m west is 2 m to its left.
        let [f, l] = p.local(10.0, -2.0);
        assert!((f - 3.0).abs() < 1e-12 && l.abs() < 1e-12);
        let [f, l] = p.local(8.0, -5.0);
        assert!(f.abs() < 1e-12 && (l - 2.0).abs() < 1e-12);
        let map = Grid::centred(0.0, 0.0, 40.0, 1.0).unwrap();
        let w = Window::new(map, pose(0.0, 0.0, 0.0)); // facing east
        // A map cell 10 m east of the vehicle lands 10 m above the window's centre.
        let east = map.index_of(10.5, 0.5).unwrap();
        let got = w.carry([(east, 1.0)]);
        let n = map.cells;
        assert!(!got.is_empty());
        for (c, _) in &got {
            let [u, fw] = w.grid.centre(c / n, c % n);
            assert!(u.abs() <= 1.0 && (fw - 10.5).abs() <= 1.0, "({u}, {fw})");
        }
        let [f, l] = pose(1.0, 1.0, 0.3).local(
            1.0 + 2.0 * (0.3f64).cos() - 1.0 * (0.3f64).sin(),
            1.0 + 2.0 * (0.3f64).sin() + 1.0 * (0.3f64).cos(),
        );
        assert!((f - 2.0).abs() < 1e-12 && (l - 1.0).abs() < 1e-12);
    }

    /// A filled box carried into a window at any angle has no holes: every window cell whose
    /// centre lies well inside the box's image is set.
    #[test]
    fn a_carried_region_has_no_holes_at_any_angle() {
        let map = Grid::centred(0.0, 0.0, 60.0, 1.0).unwrap();
        let n = map.cells;
        // A 12 m × 8 m block of map cells around (5, 3).
        let block: Vec<(usize, f32)> = (0..map.len())
            .filter(|&c| {
                let [x, y] = map.centre(c / n, c % n);
                (x - 5.0).abs() < 6.0 && (y - 3.0).abs() < 4.0
            })
            .map(|c| (c, 0.5))
            .collect();
        for deg in [0.0, 13.0, 30.0, 45.0, 71.0, 90.0, 137.0, -100.0] {
            let p = pose(-2.0, 1.5, f64::to_radians(deg));
            let w = Window::new(map, p);
            let got: std::collections::HashSet<usize> = w
                .carry(block.iter().copied())
                .into_iter()
                .map(|(c, _)| c)
                .collect();
            for row in 0..n {
                for col in 0..n {
                    let [u, fw] = w.grid.centre(row, col);
                    let [x, y] = p.map_point(u, fw);
                    // 0.75 m inside the block's edge (its cells' edges at ±6, ±4).
                    if (x - 5.0).abs() < 6.0 - 0.75 && (y - 3.0).abs() < 4.0 - 0.75 {
                        assert!(
                            got.contains(&(row * n + col)),
                            "{deg}°: hole at ({x:.2}, {y:.2})"
                        );
                    }
                }
            }
            // And it is not spread further than a cell beyond the block.
            for c in &got {
                let [u, fw] = w.grid.centre(c / n, c % n);
                let [x, y] = p.map_point(u, fw);
                assert!((x - 5.0).abs() < 6.0 + 1.5 && (y - 3.0).abs() < 4.0 + 1.5);
            }
        }
    }

    #[test]
    fn overlapping_cells_keep_the_largest_value_and_sampling_reads_the_map() {
        let map = Grid::centred(0.0, 0.0, 20.0, 1.0).unwrap();
        let w = Window::new(map, pose(0.0, 0.0, 0.4));
        let c = map.index_of(3.5, 2.5).unwrap();
        let got = w.carry([(c, 0.25), (c, 1.0), (c, 0.5)]);
        assert!(got.iter().all(|&(_, v)| v == 1.0));
        // Sampling a map that is 1 everywhere gives 1 wherever the window lies on the map.
        let ones = vec![1.0; map.len()];
        let s = Window::new(map, pose(0.0, 0.0, 0.0)).sample(&ones);
        assert_eq!(s.len(), map.len(), "centred and unrotated: the whole map");
        let off = Window::new(map, pose(10.0, 0.0, 0.0)).sample(&ones);
        assert_eq!(
            off.len(),
            map.len() / 2,
            "half the window beyond the map's edge"
        );
        assert!(off.is_sorted_by(|a, b| a.0 < b.0));
    }

    #[test]
    fn an_egocentric_row_is_relative_to_the_current_pose() {
        let now = Vehicle {
            x: 3.0,
            y: 4.0,
            yaw: 1.0,
            ..vehicle("v")
        };
        let p = Pose::of(&now);
        let row = X4Row {
            x: 99.0,
            y: 99.0,
            cos_yaw: 0.0,
            sin_yaw: 0.0,
            speed: 5.0,
            accel: 1.0,
            yaw_rate: 0.2,
            signal: 0.5,
        };
        let r = p.row(&now, row);
        assert!(r.x.abs() < 1e-6 && r.y.abs() < 1e-6);
        assert!((r.cos_yaw - 1.0).abs() < 1e-6 && r.sin_yaw.abs() < 1e-6);
        assert_eq!(
            (r.speed, r.accel, r.yaw_rate, r.signal),
            (5.0, 1.0, 0.2, 0.5)
        );
        // 2 m behind it, turned 0.1 rad to the right of its heading now.
        let before = Vehicle {
            x: 3.0 - 2.0 * 1f64.cos(),
            y: 4.0 - 2.0 * 1f64.sin(),
            yaw: 0.9,
            ..vehicle("v")
        };
        let r = p.row(&before, row);
        assert!((r.x + 2.0).abs() < 1e-6 && r.y.abs() < 1e-6);
        assert!((r.sin_yaw - (-0.1f32).sin()).abs() < 1e-6);
    }
}
