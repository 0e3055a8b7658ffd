//! Traffic for a junction one has only a net of: a Poisson flow over every vehicle movement its
//! connections allow, and pedestrians over each of its crosswalks — the demand model the
//! shipped family's generator (`scripts/gen-scenarios.py`) uses, derived from the net instead
//! of from a geometry's description.
//!
//! Rates, at density scale 1: per approach lane with a connection of that direction, 100 veh/h
//! straight, 45 left, 75 right (the family's; in left-hand traffic 75 left and 45 right), shared
//! among the exits it reaches that way; a U-turn 10 veh/h per approach that has one (netconvert
//! builds turnarounds by default; few take them). At every other junction inside the area of
//! interest (a side street's, a neighbouring junction's), 30 veh/h over each movement that no
//! flow through the junction takes — into and out of the side streets, the family's side-road
//! rate. Pedestrians 36 per hour each way over each crosswalk (a divided road's two one-way
//! crosswalks, either side of its median, walked as one). Bicycles over every approach they
//! may ride — along its bicycle lane, else sharing its car lanes (as in a city street): 30 an
//! hour straight on per approach (the family's bicycle flows), 10 left and 10 right where
//! their lanes connect that way, each shared among the exits. Each route starts up to
//! [`REACH_M`] before the junction and ends up to as far after it, following the net's
//! connections between lanes of its mode (straight on where there is a choice), so vehicles
//! enter and leave the area of interest at speed rather than appear in it.

use std::collections::{BTreeMap, BTreeSet};

use crate::map::net::{Connection, EdgeFunction, Net};

/// Vehicles per hour, per approach lane with a connection of the direction.
const STRAIGHT_PER_LANE_H: f64 = 100.0;
const LEFT_PER_LANE_H: f64 = 45.0;
const RIGHT_PER_LANE_H: f64 = 75.0;
/// Vehicles per hour per approach with a turnaround.
const UTURN_PER_APPROACH_H: f64 = 10.0;
/// Vehicles per hour over a movement at another junction of the area that no flow through the
/// junction takes (the family's side-road flows, `exp(0.00833)` per second).
const SIDE_PER_MOVEMENT_H: f64 = 30.0;
/// Bicycles per hour straight on, per approach bicycles may ride (the family's `exp(0.00833)`
/// over its bicycle lanes).
const BICYCLES_STRAIGHT_PER_APPROACH_H: f64 = 30.0;
/// Bicycles per hour turning left, and as many right, per approach with such a connection for
/// them: a third of the straight rate (the family's bicycles only go straight on; this is
/// ours, not a measured split).
const BICYCLES_TURNING_PER_APPROACH_H: f64 = 10.0;
/// Pedestrians per hour, each way over one crosswalk (the family's `exp(0.01)` per second).
const WALKERS_PER_H: f64 = 36.0;
/// How far a route reaches before and after the junction, m: beyond the default area's corner
/// (50 m half side: 71 m), so a vehicle is seen entering it.
pub const REACH_M: f64 = 150.0;
/// Where a walker starts and ends on the sidewalks either side of a crosswalk, m from the
/// junction (at most half the edge).
const WALK_FROM_JUNCTION_M: f64 = 12.0;
/// Crosswalks over two carriageways of one divided road lie a median apart, m.
const PAIRED_CROSSINGS_M: f64 = 30.0;

#[derive(Debug, thiserror::Error)]
pub enum DemandError {
    #[error("the net has no junction {junction:?}; {candidates}")]
    UnknownJunction {
        junction: String,
        candidates: String,
    },
    #[error("no junction named, and the net has {0}: name one with --junction ({1})")]
    NoDefaultJunction(&'static str, String),
    #[error(
        "junction {0:?} has no vehicle movement: no connection between car lanes of two road edges passes it"
    )]
    NoMovement(String),
}

/// A movement's direction, SUMO's connection `dir` grouped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Turn {
    Straight,
    Left,
    Right,
    UTurn,
}

