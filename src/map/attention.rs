//! The cell sets a vehicle's mask M (eq. 6) is made of, per vehicle lane, computed once per
//! map. `features::mask` states the rules; here they become, for each lane, the lane's own
//! cells by arc length (the part ahead of the vehicle's rear is attended) and the union of
//! everything else the rule adds for a vehicle there — for an incoming lane one union for
//! each combination of its links' signals. Masking a frame then asks, for each of X2's
//! non-zero cells, one arc-length comparison and one bit, instead of drawing the whole mask
//! (~1 000 cells) for every vehicle and frame.

use super::lanes::{Colours, Crosswalk, GroupId, Lane, Link, Role, SignalHead};
use crate::scene::SignalColour;

/// Links beyond this many from one lane take their union at mask time instead of one
/// precomputed union per combination of their signals (2ⁿ sets).
pub const MAX_PRECOMPUTED_LINKS: usize = 6;

/// A set of grid cells as a bitmap.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CellSet {
    words: Vec<u64>,
}

impl CellSet {
    pub fn new(cells: usize) -> Self {
        Self {
            words: vec![0; cells.div_ceil(64)],
        }
    }

    /// Whether it is a set of `cells` cells' size.
    pub fn holds(&self, cells: usize) -> bool {
        self.words.len() == cells.div_ceil(64)
    }

    pub fn insert(&mut self, cell: usize) {
        self.words[cell / 64] |= 1 << (cell % 64);
    }

    pub fn contains(&self, cell: usize) -> bool {
        self.words[cell / 64] & (1 << (cell % 64)) != 0
    }

    pub fn extend(&mut self, cells: impl IntoIterator<Item = usize>) {
        for c in cells {
            self.insert(c);
        }
    }

    pub fn union_with(&mut self, other: &Self) {
        for (a, b) in self.words.iter_mut().zip(&other.words) {
            *a |= b;
        }
    }

    pub fn clear(&mut self) {
        self.words.fill(0);
    }
}

/// What one lane's rule adds to the lane ahead of the vehicle.
#[derive(Debug, Clone)]
pub enum Beyond {
    /// Rule 1. `groups[j]`: the signal group of the lane's j-th link (`None`: always green).
    /// `unions[g]`: the stop line, signal head and crosswalks, with the attention set of
    /// every link j whose bit is set in `g` — the links showing green. Empty when the lane
    /// has more than [`MAX_PRECOMPUTED_LINKS`] links: then `always` and `links` are joined at
    /// mask time.
    Incoming {
        groups: Vec<Option<GroupId>>,
        unions: Vec<CellSet>,
        always: CellSet,
        links: Vec<CellSet>,
    },
    /// Rule 2: the rest of the link's path and its attention set, whatever the light.
    Internal(CellSet),
    /// Rule 3 (and other lanes): nothing.
    Outgoing,
}

#[derive(Debug, Clone)]
pub struct LaneAttention {
    /// `[H·W]`: the arc length of each of the lane's cells along it, m; −∞ off the lane.
    pub arc: Vec<f32>,
    pub beyond: Beyond,
}

impl LaneAttention {
    /// The lane's links showing green under `colours`, as the bits of an index into
    /// `unions`.
    pub fn green_links(groups: &[Option<GroupId>], colours: &Colours) -> usize {
        groups.iter().enumerate().fold(0, |g, (j, &group)| {
            let green = colours.link(group) == SignalColour::Green;
            g | (usize::from(green) << j)
        })
    }
}

/// Per lane of `lanes`, in its order; unions precomputed for lanes with at most
/// `max_precomputed_links` links (the map uses [`MAX_PRECOMPUTED_LINKS`]). `cells`: the grid's.
pub fn lane_attention(
    lanes: &[Lane],
    links: &[Link],
    heads: &[SignalHead],
    crosswalks: &[Crosswalk],
    cells: usize,
    max_precomputed_links: usize,
) -> Vec<LaneAttention> {
    let set_of = |it: &mut dyn Iterator<Item = usize>| {
        let mut s = CellSet::new(cells);
        s.extend(it);
        s
    };
    lanes
        .iter()
        .enumerate()
        .map(|(index, lane)| {
            let mut arc = vec![f32::NEG_INFINITY; cells];
            for &(c, s) in &lane.strip.cells {
                arc[c] = s;
            }
            let beyond = match &lane.role {
                Role::Incoming { .. } => {
                    let mut always = CellSet::new(cells);
                    always.extend(lane.stop_line.iter().copied());
                    for &h in &lane.heads {
                        always.extend(heads[h].cells.iter().copied());
                    }
                    for &cw in &lane.crosswalks {
                        always.extend(crosswalks[cw].strip.cells.iter().map(|(c, _)| *c));
                    }
                    let (groups, sets): (Vec<_>, Vec<_>) = lane
                        .links
                        .iter()
                        .map(|&l| {
                            let l = &links[l];
                            (l.group, set_of(&mut l.attend.iter().copied()))
                        })
                        .unzip();
                    let unions = if sets.len() <= max_precomputed_links {
                        (0..1usize << sets.len())
                            .map(|g| {
                                let mut u = always.clone();
                                for (j, l) in sets.iter().enumerate() {
                                    if g & (1 << j) != 0 {
                                        u.union_with(l);
                                    }
                                }
                                u
                            })
                            .collect()
                    } else {
                        Vec::new()
                    };
                    Beyond::Incoming {
                        groups,
                        unions,
                        always,
                        links: sets,
                    }
                }
                Role::Internal { link } => {
                    let link = &links[*link];
                    let here = link.path.iter().position(|&l| l == index).unwrap_or(0);
                    let mut u = set_of(&mut link.attend.iter().copied());
                    for &l in &link.path[here + 1..] {
                        u.extend(lanes[l].strip.cells.iter().map(|(c, _)| *c));
                    }
                    Beyond::Internal(u)
                }
                Role::Outgoing | Role::Other { .. } => Beyond::Outgoing,
            };
            LaneAttention { arc, beyond }
        })
        .collect()
}
