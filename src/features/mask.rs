//! The mask M^t of eq. 6 (paper Fig. 4): the cells a predicted vehicle must attend to.
//!
//! From the vehicle's map-matched position (its length L, arc length s of its centre):
//!
//! 1. **On an incoming lane**: the lane from its rear (s − L/2) up to the stop line — the road
//!    ahead and the vehicle ahead on it —, the stop line, its signal head and the crosswalk over
//!    its approach. Then, for every movement its lane allows whose signal shows **green** (free
//!    right turns always), that movement's attention set ([`Link::attend`]): its path through
//!    the junction, the first 20 m of its exit lane, the last 40 m and the paths of every
//!    conflicting movement that may have green at the same time (oncoming traffic for a left
//!    turn, the cross street's traffic for a right merge), and the crosswalks it crosses. With
//!    red or yellow ahead it attends only to what is in front of it up to the stop line.
//! 2. **In the junction**, on the path of one movement: the rest of that path (from its rear
//!    on) and the movement's attention set, whatever the light (it is committed).
//! 3. **On an outgoing lane**: that lane from its rear on.
//! 4. **Not matched** to any lane: a corridor 30 m ahead of its front, 7 m wide, along its yaw.
//!
//! So with green ahead a vehicle ignores what is behind it and the lanes beside it; a
//! left-turner sees the oncoming lanes; a vehicle approaching a crosswalk sees it.
//!
//! [`Link::attend`]: crate::map::layout::Link::attend

use std::collections::BTreeMap;

use crate::map::layout::{Layout, Position, Role};
use crate::scene::{SignalColour, Vehicle};

/// The corridor of rule 4, m.
const CORRIDOR_AHEAD: f64 = 30.0;
const CORRIDOR_WIDTH: f64 = 7.0;

/// M for `v` at `pos` (its map-matched position, `layout.locate(..)`) under the signal colours
/// `signals`: `[H, W]`, 1 = attend, 0 = masked.
pub fn mask(
    layout: &Layout,
    v: &Vehicle,
    pos: Option<Position<'_>>,
    signals: &BTreeMap<String, SignalColour>,
) -> Vec<f32> {
    let mut m = MaskBuffer::new(layout.grid.len());
    mask_into(layout, v, pos, signals, &mut m);
    (0..layout.grid.len())
        .map(|c| if m.attended(c) { 1.0 } else { 0.0 })
        .collect()
}

/// M as a set of cells that one buffer holds for vehicle after vehicle without being cleared:
/// a cell is attended when its stamp is the current one, and each new mask takes a new stamp.
/// (The batch builder makes one mask per vehicle and frame; clearing a 10 000-cell map each
/// time cost more than setting the attended cells.)
#[derive(Debug, Clone)]
pub struct MaskBuffer {
    stamps: Vec<u32>,
    stamp: u32,
}

impl MaskBuffer {
    pub fn new(cells: usize) -> Self {
        Self {
            stamps: vec![0; cells],
            stamp: 0,
        }
    }

    /// Empties the mask.
    fn clear(&mut self) {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // After 2³² masks the stamps wrap: start afresh.
            self.stamps.fill(0);
            self.stamp = 1;
        }
    }

    fn set(&mut self, cell: usize) {
        self.stamps[cell] = self.stamp;
    }

    /// Whether `cell` is attended (M = 1).
    pub fn attended(&self, cell: usize) -> bool {
        self.stamps[cell] == self.stamp
    }
}