impl Turn {
    fn from_sumo_dir(dir: &str) -> Option<Self> {
        match dir {
            "s" => Some(Self::Straight),
            "l" | "L" => Some(Self::Left),
            "r" | "R" => Some(Self::Right),
            "t" => Some(Self::UTurn),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Straight => "straight",
            Self::Left => "left",
            Self::Right => "right",
            Self::UTurn => "U-turn",
        }
    }
}

/// Vehicles over one movement: from `approach` to `exit` through `junction` (the scenario's, or
/// another inside the area), on `route`.
#[derive(Debug, Clone, PartialEq)]
pub struct Flow {
    pub junction: String,
    pub approach: String,
    pub exit: String,
    pub turn: Turn,
    /// Edge ids, consecutive by the net's connections; contains `approach` then `exit`.
    pub route: Vec<String>,
    pub per_hour: f64,
}

/// Pedestrians over one crosswalk, one way: from the sidewalk of `from` to that of `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct Walk {
    pub crossing: String,
    pub from: String,
    /// m from the start of `from` (negative: from its end), as SUMO's `departPos`.
    pub from_pos: f64,
    pub to: String,
    pub to_pos: f64,
    pub per_hour: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Demand {
    pub junction: String,
    pub flows: Vec<Flow>,
    /// Bicycles: along the bicycle lanes, or sharing the car lanes where an approach has none.
    pub bicycles: Vec<Flow>,
    pub walks: Vec<Walk>,
    /// Crosswalks no walk is written over: one over a one-way road with no crosswalk over a
    /// second carriageway near it, or between edges without sidewalks.
    pub skipped_crossings: Vec<String>,
}

/// The junction to centre a scenario on when none is named: the net's one signalised junction,
/// else its one junction of three or more approaches; an error listing the candidates when
/// there are several or none.
pub fn default_junction(net: &Net) -> Result<String, DemandError> {
    let signalised: Vec<&str> = net
        .junctions
        .values()
        .filter(|j| j.kind == "traffic_light")
        .map(|j| j.id.as_str())
        .collect();
    let none = |why| Err(DemandError::NoDefaultJunction(why, net.crossroads()));
    match signalised.as_slice() {
        [one] => Ok((*one).to_owned()),
        [] => {
            let crossroads: Vec<&str> = net.crossroads_ids().map(|(j, _)| j.id.as_str()).collect();
            match crossroads.as_slice() {
                [one] => Ok((*one).to_owned()),
                [] => none("no signalised junction and none of three or more approaches"),
                _ => none("no signalised junction and several of three or more approaches"),
            }
        }
        _ => none("several signalised junctions"),
    }
}

/// The junction `name` names ([`Net::junction_named`]): its id, or the `cluster_…` an
/// OpenStreetMap node was joined into.
pub fn find_junction(net: &Net, name: &str) -> Result<String, DemandError> {
    net.junction_named(name)
        .map(str::to_owned)
        .ok_or_else(|| DemandError::UnknownJunction {
            junction: name.to_owned(),
            candidates: net.crossroads(),
        })
}

