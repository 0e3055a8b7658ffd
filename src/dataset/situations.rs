//! The paper's challenging situations, recognised frame by frame from recorded states.
//!
//! A vehicle is *stopped* below 0.5 m/s. It is *at the head* of its lane when no vehicle on the
//! same lane is ahead of it. With `d` its front's distance to the stop line:
//!
//! | situation | rule |
//! |---|---|
//! | unprotected left turn | a left-turner, stopped in the junction (or at the head of its lane, d < 3 m) while its signal is not red, with an oncoming vehicle (opposite approach, not turning left) moving faster than 1 m/s in the junction or within 40 m of it |
//! | pedestrian yield | stopped in the junction or at the head of its lane (d < 10 m), its signal not red (or a right-turner, which no signal holds), with a pedestrian on a crosswalk over its approach or its exit edge |
//! | right-turn merge | a right-turner slower than 2 m/s in the junction or at the head of its lane (d < 8 m) while a vehicle bound for the same exit edge (the cross street's straight traffic) approaches faster than 1 m/s or is in the junction |
//! | stop at red | stopped at the head of its lane (d < 8 m), not turning right, its signal red or yellow |
//! | queue | stopped on an approach less than 10 m behind the vehicle ahead |
//!
//! One vehicle can be in several at once (a left-turner yielding to oncoming traffic and to a
//! pedestrian). An *event* is a maximal run of consecutive frames in one situation.

use std::collections::{BTreeMap, BTreeSet};

use crate::map::net::EdgeFunction;
use crate::map::{Net, SignalGroups};
use crate::scene::{Frame, Movement, SignalColour, Vehicle};

const STOPPED: f64 = 0.5;
/// A right-turner waiting to merge creeps up to the conflict point: below this it is waiting.
const MERGE_CREEP: f64 = 2.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Situation {
    UnprotectedLeftTurn,
    PedestrianYield,
    RightTurnMerge,
    StopAtRed,
    Queue,
}

impl Situation {
    pub const ALL: [Situation; 5] = [
        Situation::UnprotectedLeftTurn,
        Situation::PedestrianYield,
        Situation::RightTurnMerge,
        Situation::StopAtRed,
        Situation::Queue,
    ];

    pub fn label(self) -> &'static str {
        match self {
            Situation::UnprotectedLeftTurn => {
                "left-turner waiting in the junction for oncoming traffic"
            }
            Situation::PedestrianYield => "vehicle stopped for a pedestrian on a crosswalk",
            Situation::RightTurnMerge => "right-turner waiting for a gap",
            Situation::StopAtRed => "stop at red (first in line)",
            Situation::Queue => "queued behind a stopped vehicle",
        }
    }
}