/// [`mask`] into `m`, replacing what it held.
pub fn mask_into(
    layout: &Layout,
    v: &Vehicle,
    pos: Option<Position<'_>>,
    signals: &BTreeMap<String, SignalColour>,
    m: &mut MaskBuffer,
) {
    assert_eq!(
        m.stamps.len(),
        layout.grid.len(),
        "a buffer of the grid's size"
    );
    m.clear();
    let mut set = |cells: &mut dyn Iterator<Item = usize>| {
        for c in cells {
            m.set(c);
        }
    };
    let rear = |s: f64| (s - 0.5 * v.length) as f32;
    match pos {
        Some(p) => {
            let strip = &layout.lanes[p.lane];
            let from = rear(p.s);
            set(&mut strip
                .cells
                .iter()
                .filter(|(_, s)| *s >= from)
                .map(|(c, _)| *c));
            match &layout.roles[p.lane] {
                Role::Incoming { edge, .. } => {
                    if let Some(cells) = layout.stop_lines.get(p.lane) {
                        set(&mut cells.iter().copied());
                    }
                    if let Some(h) = layout.head_of(p.lane) {
                        set(&mut h.cells.iter().copied());
                    }
                    for cw in layout.crosswalks_over(edge) {
                        set(&mut cw.cells.iter().map(|(c, _)| *c));
                    }
                    for link in layout.links_from(p.lane) {
                        if layout.link_colour(link, signals) == SignalColour::Green {
                            set(&mut link.attend.iter().copied());
                        }
                    }
                }
                Role::Internal { link } => {
                    let link = &layout.links[link];
                    let here = link.path.iter().position(|l| l == p.lane).unwrap_or(0);
                    for l in &link.path[here + 1..] {
                        set(&mut layout.lanes[l].cells.iter().map(|(c, _)| *c));
                    }
                    set(&mut link.attend.iter().copied());
                }
                Role::Outgoing => {}
            }
        }
        None => {
            let centre = 0.5 * (CORRIDOR_AHEAD + 0.5 * v.length) - 0.5 * v.length;
            let (x, y) = (v.x + centre * v.yaw.cos(), v.y + centre * v.yaw.sin());
            let len = CORRIDOR_AHEAD + v.length;
            set(&mut layout
                .grid
                .oriented_box_cells(x, y, v.yaw, len, CORRIDOR_WIDTH)
                .into_iter());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::map::layout::tests::shipped;
    use crate::scene::Movement;
    use std::f64::consts::FRAC_PI_2;

    fn at(x: f64, y: f64, yaw: f64) -> Vehicle {
        Vehicle {
            x,
            y,
            yaw,
            // What the mask may not use: make it wrong on purpose.
            lane: "nowhere".into(),
            movement: Movement::Right,
            ..vehicle("v")
        }
    }

    fn signals(ns: SignalColour) -> BTreeMap<String, SignalColour> {
        let ew = if ns == SignalColour::Green {
            SignalColour::Red
        } else {
            SignalColour::Green
        };
        [("ns".to_owned(), ns), ("ew".to_owned(), ew)].into()
    }

    fn mask_of(l: &Layout, v: &Vehicle, s: &BTreeMap<String, SignalColour>) -> Vec<f32> {
        mask(l, v, l.locate(v.x, v.y, v.yaw), s)
    }

    fn on(l: &Layout, m: &[f32], x: f64, y: f64) -> bool {
        m[l.grid.index_of(x, y).unwrap()] > 0.0
    }

    const SOUTH: f64 = -FRAC_PI_2;
    const NORTH: f64 = FRAC_PI_2;

    #[test]
    fn a_left_turner_attends_the_oncoming_lanes() {
        let l = shipped(1.0);
        // N2C lane 3 (L2, straight + left), 25 m before the junction, green.
        let m = mask_of(&l, &at(-1.6, 40.0, SOUTH), &signals(SignalColour::Green));
        // Oncoming S2C lanes, 20 m south of the junction.
        assert!(on(&l, &m, 1.6, -30.0) && on(&l, &m, 4.8, -30.0) && on(&l, &m, 8.0, -30.0));
        // Its own lane ahead, not behind.
        assert!(on(&l, &m, -1.6, 30.0) && !on(&l, &m, -1.6, 47.0));
    }

    #[test]
    fn with_green_ahead_it_ignores_the_lanes_behind_and_beside() {
        let l = shipped(1.0);
        // N2C lane 2 (L1, straight only).
        let m = mask_of(&l, &at(-4.8, 30.0, SOUTH), &signals(SignalColour::Green));
        assert!(!on(&l, &m, -4.8, 40.0), "behind");
        assert!(!on(&l, &m, -8.0, 30.0) && !on(&l, &m, -1.6, 30.0), "beside");
        // Ahead through the junction to the exit.
        assert!(on(&l, &m, -4.8, 20.0) && on(&l, &m, -4.8, 0.0) && on(&l, &m, -4.8, -20.0));
        // The east–west approaches are red: not attended.
        assert!(!on(&l, &m, -30.0, -4.8) && !on(&l, &m, 30.0, 4.8));
    }

    #[test]
    fn with_red_ahead_only_up_to_the_stop_line() {
        let l = shipped(1.0);
        let m = mask_of(&l, &at(-4.8, 30.0, SOUTH), &signals(SignalColour::Red));
        assert!(on(&l, &m, -4.8, 20.0), "lane ahead");
        assert!(on(&l, &m, -4.8, 12.0), "the crosswalk in front");
        assert!(
            !on(&l, &m, -4.8, 0.0) && !on(&l, &m, -4.8, -20.0),
            "beyond the line"
        );
    }

    #[test]
    fn a_vehicle_approaching_a_crosswalk_attends_it() {
        let l = shipped(1.0);
        for colour in [SignalColour::Green, SignalColour::Red] {
            let m = mask_of(&l, &at(-8.0, 25.0, SOUTH), &signals(colour));
            // The whole north crosswalk, also its far end over the outgoing lanes.
            assert!(
                on(&l, &m, -8.0, 11.6) && on(&l, &m, 8.0, 11.6),
                "{colour:?}"
            );
        }
        // A right-turner from N2C lane 1 also sees the west crosswalk it will cross.
        let m = mask_of(&l, &at(-8.0, 25.0, SOUTH), &signals(SignalColour::Red));
        assert!(on(&l, &m, -11.6, -8.0));
    }

    #[test]
    fn outside_any_lane_a_corridor_ahead() {
        let l = shipped(1.0);
        let m = mask_of(&l, &at(30.0, 30.0, NORTH), &signals(SignalColour::Green));
        assert!(on(&l, &m, 30.0, 45.0) && !on(&l, &m, 30.0, 20.0));
        assert!(m.iter().filter(|c| **c > 0.0).count() > 100);
    }
}