/// The demand at `junction` of `net`, with an area of interest of `area_half_size_m` around it
/// (the other junctions inside it get their side streets' traffic).
pub fn at_junction(
    net: &Net,
    junction: &str,
    area_half_size_m: f64,
) -> Result<Demand, DemandError> {
    let Some(centre) = net.junctions.get(junction) else {
        return Err(DemandError::UnknownJunction {
            junction: junction.to_owned(),
            candidates: net.crossroads(),
        });
    };
    // The rates are the family's, whose traffic keeps right: in left-hand traffic the left
    // turn is the near-side one and takes the right turn's rate, and the other way round.
    let near_far = |right_hand: f64, left_hand: f64| match net.left_hand {
        true => left_hand,
        false => right_hand,
    };
    let roads = Roads::new(net, Mode::Car);
    let movements = roads.movements(junction);
    if movements.is_empty() {
        return Err(DemandError::NoMovement(junction.to_owned()));
    }
    let mut flows = Vec::new();
    for ((approach, turn), exits) in &movements {
        // The approach lanes that turn this way, their demand shared among the exits.
        let lanes: BTreeSet<usize> = exits.values().flatten().copied().collect();
        let total = match turn {
            Turn::Straight => STRAIGHT_PER_LANE_H * lanes.len() as f64,
            Turn::Left => near_far(LEFT_PER_LANE_H, RIGHT_PER_LANE_H) * lanes.len() as f64,
            Turn::Right => near_far(RIGHT_PER_LANE_H, LEFT_PER_LANE_H) * lanes.len() as f64,
            Turn::UTurn => UTURN_PER_APPROACH_H,
        };
        for exit in exits.keys() {
            let mut route = roads.upstream(approach);
            route.extend(roads.downstream(exit));
            flows.push(Flow {
                junction: junction.to_owned(),
                approach: (*approach).to_owned(),
                exit: (*exit).to_owned(),
                turn: *turn,
                route,
                per_hour: total / exits.len() as f64,
            });
        }
    }
    // The other junctions inside the area: the movements the flows above pass straight
    // through are theirs already; each other one (into or out of a side street, a turn at the
    // neighbouring junction) gets the side-road rate. No U-turns there.
    let taken: BTreeSet<(&str, &str)> = flows
        .iter()
        .flat_map(|f| f.route.windows(2))
        .map(|pair| (pair[0].as_str(), pair[1].as_str()))
        .collect();
    let mut side = Vec::new();
    for other in net.junctions.values().filter(|o| {
        o.id != junction
            && o.kind != "internal"
            && (o.x - centre.x).abs() <= area_half_size_m
            && (o.y - centre.y).abs() <= area_half_size_m
    }) {
        for ((approach, turn), exits) in roads.movements(&other.id) {
            if turn == Turn::UTurn {
                continue;
            }
            for exit in exits.keys().filter(|e| !taken.contains(&(approach, **e))) {
                let mut route = roads.upstream(approach);
                route.extend(roads.downstream(exit));
                side.push(Flow {
                    junction: other.id.clone(),
                    approach: approach.to_owned(),
                    exit: (*exit).to_owned(),
                    turn,
                    route,
                    per_hour: SIDE_PER_MOVEMENT_H,
                });
            }
        }
    }
    flows.extend(side);

    // Bicycles over every approach they may ride, on its bicycle lane where it has one (its
    // car lanes then disallow them), else sharing its car lanes.
    let cycleways = Roads::new(net, Mode::Bicycle);
    let mut bicycles = Vec::new();
    for ((approach, turn), exits) in cycleways.movements(junction) {
        let total = match turn {
            Turn::Straight => BICYCLES_STRAIGHT_PER_APPROACH_H,
            Turn::Left | Turn::Right => BICYCLES_TURNING_PER_APPROACH_H,
            Turn::UTurn => continue,
        };
        for exit in exits.keys() {
            let mut route = cycleways.upstream(approach);
            route.extend(cycleways.downstream(exit));
            bicycles.push(Flow {
                junction: junction.to_owned(),
                approach: approach.to_owned(),
                exit: (*exit).to_owned(),
                turn,
                route,
                per_hour: total / exits.len() as f64,
            });
        }
    }

    let (walks, skipped_crossings) = walks(net, &roads, junction);
    Ok(Demand {
        junction: junction.to_owned(),
        flows,
        bicycles,
        walks,
        skipped_crossings,
    })
}

