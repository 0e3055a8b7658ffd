//! The raster every grid map (X1, X2, X3, masks) is drawn on, and the geometry that fills it.
//!
//! A grid covers the area of interest, a square of `size` metres centred on the junction, with
//! square cells of `resolution` metres. Cells are stored row-major, row 0 at the **top** (largest
//! y), column 0 at the left (smallest x), as an image is: a grid map is `[H, W]` with
//! `H = W = size / resolution`.
//!
//! Resolution: the default 1.0 m gives 100 × 100 cells; a 3.2 m lane is three cells wide and a
//! 4.5 m car about 4.5 × 2 cells. 0.5 m (200 × 200) draws lanes and cars twice as finely but
//! makes every map 4× larger, and the CNNs' cost grows with it (the model issue measured grid
//! 64 training ≈ 2.5× faster than grid 100).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// Lower-left corner, m.
    pub x0: f64,
    pub y0: f64,
    /// Cell edge, m.
    pub resolution: f64,
    /// Cells per side.
    pub cells: usize,
}

impl Grid {
    /// The square of `size` m centred on `(cx, cy)`.
    pub fn centred(cx: f64, cy: f64, size: f64, resolution: f64) -> Result<Self, String> {
        if !(resolution > 0.0 && size >= resolution) {
            return Err(format!(
                "grid resolution {resolution} m does not fit a {size} m area"
            ));
        }
        let cells = (size / resolution).round() as usize;
        Ok(Self {
            x0: cx - 0.5 * cells as f64 * resolution,
            y0: cy - 0.5 * cells as f64 * resolution,
            resolution,
            cells,
        })
    }

    pub fn len(&self) -> usize {
        self.cells * self.cells
    }

    pub fn is_empty(&self) -> bool {
        self.cells == 0
    }

    /// Centre of cell `(row, col)`, m.
    pub fn centre(&self, row: usize, col: usize) -> [f64; 2] {
        [
            self.x0 + (col as f64 + 0.5) * self.resolution,
            self.y0 + (self.cells as f64 - row as f64 - 0.5) * self.resolution,
        ]
    }

    /// The flat index of the cell containing `(x, y)`, if inside.
    pub fn index_of(&self, x: f64, y: f64) -> Option<usize> {
        let col = ((x - self.x0) / self.resolution).floor();
        let row = self.cells as f64 - ((y - self.y0) / self.resolution).floor() - 1.0;
        let n = self.cells as f64;
        (col >= 0.0 && col < n && row >= 0.0 && row < n)
            .then(|| row as usize * self.cells + col as usize)
    }

