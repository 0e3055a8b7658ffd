//! Signal groups: which traffic-light links share a colour, and a group's colour in a SUMO
//! state string.
//!
//! SUMO controls a junction link by link (one state character per link index). Clients speak
//! of signal groups (north–south, the protected left of the west approach). A map's groups are
//! **derived from its program**: the vehicle links (from a lane cars may use, not to a
//! crossing) that show the same colour in every phase form one group, and a link green in
//! every phase (a free right turn) belongs to none. So a protected left is its own group beside
//! the through movement of its approach, an approach with no straight movement still gets its
//! colour, and links of bicycle, bus or tram lanes never decide a vehicle group. Pedestrian
//! crossings are not groups either (pedestrians are seen where they are).
//!
//! A group is named by `scenario.toml`'s `[signal_groups]` where the scenario names it — the
//! name lists incoming edges (`"N2C"`: every held link of the edge) or movements of one
//! (`"N2C:s"`, `:l`, `:r`), which must all lie in one derived group — and otherwise by its links:
//! `"N2C.sl+S2C.sl"` (each incoming edge with the movements, `s` `l` `r`, of its links in the
//! group; `_2`, `_3`, … after a name another group already has). A junction without a traffic
//! light has no groups.

use std::collections::{BTreeMap, BTreeSet};

use crate::map::net::{EdgeFunction, Net};
use crate::scene::{Movement, SignalColour};

#[derive(Debug, thiserror::Error)]
pub enum SignalError {
    #[error("the network has no traffic light {0:?}")]
    NoTrafficLight(String),
    #[error(
        "junction {junction:?}'s incoming links are controlled by several traffic lights ({lights}); one scenario serves one signal plan"
    )]
    SeveralLights { junction: String, lights: String },
    #[error(
        "traffic light {tl:?} controls junction {junction:?}'s incoming links but never shows them anything but green: no signal group for the model to be told a colour of (a program this net's netconvert could not build?)"
    )]
    NoGroups { tl: String, junction: String },
    #[error("signal group {group:?}: {entry:?} names no held vehicle link of traffic light {tl:?}")]
    NoLinks {
        group: String,
        entry: String,
        tl: String,
    },
    #[error(
        "signal group {group:?}: {entry:?} is neither an incoming edge nor `edge:s`, `edge:l` or `edge:r`"
    )]
    BadEntry { group: String, entry: String },
    #[error("signal group {group:?}: its links disagree in phase {phase} ({state:?})")]
    Inconsistent {
        group: String,
        phase: usize,
        state: String,
    },
    #[error("signal groups {first:?} and {second:?} name the same links")]
    SameGroup { first: String, second: String },
    #[error(
        "traffic-light state {state:?} is too short for link {index} or has an unknown character"
    )]
    BadState { state: String, index: usize },
}

/// The longest signal-group name one may give.
pub const MAX_GROUP_NAME_CHARS: usize = 128;

/// Checks a signal-group name a scenario or a registration gives: 1..128 of
/// `[A-Za-z0-9._+#:-]` — the characters of the names maip derives (`N2J.sl+S2J.sl`, an OSM
/// net's `-11.slr+10#1.slr`) and writes (`N.slr+S.slr`), so any of them can be declared. A name
/// travels in JSON and protobuf strings and is shown in the viewer; no quotes, spaces or
/// markup. The message says what is wrong.
pub fn check_group_name(name: &str) -> Result<(), String> {
    super::check_name(name, MAX_GROUP_NAME_CHARS, &['.', '_', '+', '#', ':', '-'])
}

/// The signal groups of one traffic light (none for an unsignalised junction).
#[derive(Debug, Clone, Default)]
pub struct SignalGroups {
    /// The traffic light's id: the junction's own, or another's where netconvert joined
    /// several junctions under one light (`joinedS_…`, a divided road's two nodes).
    light: Option<String>,
    /// Group id → its link indices (non-empty, sorted).
    links: BTreeMap<String, Vec<usize>>,
    /// Link index → its group.
    of_link: BTreeMap<usize, String>,
    /// (incoming edge, movement) → the group of its first held link.
    of_movement: BTreeMap<(String, Movement), String>,
}

