//! A map as the features see it: the junction's lanes, paths, crosswalks, stop lines and signal
//! heads drawn on the grid, the static raster X1, and what each movement must attend to.
//!
//! Built once per map from the SUMO net (the server caches it per map id).

use std::collections::{BTreeMap, BTreeSet};

use super::attention::{LaneAttention, MAX_PRECOMPUTED_LINKS, lane_attention};
use super::grid::{Grid, heading_at, project};
use super::net::{EdgeFunction, Net};
use super::signals::SignalGroups;
use crate::scene::{Movement, SignalColour, wrap_angle};

/// Codes of the static map X1 (paper §III-C1: one channel, a distinct value per class). The
/// raster holds `code / MAX_CODE`. The dedicated turn lanes' codes (12, 13) came after the
/// shipped single-map model, and lie above 1 so that the classes it was trained on keep their
/// values (its maps rasterise as before).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u8)]
pub enum StaticClass {
    Background = 0,
    Sidewalk = 1,
    WalkingArea = 2,
    Crosswalk = 3,
    Junction = 4,
    /// Incoming lane allowing straight only (the paper's L1).
    LaneL1 = 5,
    /// Straight and left (L2).
    LaneL2 = 6,
    /// Straight and right (L3).
    LaneL3 = 7,
    /// Incoming lane with another set of movements.
    LaneOther = 8,
    Outgoing = 9,
    StopLine = 10,
    SignalHead = 11,
    /// Incoming lane allowing left turns only (a dedicated left lane).
    LaneLeft = 12,
    /// Right turns only.
    LaneRight = 13,
}

pub const MAX_CODE: f32 = 11.0;

/// A strip of road or crosswalk: centre line, width and the cells it covers with their arc
/// length along the line.
#[derive(Debug, Clone)]
pub struct Strip {
    pub line: Vec<[f64; 2]>,
    pub width: f64,
    pub length: f64,
    pub cells: Vec<(usize, f32)>,
}

/// What a vehicle lane is.
#[derive(Debug, Clone, PartialEq)]
pub enum Role {
    /// Ends at the junction; its movements from the connections.
    Incoming {
        edge: String,
        movements: BTreeSet<Movement>,
    },
    /// Part of the path of link `link` through the junction.
    Internal { link: usize },
    /// Leaves the junction.
    Outgoing,
    /// Any other drivable lane in the area: a side road, a driveway, a neighbouring junction's
    /// lanes (its approaches with the movements they allow there; its internal lanes with
    /// none). Attended as an outgoing lane is: from the vehicle's rear on.
    Other { movements: BTreeSet<Movement> },
}

/// A movement through the junction: one connection from an incoming lane to an outgoing lane.
#[derive(Debug, Clone)]
pub struct Link {
    pub index: usize,
    pub from_lane: String,
    pub to_lane: String,
    pub movement: Movement,
    /// Internal lanes of the path, in driving order.
    pub path: Vec<String>,
    /// Its signal group; `None` when no phase holds it (free right turns, unsignalised
    /// junctions).
    pub group: Option<String>,
    /// Cells to attend to when taking it: its path, the first 20 m of its exit lane, the last
    /// 40 m and the paths of every conflicting movement that can have green at the same time,
    /// and the crosswalks it crosses. Sorted, unique.
    pub attend: Vec<usize>,
}

/// A signal head at the end of a controlled incoming lane, one per signal group of the lane's
/// links, side by side across the lane (SUMO stores no head positions).
#[derive(Debug, Clone)]
pub struct SignalHead {
    pub lane: String,
    pub group: String,
    pub cells: Vec<usize>,
}

#[derive(Debug, thiserror::Error)]
pub enum LayoutError {
    #[error("map {id}: {what}")]
    Invalid { id: String, what: String },
}

/// Where a vehicle is on the map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position<'a> {
    pub lane: &'a str,
    /// The lane's index in [`Layout::lanes`]' order.
    pub index: usize,
    /// Arc length of its centre along the lane, m.
    pub s: f64,
}