/// Walker flows over the crosswalks at `junction`, and the crosswalks left without any.
fn walks(net: &Net, roads: &Roads<'_>, junction: &str) -> (Vec<Walk>, Vec<String>) {
    // A crosswalk over a two-way road joins the sidewalks of its two edges. One over a one-way
    // road — a carriageway of a divided road, as OSM maps them — reaches a median: it is
    // walked together with the nearest such crosswalk over another carriageway (within
    // PAIRED_CROSSINGS_M), from one carriageway's sidewalk to the other's.
    let mut sides: Vec<(String, String, String)> = Vec::new();
    let mut singles: Vec<(&str, &str, [f64; 2])> = Vec::new();
    let mut skipped_crossings = Vec::new();
    let prefix = format!(":{junction}_");
    for crossing in net.crossings().filter(|c| c.id.starts_with(&prefix)) {
        match crossing.crossing_edges.as_slice() {
            [a, b] => sides.push((crossing.id.clone(), a.clone(), b.clone())),
            [a] => match roads.centre(&crossing.id) {
                Some(at) => singles.push((crossing.id.as_str(), a.as_str(), at)),
                None => skipped_crossings.push(crossing.id.clone()),
            },
            _ => skipped_crossings.push(crossing.id.clone()),
        }
    }
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for i in 0..singles.len() {
        for j in i + 1..singles.len() {
            let (p, q) = (singles[i].2, singles[j].2);
            let d = (p[0] - q[0]).hypot(p[1] - q[1]);
            if d <= PAIRED_CROSSINGS_M && singles[i].1 != singles[j].1 {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut used = vec![false; singles.len()];
    for (_, i, j) in pairs {
        if used[i] || used[j] {
            continue;
        }
        used[i] = true;
        used[j] = true;
        sides.push((
            format!(
                "{}+{}",
                singles[i].0,
                singles[j].0.trim_start_matches(&prefix)
            ),
            singles[i].1.to_owned(),
            singles[j].1.to_owned(),
        ));
    }
    skipped_crossings.extend(
        singles
            .iter()
            .zip(&used)
            .filter(|(_, u)| !**u)
            .map(|(s, _)| s.0.to_owned()),
    );
    let mut walks = Vec::new();
    for (crossing, a, b) in sides {
        let (Some(pa), Some(pb)) = (roads.walk_pos(&a, junction), roads.walk_pos(&b, junction))
        else {
            skipped_crossings.push(crossing);
            continue;
        };
        for ((from, from_pos), (to, to_pos)) in [((&a, pa), (&b, pb)), ((&b, pb), (&a, pa))] {
            walks.push(Walk {
                crossing: crossing.clone(),
                from: from.clone(),
                from_pos,
                to: to.clone(),
                to_pos,
                per_hour: WALKERS_PER_H,
            });
        }
    }
    skipped_crossings.sort();
    (walks, skipped_crossings)
}

/// (approach, turn) → exit → approach lanes.
type Movements<'a> = BTreeMap<(&'a str, Turn), BTreeMap<&'a str, BTreeSet<usize>>>;

/// Whose lanes a route takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Lanes that take passenger cars.
    Car,
    /// Lanes bicycles may use: bicycle lanes and cycleways, and the car lanes of a road
    /// without one.
    Bicycle,
}

/// The net's road edges and the connections between their lanes of one mode, indexed by the
/// edge they leave and the edge they enter (a city net has some 10⁵ connections, and every
/// step of every route looks one up).
struct Roads<'a> {
    net: &'a Net,
    leaving: BTreeMap<&'a str, Vec<&'a Connection>>,
    entering: BTreeMap<&'a str, Vec<&'a Connection>>,
}

impl<'a> Roads<'a> {
    fn new(net: &'a Net, mode: Mode) -> Self {
        let road = |edge: &str| {
            net.edges
                .get(edge)
                .is_some_and(|e| e.function == EdgeFunction::Normal)
        };
        let of_mode = |edge: &str, index: usize| {
            net.edges
                .get(edge)
                .and_then(|e| e.lanes.get(index))
                .and_then(|id| net.lanes.get(id))
                .is_some_and(|l| match mode {
                    Mode::Car => l.vehicle,
                    Mode::Bicycle => l.bicycle,
                })
        };
        let mut leaving: BTreeMap<&str, Vec<&Connection>> = BTreeMap::new();
        let mut entering: BTreeMap<&str, Vec<&Connection>> = BTreeMap::new();
        for c in net.connections.iter().filter(|c| {
            road(&c.from)
                && road(&c.to)
                && of_mode(&c.from, c.from_lane)
                && of_mode(&c.to, c.to_lane)
        }) {
            leaving.entry(c.from.as_str()).or_default().push(c);
            entering.entry(c.to.as_str()).or_default().push(c);
        }
        Self {
            net,
            leaving,
            entering,
        }
    }

