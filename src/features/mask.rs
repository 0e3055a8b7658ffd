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

use crate::map::attention::{Beyond, CellSet, LaneAttention};
use crate::map::layout::{Colours, Layout, Position};
use crate::scene::Vehicle;

/// The corridor of rule 4, m.
const CORRIDOR_AHEAD: f64 = 30.0;
const CORRIDOR_WIDTH: f64 = 7.0;

/// M for `v` at `pos` (its map-matched position, `layout.locate(..)`) under the frame's signal
/// `colours`: `[H, W]`, 1 = attend, 0 = masked.
pub fn mask(
    layout: &Layout,
    v: &Vehicle,
    pos: Option<Position<'_>>,
    colours: &Colours,
) -> Vec<f32> {
    let mut buffer = MaskBuffer::new(layout.grid.len());
    let m = mask_into(layout, v, pos, colours, &mut buffer);
    (0..layout.grid.len())
        .map(|c| if m.attended(c) { 1.0 } else { 0.0 })
        .collect()
}

/// What a [`Mask`] may need beyond the map's own sets, kept from vehicle to vehicle: the
/// corridor of rule 4, or a union of sets made at mask time.
#[derive(Debug, Clone)]
pub struct MaskBuffer {
    scratch: CellSet,
    empty: CellSet,
}

impl MaskBuffer {
    pub fn new(cells: usize) -> Self {
        Self {
            scratch: CellSet::new(cells),
            empty: CellSet::new(cells),
        }
    }
}

/// M of one vehicle and frame as a test of each cell: on its lane ahead of its rear (one
/// arc-length comparison), or in the union of the rest its rule attends to (one bit; the
/// map's [`LaneAttention`] holds the unions).
#[derive(Debug, Clone, Copy)]
pub struct Mask<'m> {
    /// The lane's `[H·W]` arc lengths and the vehicle's rear on it.
    lane: Option<(&'m [f32], f32)>,
    beyond: &'m CellSet,
}

impl Mask<'_> {
    /// Whether `cell` is attended (M = 1).
    pub fn attended(&self, cell: usize) -> bool {
        self.lane.is_some_and(|(arc, from)| arc[cell] >= from) || self.beyond.contains(cell)
    }
}