    /// Flat indices of the cells whose centres lie in the axis-aligned box, clipped to the grid.
    fn cells_in_box(
        &self,
        min: [f64; 2],
        max: [f64; 2],
    ) -> impl Iterator<Item = (usize, [f64; 2])> + '_ {
        let r = self.resolution;
        let n = self.cells as isize;
        let c0 = (((min[0] - self.x0) / r).floor() as isize).clamp(0, n);
        let c1 = (((max[0] - self.x0) / r).ceil() as isize).clamp(0, n);
        let top = self.y0 + n as f64 * r;
        let r0 = (((top - max[1]) / r).floor() as isize).clamp(0, n);
        let r1 = (((top - min[1]) / r).ceil() as isize).clamp(0, n);
        (r0..r1).flat_map(move |row| {
            (c0..c1).map(move |col| {
                let (row, col) = (row as usize, col as usize);
                (row * self.cells + col, self.centre(row, col))
            })
        })
    }

    /// Cells whose centre lies inside the polygon (even-odd rule).
    pub fn polygon_cells(&self, poly: &[[f64; 2]]) -> Vec<usize> {
        let Some((min, max)) = bounds(poly.iter().copied()) else {
            return Vec::new();
        };
        self.cells_in_box(min, max)
            .filter(|(_, p)| point_in_polygon(*p, poly))
            .map(|(i, _)| i)
            .collect()
    }

    /// [`polygon_cells`](Self::polygon_cells) for a convex polygon, by scanlines: a row's
    /// centre line crosses the boundary twice, at `x1 ≤ x2`, and a cell is inside exactly
    /// when `x1 ≤ x < x2` — the even-odd rule's verdict, from the same crossing test and the
    /// same intersection arithmetic, so the cells are identical (tested). Each row costs its
    /// edges once instead of every cell testing every edge: vehicle footprints, drawn for
    /// every vehicle and frame, were ~11 % of a rasterising thread's time the other way.
    /// Ascending (row by row), each cell once.
    pub fn convex_polygon_cells(&self, poly: &[[f64; 2]]) -> Vec<usize> {
        let Some((min, max)) = bounds(poly.iter().copied()) else {
            return Vec::new();
        };
        let r = self.resolution;
        let n = self.cells as isize;
        let c0 = (((min[0] - self.x0) / r).floor() as isize).clamp(0, n) as usize;
        let c1 = (((max[0] - self.x0) / r).ceil() as isize).clamp(0, n) as usize;
        let top = self.y0 + n as f64 * r;
        let r0 = (((top - max[1]) / r).floor() as isize).clamp(0, n) as usize;
        let r1 = (((top - min[1]) / r).ceil() as isize).clamp(0, n) as usize;
        let mut out = Vec::with_capacity((r1 - r0) * (c1 - c0));
        for row in r0..r1 {
            let py = self.centre(row, 0)[1];
            let mut crossings = [0.0; 2];
            let mut k = 0;
            for i in 0..poly.len() {
                let (a, b) = (poly[i], poly[(i + poly.len() - 1) % poly.len()]);
                if (a[1] > py) != (b[1] > py) {
                    if k == 2 {
                        k = 3;
                        break;
                    }
                    crossings[k] = (b[0] - a[0]) * (py - a[1]) / (b[1] - a[1]) + a[0];
                    k += 1;
                }
            }
            match k {
                0 => {}
                2 => {
                    let (x1, x2) = (
                        crossings[0].min(crossings[1]),
                        crossings[0].max(crossings[1]),
                    );
                    out.extend((c0..c1).filter_map(|col| {
                        let px = self.centre(row, col)[0];
                        (x1 <= px && px < x2).then_some(row * self.cells + col)
                    }));
                }
                // Not convex after all: the even-odd rule cell by cell.
                _ => out.extend((c0..c1).filter_map(|col| {
                    point_in_polygon(self.centre(row, col), poly).then_some(row * self.cells + col)
                })),
            }
        }
        out
    }

    /// Cells whose centre lies within `half_width` of the polyline, each with its arc length
    /// along the line (m from the line's start). Cells beyond either end are not included.
    pub fn strip_cells(&self, line: &[[f64; 2]], half_width: f64) -> Vec<(usize, f32)> {
        let Some((min, max)) = bounds(line.iter().copied()) else {
            return Vec::new();
        };
        let pad = [min[0] - half_width, min[1] - half_width];
        let pad_max = [max[0] + half_width, max[1] + half_width];
        self.cells_in_box(pad, pad_max)
            .filter_map(|(i, p)| {
                let (s, d) = project(line, p)?;
                (d <= half_width).then_some((i, s as f32))
            })
            .collect()
    }

    /// Cells covered by a rectangle of `length` × `width` centred at `(x, y)` with heading
    /// `yaw` (a vehicle's footprint), ascending and each once. At least the centre's cell when
    /// it is on the grid, so a small object never vanishes between cell centres.
    pub fn oriented_box_cells(
        &self,
        x: f64,
        y: f64,
        yaw: f64,
        length: f64,
        width: f64,
    ) -> Vec<usize> {
        let (c, s) = (yaw.cos(), yaw.sin());
        let (hl, hw) = (0.5 * length, 0.5 * width);
        let corners = [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
            .map(|(a, b)| [x + a * c - b * s, y + a * s + b * c]);
        let mut out = self.convex_polygon_cells(&corners);
        if out.is_empty()
            && let Some(i) = self.index_of(x, y)
        {
            out.push(i);
        }
        out
    }
}

