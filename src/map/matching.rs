//! Map matching: the lane a vehicle is on, from what a sensor sees — its position and heading.

use super::grid::{Grid, heading_at, project};
use super::lanes::Lane;
use crate::scene::wrap_angle;

/// How far from a lane's centre line a vehicle may be to be matched to it, m.
fn match_distance(width: f64) -> f64 {
    0.5 * width + 0.5
}

/// A lane as map matching reads it.
#[derive(Debug, Clone)]
struct MatchLane {
    line: Vec<[f64; 2]>,
    /// [`match_distance`].
    reach: f64,
    /// The box within which it can match: its centre line's bounds grown by `reach`.
    lo: [f64; 2],
    hi: [f64; 2],
}

impl MatchLane {
    fn new(lane: &Lane) -> Self {
        let s = &lane.strip;
        let reach = match_distance(s.width);
        let (lo, hi) = s.line.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0] - reach), lo[1].min(p[1] - reach)],
                    [hi[0].max(p[0] + reach), hi[1].max(p[1] + reach)],
                )
            },
        );
        Self {
            line: s.line.clone(),
            reach,
            lo,
            hi,
        }
    }
}

/// The map's lanes as map matching reads them, with the lanes each grid cell can match.
#[derive(Debug, Clone)]
pub struct Matcher {
    /// In the map's lane order.
    lanes: Vec<MatchLane>,
    /// Per grid cell, the lanes (indices, ascending) whose box meets it: the only lanes a
    /// point in the cell can match. `near_start[c]..near_start[c + 1]` of `near`.
    near_start: Vec<u32>,
    near: Vec<u16>,
}

impl Matcher {
    pub fn new(grid: &Grid, lanes: &[Lane]) -> Self {
        let lanes: Vec<MatchLane> = lanes.iter().map(MatchLane::new).collect();
        let (near_start, near) = near_lanes(grid, &lanes);
        Self {
            lanes,
            near_start,
            near,
        }
    }

    /// The lane whose strip holds `(x, y)` and whose direction there is within 45° of `yaw`;
    /// the closest such lane (lateral offset plus 2 m per radian of heading error): its index
    /// and the arc length along it.
    pub fn locate(&self, grid: &Grid, x: f64, y: f64, yaw: f64) -> Option<(usize, f64)> {
        // The lanes that can match a point in its cell: the same lanes, in the same order, as
        // a scan of them all, less those that cannot match.
        match grid.index_of(x, y) {
            Some(c) => {
                let (a, b) = (self.near_start[c] as usize, self.near_start[c + 1] as usize);
                self.locate_among(x, y, yaw, self.near[a..b].iter().map(|&i| i as usize))
            }
            None => self.locate_among(x, y, yaw, 0..self.lanes.len()),
        }
    }

    /// [`locate`](Self::locate) among the lanes `candidates` (indices, ascending).
    fn locate_among(
        &self,
        x: f64,
        y: f64,
        yaw: f64,
        candidates: impl Iterator<Item = usize>,
    ) -> Option<(usize, f64)> {
        let mut best: Option<(f64, usize, f64)> = None;
        for index in candidates {
            let m = &self.lanes[index];
            // A point outside the box is farther than the matching distance from the line.
            if x < m.lo[0] || x > m.hi[0] || y < m.lo[1] || y > m.hi[1] {
                continue;
            }
            let Some((arc, d)) = project(&m.line, [x, y]) else {
                continue;
            };
            if d > m.reach {
                continue;
            }
            let dh = wrap_angle(heading_at(&m.line, arc) - yaw).abs();
            if dh > std::f64::consts::FRAC_PI_4 {
                continue;
            }
            let score = d + 2.0 * dh;
            if best.is_none_or(|(b, _, _)| score < b) {
                best = Some((score, index, arc));
            }
        }
        best.map(|(_, index, arc)| (index, arc))
    }
}

/// For each cell of `grid`, the lanes whose box meets the cell (grown by a millimetre, so a
/// point on a cell's edge finds every lane it could match whichever cell it is filed under).
fn near_lanes(grid: &Grid, lanes: &[MatchLane]) -> (Vec<u32>, Vec<u16>) {
    const SLACK: f64 = 1e-3;
    let mut start = Vec::with_capacity(grid.len() + 1);
    let mut near = Vec::new();
    let r = grid.resolution;
    for row in 0..grid.cells {
        for col in 0..grid.cells {
            start.push(near.len() as u32);
            let [cx, cy] = grid.centre(row, col);
            let (lo, hi) = (
                [cx - 0.5 * r - SLACK, cy - 0.5 * r - SLACK],
                [cx + 0.5 * r + SLACK, cy + 0.5 * r + SLACK],
            );
            near.extend(
                lanes
                    .iter()
                    .enumerate()
                    .filter(|(_, l)| {
                        l.lo[0] <= hi[0] && l.hi[0] >= lo[0] && l.lo[1] <= hi[1] && l.hi[1] >= lo[1]
                    })
                    .map(|(i, _)| u16::try_from(i).expect("fewer than 65 536 lanes")),
            );
        }
    }
    start.push(near.len() as u32);
    (start, near)
}

#[cfg(test)]
mod tests {
    use crate::map::layout::tests::shipped;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn locating_among_the_cells_lanes_is_locating_among_all() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        for res in [1.0, 0.5] {
            let l = shipped(res);
            let m = &l.matcher;
            let mut matched = 0;
            for i in 0..20_000 {
                // On lanes' centre lines (points of them, nudged) and anywhere, grid edges included.
                let (x, y) = if i % 2 == 0 {
                    let s = &l.lanes[i / 2 % l.lanes.len()].strip;
                    let p = s.line[rng.random_range(0..s.line.len())];
                    (
                        p[0] + rng.random_range(-2.0..2.0),
                        p[1] + rng.random_range(-2.0..2.0),
                    )
                } else {
                    (rng.random_range(-60.0..60.0), rng.random_range(-60.0..60.0))
                };
                let yaw = rng.random_range(-4.0..4.0);
                let want = m.locate_among(x, y, yaw, 0..m.lanes.len());
                assert_eq!(m.locate(&l.grid, x, y, yaw), want, "({x}, {y}) at {yaw}");
                matched += usize::from(want.is_some());
            }
            assert!(matched > 2_000, "{matched} matched");
        }
    }
}