/// [`mask`] as a [`Mask`], using `m` where the map's sets do not suffice.
pub fn mask_into<'m>(
    layout: &'m Layout,
    v: &Vehicle,
    pos: Option<Position<'_>>,
    colours: &Colours,
    m: &'m mut MaskBuffer,
) -> Mask<'m> {
    assert!(
        m.scratch.holds(layout.grid.len()),
        "a buffer of the grid's size"
    );
    let Some(p) = pos else {
        let centre = 0.5 * (CORRIDOR_AHEAD + 0.5 * v.length) - 0.5 * v.length;
        let (x, y) = (v.x + centre * v.yaw.cos(), v.y + centre * v.yaw.sin());
        let len = CORRIDOR_AHEAD + v.length;
        m.scratch.clear();
        m.scratch.extend(
            layout
                .grid
                .oriented_box_cells(x, y, v.yaw, len, CORRIDOR_WIDTH),
        );
        return Mask {
            lane: None,
            beyond: &m.scratch,
        };
    };
    let a = layout.attention(&p);
    let beyond = match &a.beyond {
        Beyond::Incoming {
            groups,
            unions,
            always,
            links,
        } => {
            let green = LaneAttention::green_links(groups, colours);
            match unions.get(green) {
                Some(u) => u,
                None => {
                    m.scratch.clone_from(always);
                    for (j, l) in links.iter().enumerate() {
                        if green & (1 << j) != 0 {
                            m.scratch.union_with(l);
                        }
                    }
                    &m.scratch
                }
            }
        }
        Beyond::Internal(u) => u,
        Beyond::Outgoing => &m.empty,
    };
    Mask {
        lane: Some((&a.arc, (p.s - 0.5 * v.length) as f32)),
        beyond,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::map::layout::tests::shipped;
    use crate::scene::{Movement, SignalColour};
    use std::collections::BTreeMap;
    use std::f64::consts::FRAC_PI_2;

    fn at(x: f64, y: f64, yaw: f64) -> Vehicle {
        Vehicle {
            x,
            y,
            yaw,
            // What the mask may not use: make it wrong on purpose.
            lane: "nowhere".into(),
            movement: Some(Movement::Right),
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
        mask(l, v, l.locate(v.x, v.y, v.yaw), &l.colours(s))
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

    /// The mask as the rules read, cell set after cell set, through the layout's own lookups
    /// and the frame's colours by group id string (how it was drawn before the map's
    /// precomputed sets and resolved colours).
    fn drawn(
        layout: &Layout,
        v: &Vehicle,
        pos: Option<Position<'_>>,
        signals: &BTreeMap<String, SignalColour>,
    ) -> Vec<bool> {
        use crate::map::layout::Role;
        let mut m = vec![false; layout.grid.len()];
        let mut set = |cells: &mut dyn Iterator<Item = usize>| cells.for_each(|c| m[c] = true);
        let Some(p) = pos else {
            let centre = 0.5 * (CORRIDOR_AHEAD + 0.5 * v.length) - 0.5 * v.length;
            let (x, y) = (v.x + centre * v.yaw.cos(), v.y + centre * v.yaw.sin());
            let len = CORRIDOR_AHEAD + v.length;
            let g = &layout.grid;
            set(&mut g.polygon_cells(&box_corners(x, y, v.yaw, len)).into_iter());
            return m;
        };
        let from = (p.s - 0.5 * v.length) as f32;
        set(&mut layout.lanes[p.index]
            .strip
            .cells
            .iter()
            .filter(|(_, s)| *s >= from)
            .map(|(c, _)| *c));
        let lane = &layout.lanes[p.index];
        match &lane.role {
            Role::Incoming { edge, .. } => {
                set(&mut lane.stop_line.iter().copied());
                for h in layout.heads_of(p.index) {
                    set(&mut h.cells.iter().copied());
                }
                // Every crosswalk over the lane's edge, found by the edge's name.
                for cw in layout
                    .crosswalks
                    .iter()
                    .filter(|c| c.crosses.contains(edge))
                {
                    set(&mut cw.strip.cells.iter().map(|(c, _)| *c));
                }
                for link in layout.links.iter().filter(|l| l.from == p.index) {
                    let green = link.group.is_none_or(|g| {
                        signals.get(layout.group_name(g)) == Some(&SignalColour::Green)
                    });
                    if green {
                        set(&mut link.attend.iter().copied());
                    }
                }
            }
            Role::Internal { link } => {
                let link = &layout.links[*link];
                let here = link.path.iter().position(|&l| l == p.index).unwrap_or(0);
                for &l in &link.path[here + 1..] {
                    set(&mut layout.lanes[l].strip.cells.iter().map(|(c, _)| *c));
                }
                set(&mut link.attend.iter().copied());
            }
            Role::Outgoing | Role::Other { .. } => {}
        }
        m
    }

    /// The corridor's corners, as `Grid::oriented_box_cells` makes them.
    fn box_corners(x: f64, y: f64, yaw: f64, len: f64) -> [[f64; 2]; 4] {
        let (c, s) = (yaw.cos(), yaw.sin());
        let (hl, hw) = (0.5 * len, 0.5 * CORRIDOR_WIDTH);
        [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
            .map(|(a, b)| [x + a * c - b * s, y + a * s + b * c])
    }

    #[test]
    fn the_precomputed_sets_give_the_drawn_mask_everywhere() {
        masks_equal_the_drawn_ones(&shipped(1.0));
    }

    #[test]
    fn links_joined_at_mask_time_give_the_drawn_mask_too() {
        masks_equal_the_drawn_ones(&shipped(1.0).joining_links_at_mask_time());
    }

    /// For points every 4 m along every lane, with its heading, on the lane and off it (the
    /// corridor), under every combination of the groups' colours and none: every cell.
    fn masks_equal_the_drawn_ones(l: &Layout) {
        use crate::map::grid::heading_at;
        let groups: Vec<String> = l.groups.clone();
        let colours = [SignalColour::Green, SignalColour::Red, SignalColour::Yellow];
        // Every combination of the groups' colours, and no signals at all.
        let mut states: Vec<BTreeMap<String, SignalColour>> = vec![BTreeMap::new()];
        for g in groups.iter().collect::<std::collections::BTreeSet<_>>() {
            states = states
                .iter()
                .flat_map(|s| {
                    colours.iter().map(move |&c| {
                        let mut s = s.clone();
                        s.insert(g.clone(), c);
                        s
                    })
                })
                .collect();
        }
        let mut buffer = MaskBuffer::new(l.grid.len());
        let mut masks = 0;
        for lane in &l.lanes {
            let (id, strip) = (&lane.id, &lane.strip);
            let mut s = 0.0;
            while s < strip.length {
                let (x, y) = along(&strip.line, s);
                let v = at(x, y, heading_at(&strip.line, s));
                let pos = l.locate(v.x, v.y, v.yaw);
                // Also off every lane: the corridor.
                for (v, pos) in [(v.clone(), pos), (v, None)] {
                    for signals in &states {
                        let m = mask_into(l, &v, pos, &l.colours(signals), &mut buffer);
                        let want = drawn(l, &v, pos, signals);
                        for (c, &w) in want.iter().enumerate() {
                            assert_eq!(m.attended(c), w, "lane {id} at {s} m, cell {c}");
                        }
                        masks += 1;
                    }
                }
                s += 4.0;
            }
        }
        assert!(masks > 1000, "{masks} masks");
    }

    /// The point at arc length `s` along a polyline.
    fn along(line: &[[f64; 2]], mut s: f64) -> (f64, f64) {
        for w in line.windows(2) {
            let len = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            if s <= len && len > 0.0 {
                let t = s / len;
                return (
                    w[0][0] + t * (w[1][0] - w[0][0]),
                    w[0][1] + t * (w[1][1] - w[0][1]),
                );
            }
            s -= len;
        }
        let p = line[line.len() - 1];
        (p[0], p[1])
    }

    #[test]
    fn outside_any_lane_a_corridor_ahead() {
        let l = shipped(1.0);
        let m = mask_of(&l, &at(30.0, 30.0, NORTH), &signals(SignalColour::Green));
        assert!(on(&l, &m, 30.0, 45.0) && !on(&l, &m, 30.0, 20.0));
        assert!(m.iter().filter(|c| **c > 0.0).count() > 100);
    }
}
