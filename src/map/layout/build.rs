//! [`Layout::new`]: the SUMO net read section by section — vehicle lanes and their roles, the
//! junction's links and their paths, crosswalks, stop lines and signal heads, what each link
//! attends to, the pedestrian areas — on string keys as the net names things, then indexed
//! ([`index`]) into the map the features read.

use std::collections::{BTreeMap, BTreeSet};

use super::{Crosswalk, GroupId, Lane, Layout, LayoutError, Link, Role, SignalHead, StaticClass};
use super::{MAX_CODE, Strip};
use crate::map::attention::{MAX_PRECOMPUTED_LINKS, lane_attention};
use crate::map::grid::{Grid, heading_at};
use crate::map::matching::Matcher;
use crate::map::net::{EdgeFunction, Junction, Net, TlLogic};
use crate::map::signals::SignalGroups;
use crate::scene::Movement;

/// Paths shorter than this are still searched for exits; an exit lane is attended this far.
const EXIT_ATTEND_M: f32 = 20.0;
/// How far up a conflicting approach a movement looks, m.
const CONFLICT_ATTEND_M: f32 = 40.0;

/// A lane while the map is built: by SUMO id. An internal lane's role names its link by SUMO
/// index until [`index`] turns it into a position.
struct Lanes {
    strips: BTreeMap<String, Strip>,
    roles: BTreeMap<String, Role>,
}

/// A link while the map is built: lanes and group by id.
struct DraftLink {
    index: usize,
    from_lane: String,
    to_lane: String,
    movement: Movement,
    path: Vec<String>,
    group: Option<String>,
    attend: Vec<usize>,
}

/// A head while the map is built.
struct DraftHead {
    lane: String,
    group: String,
    at: [f64; 2],
    cells: Vec<usize>,
}

/// An incoming lane's stop-line cells and its bar across the lane (right end, left end), m.
type StopLine = (Vec<usize>, [[f64; 2]; 2]);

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
        let tl = groups.light().and_then(|l| net.tl_logic(l));
        let mut lanes = vehicle_lanes(net, junction, &grid);
        let (mut links, crossing_links) =
            junction_links(net, junction, tl, groups, &grid, &mut lanes);
        let crosswalks: BTreeMap<String, (Vec<String>, Strip)> = net
            .crossings()
            .filter_map(|e| {
                let lane = net.lanes.get(e.lanes.first()?)?;
                Some((e.id.clone(), (e.crossing_edges.clone(), strip(&grid, lane))))
            })
            .collect();
        let (stop_lines, heads) = stop_lines_and_heads(&grid, &lanes, &links);
        attend_sets(j, tl, &lanes, &crosswalks, &crossing_links, &mut links);
        let (sidewalks, walking_areas) = pedestrian_areas(net, &grid);
        let other_junctions = net
            .junctions
            .values()
            .filter(|o| o.id != junction && o.shape.len() >= 3)
            .filter(|o| !grid.polygon_cells(&o.shape).is_empty())
            .map(|o| o.shape.clone())
            .collect();
        let mut layout = index(
            id, grid, groups, lanes, links, crosswalks, stop_lines, heads,
        );
        layout.sidewalks = sidewalks;
        layout.walking_areas = walking_areas;
        layout.junction_shape = j.shape.clone();
        layout.other_junctions = other_junctions;
        layout.x1 = draw_x1(&layout);
        Ok(layout)
    }
}

fn strip(grid: &Grid, lane: &crate::map::net::Lane) -> Strip {
    Strip {
        cells: grid.strip_cells(&lane.shape, 0.5 * lane.width),
        line: lane.shape.clone(),
        width: lane.width,
        length: lane.length,
    }
}

/// The vehicle lanes of the area and their roles (the junction's internal lanes come with its
/// links).
fn vehicle_lanes(net: &Net, junction: &str, grid: &Grid) -> Lanes {
    // Each lane's movements, from one pass over the connections: a city net has some 10⁵ of
    // them and as many lanes, so a scan per lane would take a minute.
    let mut movements: BTreeMap<(&str, usize), BTreeSet<Movement>> = BTreeMap::new();
    for c in &net.connections {
        let at = movements.entry((c.from.as_str(), c.from_lane)).or_default();
        at.extend(Movement::from_sumo_dir(&c.dir));
    }
    let movements_of =
        |edge: &str, lane: usize| movements.get(&(edge, lane)).cloned().unwrap_or_default();
    let mut strips = BTreeMap::new();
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
            let incoming = e.to.as_deref() == Some(junction);
            let outgoing = e.from.as_deref() == Some(junction);
            let s = strip(grid, l);
            // Lanes wholly outside the area are not the map's (a city net has thousands).
            if s.cells.is_empty() && !incoming && !outgoing {
                continue;
            }
            let role = if incoming {
                Role::Incoming {
                    edge: e.id.clone(),
                    movements: movements_of(&e.id, l.index),
                }
            } else if outgoing {
                Role::Outgoing
            } else {
                Role::Other {
                    movements: movements_of(&e.id, l.index),
                }
            };
            roles.insert(l.id.clone(), role);
            strips.insert(l.id.clone(), s);
        }
    }
    // The internal lanes of other junctions in the area.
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
            let s = strip(grid, l);
            if !s.cells.is_empty() {
                let movements = BTreeSet::new();
                roles.insert(l.id.clone(), Role::Other { movements });
                strips.insert(l.id.clone(), s);
            }
        }
    }
    Lanes { strips, roles }
}