    /// The movements of the mode through `junction`: (approach, turn) → exit → the approach lanes
    /// with a connection to it.
    fn movements(&self, junction: &str) -> Movements<'a> {
        let mut movements = Movements::new();
        let approaches = self.net.incoming_edges(junction);
        for c in approaches.flat_map(|e| self.leaving.get(e.id.as_str()).into_iter().flatten()) {
            let Some(turn) = Turn::from_sumo_dir(&c.dir) else {
                continue;
            };
            movements
                .entry((c.from.as_str(), turn))
                .or_default()
                .entry(c.to.as_str())
                .or_default()
                .insert(c.from_lane);
        }
        movements
    }

    /// m.
    fn length(&self, edge: &str) -> f64 {
        self.net.edges[edge]
            .lanes
            .first()
            .and_then(|l| self.net.lanes.get(l))
            .map_or(0.0, |l| l.length)
    }

    /// The next edge on from `edge` (forward) or before it (backward): straight on where there
    /// is a choice, else the first by id; never a U-turn.
    fn neighbour(&self, edge: &str, forward: bool) -> Option<&'a str> {
        let index = if forward {
            &self.leaving
        } else {
            &self.entering
        };
        let mut best: Option<(bool, &'a str)> = None;
        for c in index
            .get(edge)
            .into_iter()
            .flatten()
            .filter(|c| c.dir != "t")
        {
            let there = if forward { &c.to } else { &c.from };
            if there == edge {
                continue;
            }
            let candidate = (c.dir != "s", there.as_str());
            if best.is_none_or(|b| candidate < b) {
                best = Some(candidate);
            }
        }
        best.map(|(_, e)| e)
    }

    /// Edges leading to `approach` over up to [`REACH_M`], ending with it.
    fn upstream(&self, approach: &str) -> Vec<String> {
        let mut route = vec![approach.to_owned()];
        let mut reach = self.length(approach);
        while reach < REACH_M {
            let Some(prev) = self.neighbour(&route[0], false) else {
                break;
            };
            if route.iter().any(|e| e == prev) {
                break;
            }
            reach += self.length(prev);
            route.insert(0, prev.to_owned());
        }
        route
    }

    /// `exit` and the edges after it over up to [`REACH_M`].
    fn downstream(&self, exit: &str) -> Vec<String> {
        let mut route = vec![exit.to_owned()];
        let mut reach = self.length(exit);
        while reach < REACH_M {
            let Some(next) = self.neighbour(route.last().expect("not empty"), true) else {
                break;
            };
            if route.iter().any(|e| e == next) {
                break;
            }
            reach += self.length(next);
            route.push(next.to_owned());
        }
        route
    }

    /// The middle of a crosswalk's centre line.
    fn centre(&self, crossing: &str) -> Option<[f64; 2]> {
        let lane = self
            .net
            .lanes
            .get(self.net.edges.get(crossing)?.lanes.first()?)?;
        let n = lane.shape.len() as f64;
        let sum = lane
            .shape
            .iter()
            .fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
        Some([sum[0] / n, sum[1] / n])
    }

    /// Where a walker stands on `edge`'s sidewalk near `junction` (SUMO's position: negative
    /// counts from the edge's end); `None` if the edge has no sidewalk or does not touch it.
    fn walk_pos(&self, edge: &str, junction: &str) -> Option<f64> {
        let e = self.net.edges.get(edge)?;
        let sidewalk = e
            .lanes
            .iter()
            .filter_map(|l| self.net.lanes.get(l))
            .any(|l| l.pedestrian_only);
        if !sidewalk {
            return None;
        }
        let d = WALK_FROM_JUNCTION_M.min(self.length(edge) / 2.0);
        if e.to.as_deref() == Some(junction) {
            Some(-d)
        } else if e.from.as_deref() == Some(junction) {
            Some(d)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    fn net(dir: &str) -> Net {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let s = crate::scenario::Scenario::load(&root.join(dir)).unwrap();
        Net::from_file(&s.net).unwrap()
    }

    #[test]
    fn every_movement_of_the_shipped_intersection_gets_a_flow() {
        let net = net("scenarios/intersection");
        let d = at_junction(&net, "C", 50.0).unwrap();
        // Four arms, each with straight, left and right exits.
        let mut turns = BTreeMap::new();
        for f in &d.flows {
            *turns.entry(f.turn).or_insert(0) += 1;
            let at = f.route.iter().position(|e| *e == f.approach).unwrap();
            assert_eq!(f.route[at + 1], f.exit, "{f:?}");
            assert_eq!(
                net.movement(&f.approach, &f.exit).is_some(),
                f.turn != Turn::UTurn
            );
            // Consecutive by the net's connections.
            for pair in f.route.windows(2) {
                assert!(
                    net.connections
                        .iter()
                        .any(|c| c.from == pair[0] && c.to == pair[1]),
                    "{pair:?}"
                );
            }
        }
        assert_eq!(turns[&Turn::Straight], 4, "{turns:?}");
        assert_eq!(turns[&Turn::Left], 4, "{turns:?}");
        assert_eq!(turns[&Turn::Right], 4, "{turns:?}");
        // A crosswalk on every arm, walked both ways.
        assert_eq!(d.walks.len(), 8, "{:?}", d.walks);
        assert!(d.skipped_crossings.is_empty());
        for w in &d.walks {
            assert!(w.from_pos.abs() <= WALK_FROM_JUNCTION_M && w.from_pos != 0.0);
        }
    }

    #[test]
    fn rates_follow_the_approach_lanes() {
        let net = net("scenarios/intersection");
        let d = at_junction(&net, "C", 50.0).unwrap();
        // Connections between car lanes (not a sidewalk's into a walking area).
        let car = |edge: &str, index: usize| {
            net.edges[edge]
                .lanes
                .get(index)
                .is_some_and(|l| net.lanes[l].vehicle)
        };
        for f in &d.flows {
            let these: Vec<_> = net
                .connections
                .iter()
                .filter(|c| {
                    c.from == f.approach
                        && Turn::from_sumo_dir(&c.dir) == Some(f.turn)
                        && !c.to.starts_with(':')
                        && car(&c.from, c.from_lane)
                })
                .collect();
            let lanes: BTreeSet<usize> = these.iter().map(|c| c.from_lane).collect();
            let exits: BTreeSet<&str> = these.iter().map(|c| c.to.as_str()).collect();
            let per_lane = match f.turn {
                Turn::Straight => STRAIGHT_PER_LANE_H,
                Turn::Left => LEFT_PER_LANE_H,
                Turn::Right => RIGHT_PER_LANE_H,
                Turn::UTurn => continue,
            };
            let want = per_lane * lanes.len() as f64 / exits.len() as f64;
            assert!((f.per_hour - want).abs() < 1e-9, "{f:?}: {want}");
        }
        // E2C: three car lanes straight on (and a sidewalk, which is no lane for a car).
        let e2c = d
            .flows
            .iter()
            .find(|f| f.approach == "E2C" && f.turn == Turn::Straight);
        assert_eq!(e2c.map(|f| f.per_hour), Some(3.0 * STRAIGHT_PER_LANE_H));
    }

    #[test]
    fn a_route_reaches_beyond_a_neighbouring_junction() {
        // The side-road map: its main road passes a second junction inside the area.
        let s = crate::scenario::Scenario::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/side-road"),
        )
        .unwrap();
        let net = Net::from_file(&s.net).unwrap();
        let d = at_junction(&net, &s.junction, s.aoi_half_size_m).unwrap();
        assert!(
            d.flows.iter().any(|f| f.route.len() > 2),
            "{:?}",
            d.flows.iter().map(|f| &f.route).collect::<Vec<_>>()
        );
    }

    #[test]
    fn left_hand_traffic_gets_the_mirror_image_s_demand() {
        // The shipped intersection mirrored into left-hand traffic: each flow is the
        // original's, its turn the other way (the near-side left takes the right's rate).
        let right = net("scenarios/intersection");
        let left = right.mirrored(right.junctions["C"].x);
        let (r, l) = (
            at_junction(&right, "C", 50.0).unwrap(),
            at_junction(&left, "C", 50.0).unwrap(),
        );
        assert_eq!(r.flows.len(), l.flows.len());
        for f in &r.flows {
            let g = l
                .flows
                .iter()
                .find(|g| (&g.approach, &g.exit) == (&f.approach, &f.exit))
                .unwrap();
            let turn = match f.turn {
                Turn::Left => Turn::Right,
                Turn::Right => Turn::Left,
                t => t,
            };
            assert_eq!((g.turn, g.per_hour), (turn, f.per_hour), "{f:?}");
        }
    }

    #[test]
    fn a_side_street_inside_the_area_gets_traffic() {
        // side-road: side road D joins the east arm at K, 32 m from the centre J.
        let net = net("scenarios/side-road");
        let d = at_junction(&net, "J", 50.0).unwrap();
        let side: BTreeSet<(&str, &str)> = d
            .flows
            .iter()
            .filter(|f| f.junction == "K")
            .map(|f| (f.approach.as_str(), f.exit.as_str()))
            .collect();
        // Into and out of the side road from both sides; the main road's movements at K are
        // the flows through J's already.
        let want = BTreeSet::from([
            ("D2K", "K2J"),
            ("D2K", "K2E"),
            ("E2K", "K2D"),
            ("J2K", "K2D"),
        ]);
        assert_eq!(side, want);
        for f in d.flows.iter().filter(|f| f.junction == "K") {
            assert_eq!(f.per_hour, SIDE_PER_MOVEMENT_H);
            // Left out of the side road towards J, and on through J.
            if f.exit == "K2J" {
                assert_eq!(f.route, ["D2K", "K2J", "J2W"]);
            }
        }
        // Nothing through J but the movements of its own approaches.
        assert!(
            d.flows
                .iter()
                .filter(|f| f.junction == "J")
                .all(|f| net.edges[&f.approach].to.as_deref() == Some("J"))
        );
        // A smaller area leaves K (32 m away) outside, and its side road without traffic.
        let small = at_junction(&net, "J", 30.0).unwrap();
        assert!(small.flows.iter().all(|f| f.junction == "J"));
        assert_eq!(small.flows.len(), d.flows.len() - 4);
    }

    #[test]
    fn bicycles_ride_the_bicycle_lanes_and_turn() {
        // bike-lanes: a bicycle lane on every arm; its car lanes disallow bicycles.
        let net = net("scenarios/bike-lanes");
        let d = at_junction(&net, "J", 50.0).unwrap();
        let straight: BTreeSet<(&str, &str)> = d
            .bicycles
            .iter()
            .filter(|f| f.turn == Turn::Straight)
            .map(|f| (f.approach.as_str(), f.exit.as_str()))
            .collect();
        let want = BTreeSet::from([
            ("E2J", "J2W"),
            ("N2J", "J2S"),
            ("S2J", "J2N"),
            ("W2J", "J2E"),
        ]);
        assert_eq!(straight, want);
        for f in &d.bicycles {
            let rate = match f.turn {
                Turn::Straight => BICYCLES_STRAIGHT_PER_APPROACH_H,
                _ => BICYCLES_TURNING_PER_APPROACH_H,
            };
            assert_eq!(f.per_hour, rate, "{f:?}");
            assert_ne!(f.turn, Turn::UTurn);
            // Bicycle lane to bicycle lane, never over a car lane.
            assert!(net.connections.iter().any(|c| {
                c.from == f.approach
                    && c.to == f.exit
                    && net.lanes[&net.edges[&c.from].lanes[c.from_lane]].bicycle_only
                    && net.lanes[&net.edges[&c.to].lanes[c.to_lane]].bicycle_only
            }));
        }
        // The cars keep their flow straight on.
        assert!(
            d.flows
                .iter()
                .any(|f| f.approach == "E2J" && f.exit == "J2W")
        );
    }

    /// Where no bicycle lane runs, bicycles share the car lanes, as on a city street: every
    /// movement but the U-turns, at the bicycles' rates, on the cars' routes.
    #[test]
    fn bicycles_share_the_car_lanes_of_roads_without_a_bicycle_lane() {
        let net = net("scenarios/intersection");
        let d = at_junction(&net, "C", 50.0).unwrap();
        let car_movements: BTreeSet<(&str, &str, Turn)> = d
            .flows
            .iter()
            .filter(|f| f.turn != Turn::UTurn)
            .map(|f| (f.approach.as_str(), f.exit.as_str(), f.turn))
            .collect();
        let bike_movements: BTreeSet<(&str, &str, Turn)> = d
            .bicycles
            .iter()
            .map(|f| (f.approach.as_str(), f.exit.as_str(), f.turn))
            .collect();
        assert_eq!(bike_movements, car_movements);
        assert_eq!(d.bicycles.len(), 12, "{:?}", d.bicycles);
        for b in &d.bicycles {
            let car = d
                .flows
                .iter()
                .find(|f| {
                    (f.approach.as_str(), f.exit.as_str()) == (b.approach.as_str(), b.exit.as_str())
                })
                .unwrap();
            assert_eq!(b.route, car.route);
        }
        let per_hour: f64 = d.bicycles.iter().map(|f| f.per_hour).sum();
        assert_eq!(
            per_hour,
            4.0 * (BICYCLES_STRAIGHT_PER_APPROACH_H + 2.0 * BICYCLES_TURNING_PER_APPROACH_H)
        );
    }

    #[test]
    fn an_unknown_junction_is_answered_with_candidates() {
        let net = net("scenarios/intersection");
        let err = at_junction(&net, "X", 50.0).unwrap_err().to_string();
        assert!(
            err.contains("no junction \"X\"") && err.contains("C (4 approaches, signalised)"),
            "{err}"
        );
        assert_eq!(default_junction(&net).unwrap(), "C");
        // Two signalised junctions: which to centre on is the user's to say.
        let mut two = net.clone();
        let mut other = two.junctions["C"].clone();
        other.id = "D".into();
        two.junctions.insert("D".into(), other);
        let err = default_junction(&two).unwrap_err().to_string();
        assert!(
            err.starts_with("no junction named, and the net has several signalised junctions")
                && err.contains("name one with --junction (junctions of three or more"),
            "{err}"
        );
        assert_eq!(find_junction(&net, "C").unwrap(), "C");
        assert!(
            find_junction(&net, ":C_0_0").is_err(),
            "an internal junction"
        );
    }

    #[test]
    fn the_vehicle_types_and_settings_are_the_familys() {
        // scenario::init writes the family generator's vehicle types and simulation settings;
        // the two must not drift.
        let script = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/gen-scenarios.py"),
        )
        .unwrap();
        assert!(
            script.contains(crate::scenario::init::TYPES),
            "init::TYPES differs from the script's CARS"
        );
        assert!(
            script.contains(crate::scenario::init::BIKES),
            "init::BIKES differs from the script's BIKES"
        );
        // And the simulation settings: the script's f-string names the files `{name}.…`.
        let settings = crate::scenario::init::sumocfg("{name}");
        let body = &settings[settings.find("<configuration>").unwrap()..];
        assert!(
            script.contains(body),
            "init::sumocfg differs from the script's"
        );
    }
}
