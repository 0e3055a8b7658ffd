//! The parts of an indexed map ([`Layout`](super::Layout)): its lanes in a `Vec` (a lane's
//! index is [`Position::index`](super::layout::Position::index)), each with its role, stop
//! line, signal heads, links and crosswalks as indices; the links, heads and crosswalks in
//! their own `Vec`s; signal groups as small integers ([`GroupId`]), and a frame's colours
//! resolved to them once per frame ([`Colours`]) so that nothing per vehicle looks up a string.

use std::collections::{BTreeMap, BTreeSet};

use crate::scene::{Movement, SignalColour};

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
    /// Part of the path of link `link` (an index into [`Layout::links`](super::Layout))
    /// through the junction.
    Internal { link: usize },
    /// Leaves the junction.
    Outgoing,
    /// Any other drivable lane in the area: a side road, a driveway, a neighbouring junction's
    /// lanes (its approaches with the movements they allow there; its internal lanes with
    /// none). Attended as an outgoing lane is: from the vehicle's rear on.
    Other { movements: BTreeSet<Movement> },
}

/// A vehicle lane of the map (incoming, internal, outgoing or other).
#[derive(Debug, Clone)]
pub struct Lane {
    /// SUMO's lane id.
    pub id: String,
    pub strip: Strip,
    pub role: Role,
    /// Stop-line cells (incoming lanes; empty for the others).
    pub stop_line: Vec<usize>,
    /// The stop line drawn: across the lane 0.5 m before its end, right end then left end, m
    /// (incoming lanes).
    pub stop_bar: Option<[[f64; 2]; 2]>,
    /// The signal heads at its end, left to right (indices into the map's heads).
    pub heads: Vec<usize>,
    /// The links that start from it, by link index (indices into the map's links).
    pub links: Vec<usize>,
    /// The crosswalks over its edge (indices into the map's crosswalks; incoming lanes).
    pub crosswalks: Vec<usize>,
}

/// A signal group of the map, by its position in the map's sorted group ids.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct GroupId(pub u16);

/// A movement through the junction: one connection from an incoming lane to an outgoing lane.
#[derive(Debug, Clone)]
pub struct Link {
    /// SUMO's link index (the signal state's position, or the junction's request order).
    pub index: usize,
    /// The incoming lane (an index into the map's lanes).
    pub from: usize,
    /// SUMO's id of the lane it leads to.
    pub to_lane: String,
    pub movement: Movement,
    /// Internal lanes of the path, in driving order (indices into the map's lanes).
    pub path: Vec<usize>,
    /// Its signal group; `None` when no phase holds it (free right turns, unsignalised
    /// junctions).
    pub group: Option<GroupId>,
    /// Cells to attend to when taking it: its path, the first 20 m of its exit lane, the last
    /// 40 m and the paths of every conflicting movement that can have green at the same time,
    /// and the crosswalks it crosses. Sorted, unique.
    pub attend: Vec<usize>,
}

/// A signal head at the end of a controlled incoming lane, one per signal group of the lane's
/// links, side by side across the lane (SUMO stores no head positions).
#[derive(Debug, Clone)]
pub struct SignalHead {
    /// The lane it stands at the end of (an index into the map's lanes).
    pub lane: usize,
    pub group: GroupId,
    /// Its centre, 1.5 m past the lane's end, m (where its cells are).
    pub at: [f64; 2],
    pub cells: Vec<usize>,
}

/// A pedestrian crossing.
#[derive(Debug, Clone)]
pub struct Crosswalk {
    /// SUMO's id of the crossing edge.
    pub id: String,
    /// The road edges it crosses.
    pub crosses: Vec<String>,
    pub strip: Strip,
}

/// One frame's signal colours by [`GroupId`]: a group the frame does not name is
/// [`SignalColour::Off`] (as the features have always read a missing group).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Colours(Vec<SignalColour>);

impl Colours {
    /// `signals` (by group id string) for a map whose groups are `groups` (sorted).
    pub fn resolve(groups: &[String], signals: &BTreeMap<String, SignalColour>) -> Self {
        Self(
            groups
                .iter()
                .map(|g| signals.get(g).copied().unwrap_or(SignalColour::Off))
                .collect(),
        )
    }

    pub fn of(&self, g: GroupId) -> SignalColour {
        self.0
            .get(usize::from(g.0))
            .copied()
            .unwrap_or(SignalColour::Off)
    }

    /// The colour a link of `group` shows: links no phase holds are green.
    pub fn link(&self, group: Option<GroupId>) -> SignalColour {
        group.map_or(SignalColour::Green, |g| self.of(g))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_resolve_by_group_and_read_a_missing_group_as_off() {
        let groups = ["ew".to_owned(), "ns".to_owned(), "x".to_owned()];
        let signals = [
            ("ns".to_owned(), SignalColour::Red),
            ("ew".to_owned(), SignalColour::Green),
            ("unknown".to_owned(), SignalColour::Yellow),
        ]
        .into();
        let c = Colours::resolve(&groups, &signals);
        assert_eq!(c.of(GroupId(0)), SignalColour::Green);
        assert_eq!(c.of(GroupId(1)), SignalColour::Red);
        assert_eq!(c.of(GroupId(2)), SignalColour::Off);
        assert_eq!(c.link(None), SignalColour::Green);
        assert_eq!(c.link(Some(GroupId(1))), SignalColour::Red);
    }
}