#[derive(Debug, Clone)]
pub struct Layout {
    pub id: String,
    pub grid: Grid,
    /// Vehicle lanes (incoming, internal, outgoing) by SUMO lane id.
    pub lanes: BTreeMap<String, Strip>,
    pub roles: BTreeMap<String, Role>,
    /// Links by index.
    pub links: BTreeMap<usize, Link>,
    pub heads: Vec<SignalHead>,
    /// Crosswalks by crossing edge id, with the road edges they cross.
    pub crosswalks: BTreeMap<String, (Vec<String>, Strip)>,
    /// Stop-line cells per incoming lane.
    pub stop_lines: BTreeMap<String, Vec<usize>>,
    /// Sidewalk strips, walking-area polygons and the junction outline (for X1 and pictures).
    pub sidewalks: Vec<Strip>,
    pub walking_areas: Vec<Vec<[f64; 2]>>,
    pub junction_shape: Vec<[f64; 2]>,
    /// Outlines of the other junctions in the area (drawn as junction in X1).
    pub other_junctions: Vec<Vec<[f64; 2]>>,
    /// X1: `[H, W]`, `code / MAX_CODE`.
    pub x1: Vec<f32>,
    /// Map matching's view of `lanes`, in its order.
    matching: Vec<MatchLane>,
    /// Per grid cell, the lanes (indices into `matching`, ascending) whose box meets it: the
    /// only lanes a point in the cell can match. `near_start[c]..near_start[c + 1]` of `near`.
    near_start: Vec<u32>,
    near: Vec<u16>,
    /// Per lane of `lanes` (in its order), the cell sets its vehicles' masks are made of.
    attention: Vec<LaneAttention>,
}

/// Paths shorter than this are still searched for exits; an exit lane is attended this far.
const EXIT_ATTEND_M: f32 = 20.0;
/// How far up a conflicting approach a movement looks, m.
const CONFLICT_ATTEND_M: f32 = 40.0;