/// A vehicle link of the traffic light: its index, incoming edge and movement.
struct VehicleLink<'a> {
    index: usize,
    from: &'a str,
    movement: Option<Movement>,
}

/// The traffic light controlling `junction`: the `tl` of the connections of its incoming
/// vehicle lanes, whatever its id (netconvert names a light it joins over several nodes
/// `joinedS_…`); else a light of the junction's own id; `None` where neither is.
pub fn light_of(net: &Net, junction: &str) -> Result<Option<String>, SignalError> {
    let lights: BTreeSet<&str> = net
        .connections
        .iter()
        .filter(|c| {
            net.edges
                .get(&c.from)
                .is_some_and(|e| e.to.as_deref() == Some(junction))
        })
        .filter(|c| {
            net.lanes
                .get(&format!("{}_{}", c.from, c.from_lane))
                .is_some_and(|l| l.vehicle)
        })
        .filter_map(|c| c.tl.as_deref())
        .collect();
    match lights.len() {
        0 => Ok(net.tl_logic(junction).map(|_| junction.to_owned())),
        1 => Ok(lights.first().map(|l| (*l).to_owned())),
        _ => Err(SignalError::SeveralLights {
            junction: junction.to_owned(),
            lights: lights.into_iter().collect::<Vec<_>>().join(", "),
        }),
    }
}