fn bounds(points: impl Iterator<Item = [f64; 2]>) -> Option<([f64; 2], [f64; 2])> {
    points.fold(None, |acc, p| {
        Some(match acc {
            None => (p, p),
            Some((lo, hi)) => (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            ),
        })
    })
}

pub fn point_in_polygon(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]
        {
            inside = !inside;
        }
    }
    inside
}

/// Projects `p` on the polyline: (arc length of the foot point, distance), or `None` when the
/// foot point lies before the start or past the end.
pub fn project(line: &[[f64; 2]], p: [f64; 2]) -> Option<(f64, f64)> {
    let mut best: Option<(f64, f64)> = None;
    let mut start = 0.0;
    let segments = line.len().saturating_sub(1);
    for (k, w) in line.windows(2).enumerate() {
        let ([ax, ay], [bx, by]) = (w[0], w[1]);
        let (dx, dy) = (bx - ax, by - ay);
        let len2 = dx * dx + dy * dy;
        let len = len2.sqrt();
        if len2 > 0.0 {
            let t = ((p[0] - ax) * dx + (p[1] - ay) * dy) / len2;
            // A small overshoot at inner vertices keeps cells at bends; the ends are strict.
            let lo = if k == 0 { 0.0 } else { -0.5 / len };
            let hi = if k + 1 == segments {
                1.0
            } else {
                1.0 + 0.5 / len
            };
            if (lo..=hi).contains(&t) {
                let t = t.clamp(0.0, 1.0);
                let d = ((ax + t * dx - p[0]).powi(2) + (ay + t * dy - p[1]).powi(2)).sqrt();
                if best.is_none_or(|(_, bd)| d < bd) {
                    best = Some((start + t * len, d));
                }
            }
        }
        start += len;
    }
    best
}

/// Length of a polyline, m.
pub fn polyline_length(line: &[[f64; 2]]) -> f64 {
    line.windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum()
}