impl Layout {
    /// Lays out junction `junction` of `net` on a grid of `size` m × `size` m at `resolution`.
    pub fn new(
        id: &str,
        net: &Net,
        junction: &str,
        groups: &SignalGroups,
        size: f64,
        resolution: f64,
    ) -> Result<Self, LayoutError> {
        let bad = |what: String| LayoutError::Invalid {
            id: id.to_owned(),
            what,
        };
        let j = net
            .junctions
            .get(junction)
            .ok_or_else(|| bad(format!("no junction {junction}")))?;
        let grid = Grid::centred(j.x, j.y, size, resolution).map_err(bad)?;
        let tl = net.tl_logic(junction);
        let strip = |lane: &super::net::Lane| Strip {
            cells: grid.strip_cells(&lane.shape, 0.5 * lane.width),
            line: lane.shape.clone(),
            width: lane.width,
            length: lane.length,
        };

        // Vehicle lanes and their roles.
        let mut lanes = BTreeMap::new();
        let mut roles = BTreeMap::new();
        for e in net
            .edges
            .values()
            .filter(|e| e.function == EdgeFunction::Normal)
        {
            for l in e
                .lanes
                .iter()
                .filter_map(|l| net.lanes.get(l))
                .filter(|l| l.vehicle)
            {
                let movements = || {
                    net.connections
                        .iter()
                        .filter(|c| c.from == e.id && c.from_lane == l.index)
                        .filter_map(|c| Movement::from_sumo_dir(&c.dir))
                        .collect()
                };
                let role = if e.to.as_deref() == Some(junction) {
                    Role::Incoming {
                        edge: e.id.clone(),
                        movements: movements(),
                    }
                } else if e.from.as_deref() == Some(junction) {
                    Role::Outgoing
                } else {
                    Role::Other {
                        movements: movements(),
                    }
                };
                let s = strip(l);
                // Lanes wholly outside the area are not the map's (a city net has thousands).
                if s.cells.is_empty() && !matches!(role, Role::Incoming { .. } | Role::Outgoing) {
                    continue;
                }
                roles.insert(l.id.clone(), role);
                lanes.insert(l.id.clone(), s);
            }
        }
        // The internal lanes of other junctions in the area (the junction's own come with its
        // links below).
        let own_internal = format!(":{junction}_");
        for e in net
            .edges
            .values()
            .filter(|e| e.function == EdgeFunction::Internal && !e.id.starts_with(&own_internal))
        {
            for l in e
                .lanes
                .iter()
                .filter_map(|l| net.lanes.get(l))
                .filter(|l| l.vehicle)
            {
                let s = strip(l);
                if !s.cells.is_empty() {
                    let movements = BTreeSet::new();
                    roles.insert(l.id.clone(), Role::Other { movements });
                    lanes.insert(l.id.clone(), s);
                }
            }
        }

        // Links: road connections from an incoming lane, their internal paths.
        let lane_edge_index = |lane: &str| net.lanes.get(lane).map(|l| (l.edge.clone(), l.index));
        let green_phases = |index: usize| -> Vec<bool> {
            tl.map(|t| {
                t.phases
                    .iter()
                    .map(|p| matches!(p.state.as_bytes().get(index), Some(b'G' | b'g')))
                    .collect()
            })
            .unwrap_or_default()
        };
        let mut links = BTreeMap::new();
        let mut crossing_links = BTreeMap::new();
        for c in &net.connections {
            // A signal's links carry their index; an unsignalised junction's do not, and their
            // index (the junction's request order, which `foes` uses) is the number of the
            // internal lane they run through (`:J_4_0` is link 4).
            let index = match c.tl.as_deref() {
                Some(tl) if tl == junction => c.link_index,
                Some(_) => None,
                None if tl.is_none() => internal_link_index(junction, c.via.as_deref()),
                None => None,
            };
            let Some(index) = index else {
                continue;
            };
            if net
                .edges
                .get(&c.to)
                .is_some_and(|e| e.function == EdgeFunction::Crossing)
            {
                crossing_links.insert(index, c.to.clone());
                continue;
            }
            let from_lane = format!("{}_{}", c.from, c.from_lane);
            if !roles.contains_key(&from_lane) {
                continue;
            }
            let Some(movement) = Movement::from_sumo_dir(&c.dir) else {
                continue;
            };
            let mut path = Vec::new();
            let mut via = c.via.clone();
            while let Some(v) = via.take() {
                let Some((edge, idx)) = lane_edge_index(&v) else {
                    break;
                };
                path.push(v.clone());
                via = net
                    .connections
                    .iter()
                    .find(|n| n.from == edge && n.from_lane == idx)
                    .and_then(|n| n.via.clone());
            }
            for p in &path {
                if let Some(l) = net.lanes.get(p) {
                    lanes.insert(p.clone(), strip(l));
                    roles.insert(p.clone(), Role::Internal { link: index });
                }
            }
            let group = groups.group_of_link(index).map(str::to_owned);
            links.insert(
                index,
                Link {
                    index,
                    from_lane,
                    to_lane: format!("{}_{}", c.to, c.to_lane),
                    movement,
                    path,
                    group,
                    attend: Vec::new(),
                },
            );
        }

        let crosswalks: BTreeMap<String, (Vec<String>, Strip)> = net
            .crossings()
            .filter_map(|e| {
                let lane = net.lanes.get(e.lanes.first()?)?;
                Some((e.id.clone(), (e.crossing_edges.clone(), strip(lane))))
            })
            .collect();

        // Signal heads and stop lines at the end of each incoming lane.
        let mut heads = Vec::new();
        let mut stop_lines = BTreeMap::new();
        for (id, role) in &roles {
            let Role::Incoming { .. } = role else {
                continue;
            };
            let s = &lanes[id];
            let end = *s.line.last().expect("lanes have two points");
            let h = heading_at(&s.line, s.length);
            let at = |back: f64| [end[0] - back * h.cos(), end[1] - back * h.sin()];
            let [x, y] = at(0.5);
            stop_lines.insert(id.clone(), grid.oriented_box_cells(x, y, h, 1.0, s.width));
            // One head per group of the lane's links, leftmost movement on the left.
            let mut lane_links: Vec<&Link> =
                links.values().filter(|l| &l.from_lane == id).collect();
            lane_links.sort_by_key(|l| match l.movement {
                Movement::Left => 0,
                Movement::Straight => 1,
                Movement::Right => 2,
            });
            let mut lane_groups: Vec<String> = Vec::new();
            for g in lane_links.iter().filter_map(|l| l.group.clone()) {
                if !lane_groups.contains(&g) {
                    lane_groups.push(g);
                }
            }
            let n = lane_groups.len() as f64;
            for (k, group) in lane_groups.into_iter().enumerate() {
                let [x, y] = at(-1.5);
                // Lateral offset to the left of the driving direction (k = 0 leftmost).
                let off = s.width * ((n - 1.0) / 2.0 - k as f64) / n.max(1.0);
                let (x, y) = (x - off * h.sin(), y + off * h.cos());
                let width = if n > 1.0 { s.width / n } else { 2.0 };
                heads.push(SignalHead {
                    lane: id.clone(),
                    group,
                    cells: grid.oriented_box_cells(x, y, h, 2.0, width),
                });
            }
        }

        // What each link attends to.
        let foes = &j.foes;
        // Without a signal every conflicting movement can come at any time.
        let co_green = |a: usize, b: usize| {
            let (ga, gb) = (green_phases(a), green_phases(b));
            tl.is_none() || ga.iter().zip(&gb).any(|(x, y)| *x && *y)
        };
        let attend: BTreeMap<usize, Vec<usize>> = links
            .keys()
            .map(|&i| {
                let l = &links[&i];
                let mut cells: Vec<usize> = Vec::new();
                let add_path = |link: &Link, cells: &mut Vec<usize>| {
                    for p in &link.path {
                        cells.extend(lanes[p].cells.iter().map(|(c, _)| *c));
                    }
                };
                add_path(l, &mut cells);
                if let Some(exit) = lanes.get(&l.to_lane) {
                    cells.extend(
                        exit.cells
                            .iter()
                            .filter(|(_, s)| *s <= EXIT_ATTEND_M)
                            .map(|(c, _)| *c),
                    );
                }
                for &f in foes.get(i).map(Vec::as_slice).unwrap_or_default() {
                    if !co_green(i, f) {
                        continue;
                    }
                    if let Some(foe) = links.get(&f) {
                        let from = &lanes[&foe.from_lane];
                        let near = from.length as f32 - CONFLICT_ATTEND_M;
                        cells.extend(
                            from.cells
                                .iter()
                                .filter(|(_, s)| *s >= near)
                                .map(|(c, _)| *c),
                        );
                        add_path(foe, &mut cells);
                    } else if let Some((_, cw)) =
                        crossing_links.get(&f).and_then(|id| crosswalks.get(id))
                    {
                        cells.extend(cw.cells.iter().map(|(c, _)| *c));
                    }
                }
                cells.sort_unstable();
                cells.dedup();
                (i, cells)
            })
            .collect();
        for (i, cells) in attend {
            links.get_mut(&i).expect("same keys").attend = cells;
        }

        let mut sidewalks = Vec::new();
        let mut walking_areas = Vec::new();
        for l in net.lanes.values().filter(|l| l.pedestrian_only) {
            match net.edges.get(&l.edge).map(|e| e.function) {
                Some(EdgeFunction::Normal) => sidewalks.push(strip(l)),
                Some(EdgeFunction::WalkingArea) => walking_areas.push(l.shape.clone()),
                _ => {}
            }
        }
        let other_junctions = net
            .junctions
            .values()
            .filter(|o| o.id != junction && o.shape.len() >= 3)
            .filter(|o| !grid.polygon_cells(&o.shape).is_empty())
            .map(|o| o.shape.clone())
            .collect();
        let mut layout = Self {
            id: id.to_owned(),
            grid,
            lanes,
            roles,
            links,
            heads,
            crosswalks,
            stop_lines,
            sidewalks,
            walking_areas,
            junction_shape: j.shape.clone(),
            other_junctions,
            x1: Vec::new(),
            matching: Vec::new(),
            near_start: Vec::new(),
            near: Vec::new(),
            attention: Vec::new(),
        };
        layout.attention = lane_attention(&layout, MAX_PRECOMPUTED_LINKS);
        layout.x1 = layout.draw_x1();
        layout.matching = layout
            .lanes
            .iter()
            .map(|(id, s)| MatchLane::new(id, s))
            .collect();
        (layout.near_start, layout.near) = near_lanes(&layout.grid, &layout.matching);
        Ok(layout)
    }