/// Where a vehicle is relative to the junction.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Place<'a> {
    /// On an incoming edge, `to_stop` metres before the stop line.
    Approach { edge: &'a str, to_stop: f64 },
    /// On a path through the junction, coming from `edge`.
    Junction { edge: &'a str },
    /// Past the junction or elsewhere.
    Away,
}

/// Recognises [`Situation`]s at one junction.
pub struct Classifier {
    groups: SignalGroups,
    /// The junction's incoming road edges.
    approaches: BTreeSet<String>,
    lane_length: BTreeMap<String, f64>,
    /// Incoming road edges of the junction → opposite incoming edge.
    opposite: BTreeMap<String, String>,
    /// Internal edge → the incoming edge its path starts from.
    internal_from: BTreeMap<String, String>,
    /// (incoming edge, movement) → outgoing edge.
    exit: BTreeMap<(String, Movement), String>,
    /// Crossing edge → the road edges it crosses.
    crossing: BTreeMap<String, Vec<String>>,
}

impl Classifier {
    pub fn new(net: &Net, junction: &str, groups: SignalGroups) -> Self {
        let incoming: Vec<&str> = net
            .incoming_edges(junction)
            .map(|e| e.id.as_str())
            .collect();
        let heading: BTreeMap<&str, f64> = incoming
            .iter()
            .filter_map(|e| Some((*e, net.heading_at_end(e)?)))
            .collect();
        let mut opposite = BTreeMap::new();
        for (a, ha) in &heading {
            // The approach whose direction of travel is closest to the reverse of this one's.
            let best = heading
                .iter()
                .filter(|(b, _)| b != &a)
                .map(|(b, hb)| {
                    (
                        *b,
                        crate::scene::wrap_angle(hb - ha - std::f64::consts::PI).abs(),
                    )
                })
                .min_by(|x, y| x.1.total_cmp(&y.1));
            if let Some((b, off)) = best
                && off < 0.5
            {
                opposite.insert(a.to_string(), b.to_owned());
            }
        }
        let lane_edge = |lane: &str| net.lanes.get(lane).map(|l| l.edge.clone());
        let mut internal_from = BTreeMap::new();
        let mut exit = BTreeMap::new();
        for c in &net.connections {
            let to_road = net
                .edges
                .get(&c.to)
                .is_some_and(|e| e.function == EdgeFunction::Normal);
            if incoming.contains(&c.from.as_str()) {
                // Sidewalk lanes connect to walking areas, also with dir "s": not an exit.
                if let Some(m) = crate::scene::Movement::from_sumo_dir(&c.dir)
                    && to_road
                {
                    exit.insert((c.from.clone(), m), c.to.clone());
                }
                if let Some(e) = c.via.as_deref().and_then(lane_edge) {
                    internal_from.insert(e, c.from.clone());
                }
            }
        }
        // Paths with an internal stop (left turns, right turns) continue on a second internal
        // edge, reached by a connection from the first.
        for _ in 0..2 {
            for c in &net.connections {
                if let Some(origin) = internal_from.get(&c.from).cloned()
                    && let Some(e) = c.via.as_deref().and_then(lane_edge)
                {
                    internal_from.insert(e, origin);
                }
            }
        }
        let crossing = net
            .crossings()
            .map(|e| (e.id.clone(), e.crossing_edges.clone()))
            .collect();
        let lane_length = net
            .lanes
            .values()
            .filter(|l| {
                net.edges
                    .get(&l.edge)
                    .is_some_and(|e| e.function == EdgeFunction::Normal)
            })
            .map(|l| (l.id.clone(), l.length))
            .collect();
        Self {
            groups,
            approaches: incoming.iter().map(|e| e.to_string()).collect(),
            lane_length,
            opposite,
            internal_from,
            exit,
            crossing,
        }
    }

    fn place<'a>(&'a self, v: &'a Vehicle) -> Place<'a> {
        let edge = v.lane.rsplit_once('_').map_or(v.lane.as_str(), |(e, _)| e);
        if let Some(from) = self.internal_from.get(edge) {
            return Place::Junction { edge: from };
        }
        if self.approaches.contains(edge) {
            let len = self.lane_length.get(&v.lane).copied().unwrap_or(v.lane_pos);
            return Place::Approach {
                edge,
                to_stop: len - v.lane_pos,
            };
        }
        Place::Away
    }

    /// The situations `v` is in at `frame`.
    pub fn classify(&self, frame: &Frame, v: &Vehicle) -> Vec<Situation> {
        let mut out = Vec::new();
        let creeping_right = v.movement == Some(Movement::Right) && v.speed < MERGE_CREEP;
        if v.speed >= STOPPED && !creeping_right {
            return out;
        }
        let place = self.place(v);
        let approach = match place {
            Place::Approach { edge, .. } | Place::Junction { edge } => edge,
            Place::Away => return out,
        };
        // Vehicles ahead on the same lane: (gap from our front to their rear, m).
        let gap_ahead = frame
            .vehicles
            .iter()
            .filter(|o| o.id != v.id && o.lane == v.lane && o.lane_pos > v.lane_pos)
            .map(|o| o.lane_pos - o.length - v.lane_pos)
            .min_by(f64::total_cmp);
        let head = gap_ahead.is_none();
        let at_front = |max_d: f64| match place {
            Place::Junction { .. } => true,
            Place::Approach { to_stop, .. } => head && to_stop < max_d,
            Place::Away => false,
        };
        let signal = v
            .movement
            .and_then(|m| self.groups.group_of(approach, m))
            .and_then(|g| frame.signals.get(g))
            .copied()
            .unwrap_or(SignalColour::Off);
        let may_go = signal != SignalColour::Red || v.movement == Some(Movement::Right);

        if v.movement == Some(Movement::Left) && at_front(3.0) && signal != SignalColour::Red {
            let oncoming = self.opposite.get(approach).is_some_and(|opp| {
                frame.vehicles.iter().any(|o| {
                    o.movement != Some(Movement::Left)
                        && o.speed > 1.0
                        && match self.place(o) {
                            Place::Junction { edge } => edge == opp,
                            Place::Approach { edge, to_stop } => edge == opp && to_stop < 40.0,
                            Place::Away => false,
                        }
                })
            });
            if oncoming {
                out.push(Situation::UnprotectedLeftTurn);
            }
        }
        let pedestrian = may_go && at_front(10.0) && {
            let exit = v
                .movement
                .and_then(|m| self.exit.get(&(approach.to_owned(), m)));
            frame.pedestrians.iter().any(|p| {
                self.crossing
                    .get(&p.edge)
                    .is_some_and(|crossed| crossed.iter().any(|e| e == approach || Some(e) == exit))
            })
        };
        if pedestrian {
            out.push(Situation::PedestrianYield);
        }
        if v.movement == Some(Movement::Right) && at_front(8.0) && {
            // A vehicle bound for the same exit edge (the cross street's straight traffic)
            // is coming: the right-turner waits for a gap in it.
            let exit = self.exit.get(&(approach.to_owned(), Movement::Right));
            exit.is_some()
                && frame.vehicles.iter().any(|o| {
                    o.id != v.id
                        && o.speed > 1.0
                        && match self.place(o) {
                            Place::Junction { edge } | Place::Approach { edge, .. } => {
                                edge != approach
                                    && o.movement
                                        .and_then(|m| self.exit.get(&(edge.to_owned(), m)))
                                        == exit
                            }
                            Place::Away => false,
                        }
                })
        } {
            out.push(Situation::RightTurnMerge);
        }
        if let Place::Approach { to_stop, .. } = place {
            if head
                && to_stop < 8.0
                && v.movement != Some(Movement::Right)
                && matches!(signal, SignalColour::Red | SignalColour::Yellow)
            {
                out.push(Situation::StopAtRed);
            }
            if gap_ahead.is_some_and(|g| g < 10.0) {
                out.push(Situation::Queue);
            }
        }
        out
    }

    /// Counts events (maximal runs of consecutive frames) per situation over an episode.
    pub fn count_events(&self, frames: &[Frame]) -> BTreeMap<Situation, usize> {
        let mut counts: BTreeMap<Situation, usize> =
            Situation::ALL.iter().map(|s| (*s, 0)).collect();
        let mut previous: BTreeMap<&str, Vec<Situation>> = BTreeMap::new();
        for f in frames {
            let mut now = BTreeMap::new();
            for v in f.vehicles.iter().filter(|v| !v.flagged) {
                let s = self.classify(f, v);
                let before = previous.get(v.id.as_str());
                for sit in &s {
                    if !before.is_some_and(|b| b.contains(sit)) {
                        *counts.entry(*sit).or_default() += 1;
                    }
                }
                now.insert(v.id.as_str(), s);
            }
            previous = now;
        }
        counts
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::scene::Pedestrian;
    use std::path::Path;

    fn classifier() -> Classifier {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection");
        let scenario = crate::scenario::Scenario::load(&dir).unwrap();
        let net = Net::from_file(&scenario.net).unwrap();
        let groups = SignalGroups::new(&net, "C", &scenario.signal_groups).unwrap();
        Classifier::new(&net, "C", groups)
    }

    fn at(id: &str, lane: &str, pos: f64, speed: f64, m: Movement) -> Vehicle {
        Vehicle {
            lane: lane.into(),
            lane_pos: pos,
            speed,
            movement: Some(m),
            ..vehicle(id)
        }
    }

    fn frame(vehicles: Vec<Vehicle>, ns: SignalColour, peds: Vec<Pedestrian>) -> Frame {
        let other = if ns == SignalColour::Green {
            SignalColour::Red
        } else {
            SignalColour::Green
        };
        Frame {
            step: 0,
            time: 0.0,
            vehicles,
            pedestrians: peds,
            signals: [("ns".to_owned(), ns), ("ew".to_owned(), other)].into(),
        }
    }

    #[test]
    fn opposite_approaches() {
        let c = classifier();
        assert_eq!(c.opposite["N2C"], "S2C");
        assert_eq!(c.opposite["E2C"], "W2C");
    }

    #[test]
    fn left_turner_waits_for_oncoming_traffic() {
        let c = classifier();
        // N2C_3's path to C2E first runs on internal edge :C_4 (see the net).
        let left = at("l", ":C_4_0", 4.0, 0.0, Movement::Left);
        let oncoming = at("o", "S2C_3", 90.0, 8.0, Movement::Straight);
        let f = frame(vec![left.clone(), oncoming], SignalColour::Green, vec![]);
        assert_eq!(c.classify(&f, &left), [Situation::UnprotectedLeftTurn]);
        // Nobody oncoming: just stopped in the junction, no situation.
        let f = frame(vec![left.clone()], SignalColour::Green, vec![]);
        assert!(c.classify(&f, &left).is_empty());
    }

    #[test]
    fn red_queue_and_right_merge() {
        let c = classifier();
        let len = 106.4;
        let first = at("a", "N2C_2", len - 2.0, 0.0, Movement::Straight);
        let second = at("b", "N2C_2", len - 2.0 - 4.5 - 2.5, 0.0, Movement::Straight);
        let right = at("r", "N2C_1", len - 1.0, 0.0, Movement::Right);
        let f = frame(
            vec![first.clone(), second.clone(), right.clone()],
            SignalColour::Red,
            vec![],
        );
        assert_eq!(c.classify(&f, &first), [Situation::StopAtRed]);
        assert_eq!(c.classify(&f, &second), [Situation::Queue]);
        // Right turns are not held by the signal; with no cross traffic there is no gap to
        // wait for.
        assert!(c.classify(&f, &right).is_empty());
        // Moving vehicles are in none.
        let moving = at("m", "N2C_2", 50.0, 10.0, Movement::Straight);
        assert!(c.classify(&f, &moving).is_empty());
        // E2C's lane 1 goes straight into C2W, where the right-turner merges.
        let cross = at("x", "E2C_1", 80.0, 9.0, Movement::Straight);
        let f = frame(vec![right.clone(), cross], SignalColour::Red, vec![]);
        assert_eq!(c.classify(&f, &right), [Situation::RightTurnMerge]);
    }

    #[test]
    fn pedestrian_on_the_exit_crosswalk() {
        let c = classifier();
        let right = at("r", "N2C_1", 105.0, 0.0, Movement::Right);
        // N2C → C2W: the west crosswalk crosses C2W.
        let crossing_w = net_crossing_over(&c, "C2W");
        let p = Pedestrian {
            id: "p".into(),
            x: -12.0,
            y: 0.0,
            edge: crossing_w,
        };
        let f = frame(vec![right.clone()], SignalColour::Green, vec![p]);
        assert_eq!(c.classify(&f, &right), [Situation::PedestrianYield]);
    }

    fn net_crossing_over(c: &Classifier, edge: &str) -> String {
        c.crossing
            .iter()
            .find(|(_, crossed)| crossed.iter().any(|e| e == edge))
            .map(|(id, _)| id.clone())
            .unwrap()
    }

    #[test]
    fn events_count_runs_not_frames() {
        let c = classifier();
        let len = 106.4;
        let stopped = at("a", "N2C_2", len - 2.0, 0.0, Movement::Straight);
        let moving = at("a", "N2C_2", len - 2.0, 3.0, Movement::Straight);
        let frames: Vec<Frame> = [&stopped, &stopped, &moving, &stopped]
            .into_iter()
            .map(|v| frame(vec![v.clone()], SignalColour::Red, vec![]))
            .collect();
        assert_eq!(c.count_events(&frames)[&Situation::StopAtRed], 2);
    }
}