impl SignalGroups {
    /// The groups of the traffic light controlling `junction` ([`light_of`]), named by
    /// `names` where they name them (group id → incoming edges or `edge:movement`). A
    /// junction without a traffic light has no groups, and then `names` must be empty; one
    /// whose light shows its vehicle links no colour but green is refused, never served as
    /// unsignalised.
    pub fn new(
        net: &Net,
        junction: &str,
        names: &BTreeMap<String, Vec<String>>,
    ) -> Result<Self, SignalError> {
        let light = light_of(net, junction)?;
        let Some((tl, logic)) = light
            .as_deref()
            .and_then(|tl| Some((tl, net.tl_logic(tl)?)))
        else {
            return match (&light, names.is_empty()) {
                (Some(tl), _) => Err(SignalError::NoTrafficLight(tl.clone())),
                (None, true) => Ok(Self::default()),
                (None, false) => Err(SignalError::NoTrafficLight(junction.to_owned())),
            };
        };
        let colour = |state: &str, index: usize| {
            state
                .chars()
                .nth(index)
                .and_then(SignalColour::from_sumo_char)
                .ok_or_else(|| SignalError::BadState {
                    state: state.to_owned(),
                    index,
                })
        };
        let vehicle_links: Vec<VehicleLink<'_>> = net
            .connections
            .iter()
            .filter(|c| c.tl.as_deref() == Some(tl))
            .filter(|c| {
                net.edges
                    .get(&c.to)
                    .is_none_or(|e| e.function != EdgeFunction::Crossing)
            })
            .filter(|c| {
                net.lanes
                    .get(&format!("{}_{}", c.from, c.from_lane))
                    .is_some_and(|l| l.vehicle)
            })
            .filter_map(|c| {
                Some(VehicleLink {
                    index: c.link_index?,
                    from: &c.from,
                    movement: Movement::from_sumo_dir(&c.dir),
                })
            })
            .collect();
        // Links by their colours over the program; links green throughout are free.
        let mut classes: BTreeMap<Vec<SignalColour>, BTreeSet<usize>> = BTreeMap::new();
        for l in &vehicle_links {
            let seq = logic
                .phases
                .iter()
                .map(|p| colour(&p.state, l.index))
                .collect::<Result<Vec<_>, _>>()?;
            if seq.iter().all(|c| *c == SignalColour::Green) {
                continue;
            }
            classes.entry(seq).or_default().insert(l.index);
        }
        if classes.is_empty() && !vehicle_links.is_empty() {
            return Err(SignalError::NoGroups {
                tl: tl.to_owned(),
                junction: junction.to_owned(),
            });
        }
        let class_of = |index: usize| classes.iter().position(|(_, m)| m.contains(&index));

        // Declared names.
        let mut named: BTreeMap<usize, String> = BTreeMap::new();
        for (group, entries) in names {
            let mut members = BTreeSet::new();
            for entry in entries {
                let (edge, dir) = match entry.split_once(':') {
                    // Only the three letters: anything else would silently name the whole edge.
                    Some((e, d @ ("s" | "l" | "r"))) => (e, Movement::from_sumo_dir(d)),
                    Some(_) => {
                        return Err(SignalError::BadEntry {
                            group: group.clone(),
                            entry: entry.clone(),
                        });
                    }
                    None => (entry.as_str(), None),
                };
                let found: Vec<usize> = vehicle_links
                    .iter()
                    .filter(|l| l.from == edge && (dir.is_none() || l.movement == dir))
                    .filter_map(|l| class_of(l.index))
                    .collect();
                if found.is_empty() {
                    return Err(SignalError::NoLinks {
                        group: group.clone(),
                        entry: entry.clone(),
                        tl: tl.to_owned(),
                    });
                }
                members.extend(found);
            }
            let mut it = members.iter();
            let first = *it.next().expect("non-empty");
            if let Some(&other) = it.next() {
                // Two classes: name the first phase where they differ.
                let (a, b) = (
                    classes.keys().nth(first).expect("a class"),
                    classes.keys().nth(other).expect("a class"),
                );
                let phase = a.iter().zip(b).position(|(x, y)| x != y).unwrap_or(0);
                return Err(SignalError::Inconsistent {
                    group: group.clone(),
                    phase,
                    state: logic.phases[phase].state.clone(),
                });
            }
            if let Some(prev) = named.insert(first, group.clone()) {
                return Err(SignalError::SameGroup {
                    first: prev,
                    second: group.clone(),
                });
            }
        }

        let mut this = Self {
            light: Some(tl.to_owned()),
            ..Self::default()
        };
        // Two classes can derive one name (two straight lanes of an approach on signals of
        // their own), or derive a declared one: the later gets `_2`, `_3`, … rather than
        // merging with it.
        let mut taken: BTreeSet<String> = named.values().cloned().collect();
        for (k, members) in classes.values().enumerate() {
            let id = match named.get(&k) {
                Some(id) => id.clone(),
                None => {
                    let base = derived_name(&vehicle_links, members);
                    let mut id = base.clone();
                    let mut n = 2;
                    while taken.contains(&id) {
                        id = format!("{base}_{n}");
                        n += 1;
                    }
                    taken.insert(id.clone());
                    id
                }
            };
            for &i in members {
                this.of_link.insert(i, id.clone());
            }
            this.links.insert(id, members.iter().copied().collect());
        }
        for l in &vehicle_links {
            if let (Some(m), Some(g)) = (l.movement, this.of_link.get(&l.index)) {
                this.of_movement
                    .entry((l.from.to_owned(), m))
                    .or_insert_with(|| g.clone());
            }
        }
        Ok(this)
    }

    /// The traffic light's id (what SUMO's signal outputs are keyed by); `None` unsignalised.
    pub fn light(&self) -> Option<&str> {
        self.light.as_deref()
    }

    /// The group ids, sorted.
    pub fn ids(&self) -> impl Iterator<Item = &str> {
        self.links.keys().map(String::as_str)
    }

    pub fn is_empty(&self) -> bool {
        self.links.is_empty()
    }

    /// The link indices of group `id`, sorted.
    pub fn links_of(&self, id: &str) -> Option<&[usize]> {
        self.links.get(id).map(Vec::as_slice)
    }

    /// The group of a link index; `None` for links no phase holds and for non-vehicle links.
    pub fn group_of_link(&self, index: usize) -> Option<&str> {
        self.of_link.get(&index).map(String::as_str)
    }

    /// The group holding a movement from an incoming edge, if a signal holds it.
    pub fn group_of(&self, edge: &str, movement: Movement) -> Option<&str> {
        self.of_movement
            .get(&(edge.to_owned(), movement))
            .map(String::as_str)
    }