    fn draw_x1(&self) -> Vec<f32> {
        let g = &self.grid;
        let mut x1 = vec![StaticClass::Background; g.len()];
        let mut paint = |cells: &mut dyn Iterator<Item = usize>, class: StaticClass| {
            for c in cells {
                x1[c] = class;
            }
        };
        // Later layers cover earlier ones.
        for s in &self.sidewalks {
            paint(&mut s.cells.iter().map(|(c, _)| *c), StaticClass::Sidewalk);
        }
        for w in &self.walking_areas {
            paint(
                &mut g.polygon_cells(w).into_iter(),
                StaticClass::WalkingArea,
            );
        }
        for shape in std::iter::once(&self.junction_shape).chain(&self.other_junctions) {
            paint(
                &mut g.polygon_cells(shape).into_iter(),
                StaticClass::Junction,
            );
        }
        for (_, cw) in self.crosswalks.values() {
            paint(
                &mut cw.cells.iter().map(|(c, _)| *c),
                StaticClass::Crosswalk,
            );
        }
        for (id, role) in &self.roles {
            let class = match role {
                Role::Outgoing => StaticClass::Outgoing,
                Role::Internal { .. } => continue,
                // Another junction's internal lanes lie on its outline, drawn as junction.
                Role::Other { .. } if id.starts_with(':') => continue,
                // A lane that connects nowhere in the net leads out of it.
                Role::Other { movements } if movements.is_empty() => StaticClass::Outgoing,
                Role::Incoming { movements, .. } | Role::Other { movements } => {
                    lane_class(movements)
                }
            };
            paint(&mut self.lanes[id].cells.iter().map(|(c, _)| *c), class);
        }
        for cells in self.stop_lines.values() {
            paint(&mut cells.iter().copied(), StaticClass::StopLine);
        }
        for h in &self.heads {
            paint(&mut h.cells.iter().copied(), StaticClass::SignalHead);
        }
        x1.into_iter().map(|c| c as u8 as f32 / MAX_CODE).collect()
    }