/// Heading of the polyline at arc length `s`, radians.
pub fn heading_at(line: &[[f64; 2]], s: f64) -> f64 {
    let mut start = 0.0;
    let mut last = 0.0;
    for w in line.windows(2) {
        let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
        let len = (dx * dx + dy * dy).sqrt();
        last = dy.atan2(dx);
        if s <= start + len {
            return last;
        }
        start += len;
    }
    last
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_and_coordinates() {
        let g = Grid::centred(0.0, 0.0, 100.0, 1.0).unwrap();
        assert_eq!(g.cells, 100);
        assert_eq!(g.centre(0, 0), [-49.5, 49.5]);
        assert_eq!(g.index_of(-49.5, 49.5), Some(0));
        assert_eq!(g.index_of(49.9, -49.9), Some(99 * 100 + 99));
        assert_eq!(g.index_of(50.1, 0.0), None);
        assert_eq!(g.index_of(0.0, -50.1), None);
        assert!(Grid::centred(0.0, 0.0, 100.0, 0.0).is_err());
    }

    /// A north–south lane 3.2 m wide at x = -4.8 (SUMO's N2C_2): cell centres within 1.6 m of
    /// its centre line make it three cells wide at 1 m and seven at 0.5 m,
    /// and the arc length grows southwards.
    #[test]
    fn a_known_lane_lands_on_the_expected_cells() {
        let lane = [[-4.8, 120.0], [-4.8, 13.6]];
        for (res, width_cells) in [(1.0, 3usize), (0.5, 7)] {
            let g = Grid::centred(0.0, 0.0, 100.0, res).unwrap();
            let cells = g.strip_cells(&lane, 1.6);
            let cols: std::collections::BTreeSet<usize> =
                cells.iter().map(|(i, _)| i % g.cells).collect();
            assert_eq!(cols.len(), width_cells, "resolution {res}");
            for &(i, s) in &cells {
                let [x, y] = g.centre(i / g.cells, i % g.cells);
                assert!(
                    (x + 4.8).abs() <= 1.6 && (13.6..=50.0).contains(&y),
                    "({x}, {y})"
                );
                assert!(
                    (s as f64 - (120.0 - y)).abs() < 1e-3,
                    "arc length at y = {y}"
                );
            }
            // From y = 50 down to the stop line at 13.6: 36.4 m of lane inside the grid.
            let rows = cells.len() / width_cells;
            assert!(
                (rows as f64 * res - 36.4).abs() <= res,
                "{rows} rows at {res}"
            );
        }
    }

    #[test]
    fn a_rotated_footprint() {
        let g = Grid::centred(0.0, 0.0, 100.0, 0.5).unwrap();
        let axis = g.oriented_box_cells(0.0, 0.0, 0.0, 4.0, 2.0);
        assert_eq!(axis.len(), 8 * 4);
        let diag = g.oriented_box_cells(10.0, 10.0, std::f64::consts::FRAC_PI_4, 4.0, 2.0);
        // Same area, within the rasterisation error of a tilted edge.
        assert!((diag.len() as i64 - 32).abs() <= 4, "{}", diag.len());
        for i in &diag {
            let [x, y] = g.centre(i / g.cells, i % g.cells);
            let (u, v) = (
                (x - 10.0 + y - 10.0) / 2f64.sqrt(),
                (-(x - 10.0) + y - 10.0) / 2f64.sqrt(),
            );
            assert!(
                u.abs() <= 2.0 && v.abs() <= 1.0,
                "({x}, {y}) outside the box"
            );
        }
        // A tiny object still marks its cell.
        assert_eq!(g.oriented_box_cells(0.1, 0.1, 0.0, 0.1, 0.1).len(), 1);
    }

    #[test]
    fn convex_scanlines_give_the_even_odd_cells() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        for res in [1.0, 0.5] {
            let g = Grid::centred(0.0, 0.0, 100.0, res).unwrap();
            for _ in 0..2000 {
                let (x, y) = (rng.random_range(-55.0..55.0), rng.random_range(-55.0..55.0));
                let yaw = rng.random_range(-4.0..4.0);
                let (l, w) = (rng.random_range(0.1..35.0), rng.random_range(0.1..8.0));
                let (c, s) = (f64::cos(yaw), f64::sin(yaw));
                let corners = [(l, w), (-l, w), (-l, -w), (l, -w)]
                    .map(|(a, b)| [x + 0.5 * (a * c - b * s), y + 0.5 * (a * s + b * c)]);
                assert_eq!(
                    g.convex_polygon_cells(&corners),
                    g.polygon_cells(&corners),
                    "box at ({x}, {y}), yaw {yaw}, {l} × {w}, resolution {res}"
                );
            }
            // Axis-aligned edges through cell centres: the half-open rule decides alike.
            let square = [[0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5], [0.5, -0.5]];
            assert_eq!(g.convex_polygon_cells(&square), g.polygon_cells(&square));
        }
    }

    #[test]
    fn projection_on_a_bent_line() {
        let line = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]];
        let (s, d) = project(&line, [5.0, 1.0]).unwrap();
        assert!((s - 5.0).abs() < 1e-9 && (d - 1.0).abs() < 1e-9);
        let (s, _) = project(&line, [9.0, 5.0]).unwrap();
        assert!((s - 15.0).abs() < 1e-9);
        assert!(project(&line[..2], [-1.0, 0.0]).is_none());
        assert!(project(&line[..2], [10.5, 0.0]).is_none(), "past the end");
        assert!((heading_at(&line, 12.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        assert!(point_in_polygon(
            [1.0, 1.0],
            &[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
        ));
    }
}