    /// Every group's colour in a state string of this traffic light.
    pub fn colours(&self, state: &str) -> Result<BTreeMap<String, SignalColour>, SignalError> {
        self.links
            .iter()
            .map(|(g, idx)| {
                let c = state
                    .chars()
                    .nth(idx[0])
                    .and_then(SignalColour::from_sumo_char)
                    .ok_or_else(|| SignalError::BadState {
                        state: state.to_owned(),
                        index: idx[0],
                    })?;
                Ok((g.clone(), c))
            })
            .collect()
    }
}

/// `"N2C.sl+S2C.sl"`: each incoming edge of the group's links with their movements.
fn derived_name(links: &[VehicleLink<'_>], members: &BTreeSet<usize>) -> String {
    let mut per_edge: BTreeMap<&str, BTreeSet<Movement>> = BTreeMap::new();
    for l in links.iter().filter(|l| members.contains(&l.index)) {
        let e = per_edge.entry(l.from).or_default();
        e.extend(l.movement);
    }
    per_edge
        .iter()
        .map(|(edge, ms)| {
            let letters: String = Movement::ALL
                .into_iter()
                .filter(|m| ms.contains(m))
                .map(Movement::letter)
                .collect();
            format!("{edge}.{letters}")
        })
        .collect::<Vec<_>>()
        .join("+")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// N2C: two straight links (0, 1) and a right turn (2); E2C: a straight (3) and a left (4);
    /// a bicycle lane's link (5) and a crossing (6).
    fn net(states: &[&str]) -> Net {
        let phases: String = states
            .iter()
            .map(|s| format!(r#"<phase duration="10" state="{s}"/>"#))
            .collect();
        let lane = |id: &str, allow: &str| {
            format!(
                r#"<lane id="{id}" index="{}" {allow} length="50" shape="0,0 0,50"/>"#,
                &id[id.len() - 1..]
            )
        };
        let xml = format!(
            r#"<net>
            <edge id="N2C" from="N" to="C">{}{}{}</edge>
            <edge id="E2C" from="E" to="C">{}{}</edge>
            <edge id=":C_c0" function="crossing" crossingEdges="N2C"><lane id=":C_c0_0" index="0" allow="pedestrian" length="9" shape="0,0 9,0"/></edge>
            <tlLogic id="C" type="static" programID="0" offset="0">{phases}</tlLogic>
            <connection from="N2C" to="C2S" fromLane="1" toLane="1" tl="C" linkIndex="0" dir="s"/>
            <connection from="N2C" to="C2S" fromLane="2" toLane="2" tl="C" linkIndex="1" dir="s"/>
            <connection from="N2C" to="C2W" fromLane="1" toLane="1" tl="C" linkIndex="2" dir="r"/>
            <connection from="E2C" to="C2W" fromLane="1" toLane="1" tl="C" linkIndex="3" dir="s"/>
            <connection from="E2C" to="C2S" fromLane="1" toLane="1" tl="C" linkIndex="4" dir="l"/>
            <connection from="E2C" to="C2W" fromLane="0" toLane="0" tl="C" linkIndex="5" dir="s"/>
            <connection from="N2C_w0" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="6" dir="s"/>
            </net>"#,
            lane("N2C_0", r#"allow="pedestrian""#),
            lane("N2C_1", ""),
            lane("N2C_2", ""),
            lane("E2C_0", r#"allow="bicycle""#),
            lane("E2C_1", r#"disallow="pedestrian""#),
        );
        Net::from_xml(&xml).unwrap()
    }

    fn names() -> BTreeMap<String, Vec<String>> {
        BTreeMap::from([
            ("ns".to_owned(), vec!["N2C".to_owned()]),
            ("ew".to_owned(), vec!["E2C:s".to_owned()]),
        ])
    }

    #[test]
    fn groups_are_the_links_that_share_colours() {
        // The left of E2C (4) is protected: green while its straight (3) is red. The bicycle
        // link (5) leads the straight by a phase and decides no group.
        let states = ["GGgrrrG", "yygrGGr", "rrgGyGr", "rrgyrGr"];
        let g = SignalGroups::new(&net(&states), "C", &names()).unwrap();
        assert_eq!(g.ids().collect::<Vec<_>>(), ["E2C.l", "ew", "ns"]);
        assert_eq!(g.group_of_link(0), Some("ns"));
        assert_eq!(g.group_of_link(2), None, "free right turn");
        assert_eq!(g.group_of_link(4), Some("E2C.l"));
        assert_eq!(g.group_of_link(5), None, "bicycle lane");
        assert_eq!(g.group_of_link(6), None, "crossing");
        assert_eq!(g.group_of("E2C", Movement::Left), Some("E2C.l"));
        assert_eq!(g.group_of("E2C", Movement::Straight), Some("ew"));
        assert_eq!(g.group_of("N2C", Movement::Right), None);
        let c = g.colours(states[1]).unwrap();
        assert_eq!(c["ns"], SignalColour::Yellow);
        assert_eq!(c["ew"], SignalColour::Red);
        assert_eq!(c["E2C.l"], SignalColour::Green);
        assert!(matches!(
            g.colours("G"),
            Err(SignalError::BadState { index: 4, .. })
        ));
        // Without names every group is named by its links.
        let g = SignalGroups::new(&net(&states), "C", &BTreeMap::new()).unwrap();
        assert_eq!(g.ids().collect::<Vec<_>>(), ["E2C.l", "E2C.s", "N2C.s"]);
    }

    /// N2C's two straight links (0, 1) on signals of their own: two groups, not one.
    #[test]
    fn classes_that_derive_one_name_stay_apart() {
        let states = ["GrgrrrG", "rGgrrrr", "rrgGGrr"];
        let g = SignalGroups::new(&net(&states), "C", &BTreeMap::new()).unwrap();
        // Link 2 (N2C's right) is green throughout, so free; E2C's two share their colours.
        assert!(g.ids().eq(["E2C.sl", "N2C.s", "N2C.s_2"]));
        assert_ne!(g.group_of_link(0), g.group_of_link(1));
        let c = g.colours(states[0]).unwrap();
        assert_eq!(c[g.group_of_link(0).unwrap()], SignalColour::Green);
        assert_eq!(c[g.group_of_link(1).unwrap()], SignalColour::Red);
        // A declared name that a class would derive: the derived one steps aside.
        let named = BTreeMap::from([("N2C.s".to_owned(), vec!["E2C:s".to_owned()])]);
        let g = SignalGroups::new(&net(&states), "C", &named).unwrap();
        assert_eq!(g.group_of_link(3), Some("N2C.s"));
        assert_ne!(g.group_of_link(0), Some("N2C.s"));
        assert_ne!(g.group_of_link(1), Some("N2C.s"));
    }

    #[test]
    fn rejects_names_that_span_groups_or_name_nothing() {
        let states = ["GGgrrrG", "yygrGGr", "rrgGyGr"];
        let mut bad = names();
        bad.insert("ew".into(), vec!["E2C".into()]);
        assert!(matches!(
            SignalGroups::new(&net(&states), "C", &bad),
            Err(SignalError::Inconsistent { phase: 1, .. })
        ));
        let mut bad = names();
        bad.insert("x".into(), vec!["S2C".into()]);
        assert!(matches!(
            SignalGroups::new(&net(&states), "C", &bad),
            Err(SignalError::NoLinks { .. })
        ));
        let mut bad = names();
        bad.insert("again".into(), vec!["N2C:s".into()]);
        assert!(matches!(
            SignalGroups::new(&net(&states), "C", &bad),
            Err(SignalError::SameGroup { .. })
        ));
        // "E2C:left" is no movement: refused, not read as the whole edge (which would span
        // two groups here, or silently name one where it did not).
        for entry in ["E2C:left", "E2C:", "E2C:t"] {
            let mut bad = names();
            bad.insert("ew".into(), vec![entry.into()]);
            assert!(
                matches!(
                    SignalGroups::new(&net(&states), "C", &bad),
                    Err(SignalError::BadEntry { .. })
                ),
                "{entry}"
            );
        }
        assert!(matches!(
            SignalGroups::new(&net(&states), "Z", &names()),
            Err(SignalError::NoTrafficLight(_))
        ));
        let none = SignalGroups::new(&net(&states), "Z", &BTreeMap::new()).unwrap();
        assert!(none.is_empty(), "an unsignalised junction has no groups");
    }
}