    /// Map matching: the vehicle lane whose strip holds `(x, y)` and whose direction there is
    /// within 45° of `yaw`; the closest such lane (lateral offset plus 2 m per radian of
    /// heading error). Uses only what a sensor sees — position and heading.
    pub fn locate(&self, x: f64, y: f64, yaw: f64) -> Option<Position<'_>> {
        // The lanes that can match a point in its cell: the same lanes, in the same order, as
        // a scan of them all, less those that cannot match.
        match self.grid.index_of(x, y) {
            Some(c) => {
                let (a, b) = (self.near_start[c] as usize, self.near_start[c + 1] as usize);
                self.locate_among(x, y, yaw, self.near[a..b].iter().map(|&i| i as usize))
            }
            None => self.locate_among(x, y, yaw, 0..self.matching.len()),
        }
    }

    /// [`locate`](Self::locate) among the lanes `candidates` (indices, ascending).
    fn locate_among(
        &self,
        x: f64,
        y: f64,
        yaw: f64,
        candidates: impl Iterator<Item = usize>,
    ) -> Option<Position<'_>> {
        let mut best: Option<(f64, Position<'_>)> = None;
        for index in candidates {
            let m = &self.matching[index];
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
            if best.is_none_or(|(b, _)| score < b) {
                best = Some((
                    score,
                    Position {
                        lane: &m.id,
                        index,
                        s: arc,
                    },
                ));
            }
        }
        best.map(|(_, p)| p)
    }

    /// The cell sets of the masks of vehicles on the lane at `p`.
    pub fn attention(&self, p: &Position<'_>) -> &LaneAttention {
        &self.attention[p.index]
    }

    /// The same layout with every lane's links joined at mask time (for tests of that path,
    /// which the shipped map's lanes, with few links, do not take).
    #[cfg(test)]
    pub(crate) fn joining_links_at_mask_time(mut self) -> Self {
        self.attention = lane_attention(&self, 0);
        self
    }

    /// The signal heads at the end of an incoming lane (one per group of its links).
    pub fn heads_of<'a>(&'a self, lane: &'a str) -> impl Iterator<Item = &'a SignalHead> + 'a {
        self.heads.iter().filter(move |h| h.lane == lane)
    }

    /// The centre of the grid (the junction's position), m: X4's positions are relative to
    /// it, so a map and its scenes moved together give the same features.
    pub fn centre(&self) -> [f64; 2] {
        let half = 0.5 * self.grid.cells as f64 * self.grid.resolution;
        [self.grid.x0 + half, self.grid.y0 + half]
    }

    /// Links starting from an incoming lane.
    pub fn links_from<'a>(&'a self, lane: &'a str) -> impl Iterator<Item = &'a Link> + 'a {
        self.links.values().filter(move |l| l.from_lane == lane)
    }

    /// The crosswalks over a road edge.
    pub fn crosswalks_over<'a>(&'a self, edge: &'a str) -> impl Iterator<Item = &'a Strip> + 'a {
        self.crosswalks
            .values()
            .filter(move |(crossed, _)| crossed.iter().any(|e| e == edge))
            .map(|(_, s)| s)
    }

    /// The colour a link shows, given the groups' colours; links no phase holds are green.
    pub fn link_colour(
        &self,
        link: &Link,
        signals: &BTreeMap<String, SignalColour>,
    ) -> SignalColour {
        match &link.group {
            None => SignalColour::Green,
            Some(g) => signals.get(g).copied().unwrap_or(SignalColour::Off),
        }
    }
}