/// The junction's road links from an incoming lane (by SUMO link index), with their internal
/// paths (added to `lanes`), and the crossing each pedestrian link leads onto.
fn junction_links(
    net: &Net,
    junction: &str,
    tl: Option<&TlLogic>,
    groups: &SignalGroups,
    grid: &Grid,
    lanes: &mut Lanes,
) -> (BTreeMap<usize, DraftLink>, BTreeMap<usize, String>) {
    let lane_edge_index = |lane: &str| net.lanes.get(lane).map(|l| (l.edge.clone(), l.index));
    let mut links = BTreeMap::new();
    let mut crossing_links = BTreeMap::new();
    for c in &net.connections {
        // A signal's links carry their index; an unsignalised junction's do not, and their
        // index (the junction's request order, which `foes` uses) comes from the internal lane
        // they enter ([`internal_link_index`]).
        // The light's links at this junction: a light joined over several junctions (one
        // plan) also holds the others' links, which are theirs.
        let here = net
            .edges
            .get(&c.from)
            .is_some_and(|e| e.to.as_deref() == Some(junction))
            || c.from.starts_with(&format!(":{junction}_"));
        let index = match c.tl.as_deref() {
            Some(t) if Some(t) == groups.light() && here => c.link_index,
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
        if !lanes.roles.contains_key(&from_lane) {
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
                lanes.strips.insert(p.clone(), strip(grid, l));
                lanes
                    .roles
                    .insert(p.clone(), Role::Internal { link: index });
            }
        }
        links.insert(
            index,
            DraftLink {
                index,
                from_lane,
                to_lane: format!("{}_{}", c.to, c.to_lane),
                movement,
                path,
                group: groups.group_of_link(index).map(str::to_owned),
                attend: Vec::new(),
            },
        );
    }
    (links, crossing_links)
}

/// The stop line at the end of each incoming lane and one signal head per group of its
/// links, side by side across the lane, leftmost movement on the left.
fn stop_lines_and_heads(
    grid: &Grid,
    lanes: &Lanes,
    links: &BTreeMap<usize, DraftLink>,
) -> (BTreeMap<String, StopLine>, Vec<DraftHead>) {
    let mut heads = Vec::new();
    let mut stop_lines = BTreeMap::new();
    for (id, role) in &lanes.roles {
        let Role::Incoming { .. } = role else {
            continue;
        };
        let s = &lanes.strips[id];
        let end = *s.line.last().expect("lanes have two points");
        let h = heading_at(&s.line, s.length);
        let at = |back: f64| [end[0] - back * h.cos(), end[1] - back * h.sin()];
        let [x, y] = at(0.5);
        // Across the lane, from its right edge to its left (the right normal is (sin, −cos)).
        let half = s.width / 2.0;
        let bar = [
            [x + half * h.sin(), y - half * h.cos()],
            [x - half * h.sin(), y + half * h.cos()],
        ];
        stop_lines.insert(
            id.clone(),
            (grid.oriented_box_cells(x, y, h, 1.0, s.width), bar),
        );
        let mut lane_links: Vec<&DraftLink> =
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
            heads.push(DraftHead {
                lane: id.clone(),
                group,
                at: [x, y],
                cells: grid.oriented_box_cells(x, y, h, 2.0, width),
            });
        }
    }
    (stop_lines, heads)
}