/// The link index of a connection at an unsignalised `junction` from its first internal lane
/// (`:J_4_0` → 4).
fn internal_link_index(junction: &str, via: Option<&str>) -> Option<usize> {
    let rest = via?
        .strip_prefix(':')?
        .strip_prefix(junction)?
        .strip_prefix('_')?;
    rest.split('_').next()?.parse().ok()
}

/// How far from a lane's centre line a vehicle may be to be matched to it, m.
fn match_distance(s: &Strip) -> f64 {
    0.5 * s.width + 0.5
}

/// A lane as map matching reads it.
#[derive(Debug, Clone)]
struct MatchLane {
    id: String,
    line: Vec<[f64; 2]>,
    /// [`match_distance`].
    reach: f64,
    /// The box within which it can match: its centre line's bounds grown by `reach`.
    lo: [f64; 2],
    hi: [f64; 2],
}

impl MatchLane {
    fn new(id: &str, s: &Strip) -> Self {
        let reach = match_distance(s);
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
            id: id.to_owned(),
            line: s.line.clone(),
            reach,
            lo,
            hi,
        }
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

fn lane_class(movements: &BTreeSet<Movement>) -> StaticClass {
    use Movement::*;
    let v: Vec<Movement> = movements.iter().copied().collect();
    match v.as_slice() {
        [Straight] => StaticClass::LaneL1,
        [Straight, Left] => StaticClass::LaneL2,
        [Straight, Right] => StaticClass::LaneL3,
        [Left] => StaticClass::LaneLeft,
        [Right] => StaticClass::LaneRight,
        _ => StaticClass::LaneOther,
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::path::Path;

    pub(crate) fn shipped(resolution: f64) -> Layout {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection");
        let s = crate::scenario::Scenario::load(&dir).unwrap();
        let net = Net::from_file(&s.net).unwrap();
        let groups = SignalGroups::new(&net, "C", &s.signal_groups).unwrap();
        Layout::new(
            &s.id,
            &net,
            "C",
            &groups,
            2.0 * s.aoi_half_size_m,
            resolution,
        )
        .unwrap()
    }

    #[test]
    fn locating_among_the_cells_lanes_is_locating_among_all() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        for res in [1.0, 0.5] {
            let l = shipped(res);
            let mut matched = 0;
            for i in 0..20_000 {
                // On lanes' centre lines (points of them, nudged) and anywhere, grid edges included.
                let (x, y) = if i % 2 == 0 {
                    let s = l.lanes.values().nth(i / 2 % l.lanes.len()).unwrap();
                    let p = s.line[rng.random_range(0..s.line.len())];
                    (
                        p[0] + rng.random_range(-2.0..2.0),
                        p[1] + rng.random_range(-2.0..2.0),
                    )
                } else {
                    (rng.random_range(-60.0..60.0), rng.random_range(-60.0..60.0))
                };
                let yaw = rng.random_range(-4.0..4.0);
                let want = l.locate_among(x, y, yaw, 0..l.matching.len());
                assert_eq!(l.locate(x, y, yaw), want, "({x}, {y}) at {yaw}");
                matched += usize::from(want.is_some());
            }
            assert!(matched > 2_000, "{matched} matched");
        }
    }

    fn code_at(l: &Layout, x: f64, y: f64) -> u8 {
        (l.x1[l.grid.index_of(x, y).unwrap()] * MAX_CODE).round() as u8
    }

    #[test]
    fn static_map_classes_where_the_scene_has_them() {
        for res in [1.0, 0.5] {
            let l = shipped(res);
            assert_eq!(l.x1.len(), l.grid.len());
            // N2C lanes at x = -8.0 (L3), -4.8 (L1), -1.6 (L2), 30 m north of the centre.
            assert_eq!(
                code_at(&l, -8.0, 30.0),
                StaticClass::LaneL3 as u8,
                "res {res}"
            );
            assert_eq!(code_at(&l, -4.8, 30.0), StaticClass::LaneL1 as u8);
            assert_eq!(code_at(&l, -1.6, 30.0), StaticClass::LaneL2 as u8);
            assert_eq!(code_at(&l, 4.8, 30.0), StaticClass::Outgoing as u8);
            assert_eq!(code_at(&l, -10.6, 30.0), StaticClass::Sidewalk as u8);
            assert_eq!(code_at(&l, 0.0, 0.0), StaticClass::Junction as u8);
            assert_eq!(code_at(&l, 30.0, 30.0), StaticClass::Background as u8);
            // The north crosswalk runs at y ≈ 11.6 across the arm.
            assert_eq!(code_at(&l, 3.0, 11.6), StaticClass::Crosswalk as u8);
        }
    }

    #[test]
    fn links_heads_and_matching() {
        let l = shipped(1.0);
        assert_eq!(l.links.len(), 20);
        assert_eq!(l.heads.len(), 12, "one head per controlled incoming lane");
        // Right turns are not held; the others belong to their approach's group.
        for link in l.links.values() {
            match link.movement {
                Movement::Right => assert_eq!(link.group, None),
                _ => assert!(link.group.is_some()),
            }
            assert!(!link.path.is_empty() && !link.attend.is_empty());
        }
        let p = l.locate(-4.8, 30.0, -std::f64::consts::FRAC_PI_2).unwrap();
        assert_eq!(p.lane, "N2C_2");
        assert!((p.s - 90.0).abs() < 1e-6);
        // Facing the wrong way on the same spot: the outgoing lanes are elsewhere, no match.
        assert!(l.locate(-4.8, 30.0, std::f64::consts::FRAC_PI_2).is_none());
        assert_eq!(
            l.locate(4.8, 30.0, std::f64::consts::FRAC_PI_2)
                .unwrap()
                .lane,
            "C2N_2"
        );
    }
}

/// Every scenario of the family (`scenarios/*`), as the map code reads it.
#[cfg(test)]
mod family {
    use super::*;
    use std::path::Path;

    pub(crate) fn load(name: &str) -> (Net, SignalGroups, Layout) {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name);
        let s = crate::scenario::Scenario::load(&dir).unwrap();
        crate::map::load(&s, 1.0).unwrap()
    }

    fn names() -> Vec<String> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
        let mut v: Vec<String> = std::fs::read_dir(root)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.path().join("scenario.toml").exists())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn every_scenario_lays_out() {
        let names = names();
        assert!(names.len() >= 13, "{names:?}");
        for name in &names {
            let (net, groups, l) = load(name);
            let incoming = l
                .roles
                .values()
                .filter(|r| matches!(r, Role::Incoming { .. }))
                .count();
            assert!(incoming >= 3, "{name}: {incoming} incoming lanes");
            for (id, role) in &l.roles {
                assert!(net.lanes[id].vehicle, "{name}: {id} is no vehicle lane");
                if let Role::Incoming { movements, .. } = role {
                    assert!(!movements.is_empty(), "{name}: {id} allows nothing");
                    // Every held link of the lane has a head showing its group.
                    for link in l.links_from(id) {
                        if let Some(g) = &link.group {
                            assert!(
                                l.heads_of(id).any(|h| &h.group == g),
                                "{name}: {id} has no head for {g}"
                            );
                        }
                    }
                }
            }
            // The heads show exactly the map's groups.
            let shown: BTreeSet<&str> = l.heads.iter().map(|h| h.group.as_str()).collect();
            assert_eq!(shown, groups.ids().collect(), "{name}");
            // The map is centred on its junction, whatever the net's frame.
            let j = if name == "intersection" { "C" } else { "J" };
            let j = &net.junctions[j];
            let [cx, cy] = l.centre();
            assert!((cx - j.x).abs() < 1e-9 && (cy - j.y).abs() < 1e-9, "{name}");
        }
    }

    #[test]
    fn signal_groups_follow_each_plan() {
        // Unsignalised priority junctions have no groups and no heads.
        for name in ["priority", "y-junction"] {
            let (_, groups, l) = load(name);
            assert!(groups.is_empty() && l.heads.is_empty(), "{name}");
            assert!(l.links.values().all(|k| k.group.is_none()));
        }
        // A dedicated, protected left lane shows its own group beside the straight lane's.
        let (_, groups, l) = load("skewed");
        let g = |lane: &str| {
            l.heads_of(lane)
                .map(|h| h.group.clone())
                .collect::<Vec<_>>()
        };
        assert_eq!(g("E2J_2").len(), 1);
        assert_ne!(g("E2J_2"), g("E2J_1"), "left lane and straight lane");
        assert_eq!(
            groups.ids().count(),
            4,
            "two left groups, two through groups"
        );
        // Approaches without a straight movement still have their colours.
        let (_, groups, l) = load("five-arm");
        assert_eq!(groups.ids().count(), 5, "split phasing: one group per arm");
        for lane in ["A2J_1", "A2J_2"] {
            assert_eq!(l.heads_of(lane).count(), 1, "{lane}");
        }
        // Bicycle lanes are no vehicle lanes, and their leading signal decides no group.
        let (net, groups, l) = load("bike-lanes");
        assert!(!net.lanes["E2J_1"].vehicle && !l.lanes.contains_key("E2J_1"));
        assert_eq!(groups.ids().count(), 2);
        // Dedicated turn lanes get their movements' classes.
        let (_, _, l) = load("arterial");
        let class = |lane: &str| match &l.roles[lane] {
            Role::Incoming { movements, .. } => lane_class(movements),
            _ => panic!("{lane}"),
        };
        assert_eq!(class("E2J_1"), StaticClass::LaneRight);
        assert_eq!(class("E2J_4"), StaticClass::LaneLeft);
        assert_eq!(class("E2J_2"), StaticClass::LaneL1);
    }

    #[test]
    fn unsignalised_junctions_have_their_paths_and_conflicts() {
        assert_eq!(internal_link_index("J", Some(":J_4_0")), Some(4));
        assert_eq!(internal_link_index("J", Some(":K_4_0")), None);
        assert_eq!(internal_link_index("J", None), None);
        for name in ["priority", "y-junction"] {
            let (_, _, l) = load(name);
            assert!(l.links.len() >= 6, "{name}: {} links", l.links.len());
            for link in l.links.values() {
                assert!(!link.path.is_empty(), "{name}: link {}", link.index);
                assert!(link.group.is_none());
            }
            // A left turn attends more than its own path and exit: the traffic it crosses.
            let left = l
                .links
                .values()
                .find(|k| k.movement == Movement::Left)
                .unwrap();
            let own: usize = left.path.iter().map(|p| l.lanes[p].cells.len()).sum();
            assert!(
                left.attend.len() > own + 20,
                "{name}: {}",
                left.attend.len()
            );
        }
    }

    #[test]
    fn the_whole_area_is_on_the_map() {
        // The side road and the second junction's lanes are matched and drawn.
        let (_, _, l) = load("side-road");
        assert!(l.roles.contains_key("D2K_1") && l.roles.contains_key("E2K_1"));
        assert!(matches!(l.roles["D2K_1"], Role::Other { .. }));
        assert!(
            l.roles
                .iter()
                .any(|(id, r)| id.starts_with(":K_") && matches!(r, Role::Other { .. }))
        );
        assert!(!l.other_junctions.is_empty());
        // 15 m before the side road's end, inside the area.
        let s = &l.lanes["D2K_1"];
        let h = heading_at(&s.line, s.length);
        let end = s.line[s.line.len() - 1];
        let (x, y) = (end[0] - 15.0 * h.cos(), end[1] - 15.0 * h.sin());
        assert!(l.grid.index_of(x, y).is_some());
        assert_eq!(l.locate(x, y, h).map(|p| p.lane), Some("D2K_1"));
    }
}