/// What each link attends to: its path and the start of its exit, and for every conflicting
/// movement that can have green with it, that approach's last stretch and path, or the
/// crosswalk.
fn attend_sets(
    j: &Junction,
    tl: Option<&TlLogic>,
    lanes: &Lanes,
    crosswalks: &BTreeMap<String, (Vec<String>, Strip)>,
    crossing_links: &BTreeMap<usize, String>,
    links: &mut BTreeMap<usize, DraftLink>,
) {
    let green_phases = |index: usize| -> Vec<bool> {
        tl.map(|t| {
            t.phases
                .iter()
                .map(|p| matches!(p.state.as_bytes().get(index), Some(b'G' | b'g')))
                .collect()
        })
        .unwrap_or_default()
    };
    // Without a signal every conflicting movement can come at any time.
    let co_green = |a: usize, b: usize| {
        let (ga, gb) = (green_phases(a), green_phases(b));
        tl.is_none() || ga.iter().zip(&gb).any(|(x, y)| *x && *y)
    };
    let strips = &lanes.strips;
    let attend: BTreeMap<usize, Vec<usize>> = links
        .keys()
        .map(|&i| {
            let l = &links[&i];
            let mut cells: Vec<usize> = Vec::new();
            let add_path = |link: &DraftLink, cells: &mut Vec<usize>| {
                for p in &link.path {
                    cells.extend(strips[p].cells.iter().map(|(c, _)| *c));
                }
            };
            add_path(l, &mut cells);
            if let Some(exit) = strips.get(&l.to_lane) {
                cells.extend(
                    exit.cells
                        .iter()
                        .filter(|(_, s)| *s <= EXIT_ATTEND_M)
                        .map(|(c, _)| *c),
                );
            }
            for &f in j.foes.get(i).map(Vec::as_slice).unwrap_or_default() {
                if !co_green(i, f) {
                    continue;
                }
                if let Some(foe) = links.get(&f) {
                    let from = &strips[&foe.from_lane];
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
}

/// Sidewalk strips and walking-area polygons.
fn pedestrian_areas(net: &Net, grid: &Grid) -> (Vec<Strip>, Vec<Vec<[f64; 2]>>) {
    let mut sidewalks = Vec::new();
    let mut walking_areas = Vec::new();
    for l in net.lanes.values().filter(|l| l.pedestrian_only) {
        match net.edges.get(&l.edge).map(|e| e.function) {
            Some(EdgeFunction::Normal) => sidewalks.push(strip(grid, l)),
            Some(EdgeFunction::WalkingArea) => walking_areas.push(l.shape.clone()),
            _ => {}
        }
    }
    (sidewalks, walking_areas)
}

/// The string-keyed parts as the indexed map: lanes in id order (their index is what map
/// matching returns), links in SUMO index order, groups as [`GroupId`]s, every cross
/// reference an index; then the lanes' attention sets and the matcher.
#[allow(clippy::too_many_arguments)] // the sections' outputs, once
fn index(
    id: &str,
    grid: Grid,
    groups: &SignalGroups,
    lanes: Lanes,
    links: BTreeMap<usize, DraftLink>,
    crosswalks: BTreeMap<String, (Vec<String>, Strip)>,
    mut stop_lines: BTreeMap<String, StopLine>,
    heads: Vec<DraftHead>,
) -> Layout {
    let group_ids: Vec<String> = groups.ids().map(str::to_owned).collect();
    let group = |g: &str| {
        let at = group_ids
            .binary_search_by(|x| x.as_str().cmp(g))
            .expect("links' groups are the map's groups");
        GroupId(u16::try_from(at).expect("fewer than 65 536 groups"))
    };
    let lane_at: BTreeMap<String, usize> = lanes
        .strips
        .keys()
        .enumerate()
        .map(|(i, id)| (id.clone(), i))
        .collect();
    let link_at: BTreeMap<usize, usize> = links.keys().enumerate().map(|(i, &k)| (k, i)).collect();
    let crosswalks: Vec<Crosswalk> = crosswalks
        .into_iter()
        .map(|(id, (crosses, strip))| Crosswalk { id, crosses, strip })
        .collect();
    let Lanes { strips, mut roles } = lanes;
    let mut lanes: Vec<Lane> = strips
        .into_iter()
        .map(|(id, strip)| {
            let role = match roles.remove(&id).expect("every strip has its role") {
                Role::Internal { link } => Role::Internal {
                    link: link_at[&link],
                },
                r => r,
            };
            let crosswalks = match &role {
                Role::Incoming { edge, .. } => crosswalks
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| c.crosses.iter().any(|e| e == edge))
                    .map(|(i, _)| i)
                    .collect(),
                _ => Vec::new(),
            };
            let (stop_line, stop_bar) = match stop_lines.remove(&id) {
                Some((cells, bar)) => (cells, Some(bar)),
                None => (Vec::new(), None),
            };
            Lane {
                stop_line,
                stop_bar,
                id,
                strip,
                role,
                heads: Vec::new(),
                links: Vec::new(),
                crosswalks,
            }
        })
        .collect();
    let links: Vec<Link> = links
        .into_values()
        .map(|l| Link {
            index: l.index,
            from: lane_at[&l.from_lane],
            to_lane: l.to_lane,
            movement: l.movement,
            path: l
                .path
                .iter()
                .filter_map(|p| lane_at.get(p).copied())
                .collect(),
            group: l.group.as_deref().map(group),
            attend: l.attend,
        })
        .collect();
    for (i, l) in links.iter().enumerate() {
        lanes[l.from].links.push(i);
    }
    let heads: Vec<SignalHead> = heads
        .into_iter()
        .map(|h| SignalHead {
            lane: lane_at[&h.lane],
            group: group(&h.group),
            at: h.at,
            cells: h.cells,
        })
        .collect();
    for (i, h) in heads.iter().enumerate() {
        lanes[h.lane].heads.push(i);
    }
    let attention = lane_attention(
        &lanes,
        &links,
        &heads,
        &crosswalks,
        grid.len(),
        MAX_PRECOMPUTED_LINKS,
    );
    let matcher = Matcher::new(&grid, &lanes);
    let by_id = lanes
        .iter()
        .enumerate()
        .map(|(i, l)| (l.id.clone(), i))
        .collect();
    Layout {
        id: id.to_owned(),
        grid,
        lanes,
        links,
        heads,
        crosswalks,
        groups: group_ids,
        sidewalks: Vec::new(),
        walking_areas: Vec::new(),
        junction_shape: Vec::new(),
        other_junctions: Vec::new(),
        x1: Vec::new(),
        mirrored: None,
        by_id,
        matcher,
        attention,
    }
}

/// X1: every class painted in its layer, later layers covering earlier ones.
fn draw_x1(layout: &Layout) -> Vec<f32> {
    let g = &layout.grid;
    let mut x1 = vec![StaticClass::Background; g.len()];
    let mut paint = |cells: &mut dyn Iterator<Item = usize>, class: StaticClass| {
        for c in cells {
            x1[c] = class;
        }
    };
    for s in &layout.sidewalks {
        paint(&mut s.cells.iter().map(|(c, _)| *c), StaticClass::Sidewalk);
    }
    for w in &layout.walking_areas {
        paint(
            &mut g.polygon_cells(w).into_iter(),
            StaticClass::WalkingArea,
        );
    }
    for shape in std::iter::once(&layout.junction_shape).chain(&layout.other_junctions) {
        paint(
            &mut g.polygon_cells(shape).into_iter(),
            StaticClass::Junction,
        );
    }
    for cw in &layout.crosswalks {
        paint(
            &mut cw.strip.cells.iter().map(|(c, _)| *c),
            StaticClass::Crosswalk,
        );
    }
    for lane in &layout.lanes {
        let class = match &lane.role {
            Role::Outgoing => StaticClass::Outgoing,
            Role::Internal { .. } => continue,
            // Another junction's internal lanes lie on its outline, drawn as junction.
            Role::Other { .. } if lane.id.starts_with(':') => continue,
            // A lane that connects nowhere in the net leads out of it.
            Role::Other { movements } if movements.is_empty() => StaticClass::Outgoing,
            Role::Incoming { movements, .. } | Role::Other { movements } => lane_class(movements),
        };
        paint(&mut lane.strip.cells.iter().map(|(c, _)| *c), class);
    }
    for lane in &layout.lanes {
        paint(&mut lane.stop_line.iter().copied(), StaticClass::StopLine);
    }
    for h in &layout.heads {
        paint(&mut h.cells.iter().copied(), StaticClass::SignalHead);
    }
    x1.into_iter().map(|c| c as u8 as f32 / MAX_CODE).collect()
}

/// The link index of a connection at an unsignalised `junction` from its first internal lane.
/// SUMO names an internal edge after the link index of its first lane and gives each further
/// lane the next link: `:J_4_0` is link 4, `:J_4_1` link 5 (no edge `:J_5` then exists).
pub(super) fn internal_link_index(junction: &str, via: Option<&str>) -> Option<usize> {
    let rest = via?
        .strip_prefix(':')?
        .strip_prefix(junction)?
        .strip_prefix('_')?;
    let (edge, lane) = rest.split_once('_')?;
    let (edge, lane): (usize, usize) = (edge.parse().ok()?, lane.parse().ok()?);
    edge.checked_add(lane)
}

pub(super) fn lane_class(movements: &BTreeSet<Movement>) -> StaticClass {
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
