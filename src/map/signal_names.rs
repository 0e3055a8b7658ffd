//! Signal-group names a client can read: each group named by the compass points its approaches
//! come from, `"N.slr+S.slr"`, instead of by the net's edge ids — which, in a net built from
//! OpenStreetMap, are way ids (`"-11.slr+10#1.slr"`), meaningless to whoever sends the colours.
//!
//! `maip scenario init` writes these into the scenario's `[signal_groups]` table, where a user
//! may rename them; the shipped scenarios name theirs by hand or keep the derived names.
//!
//! An approach's point is where it comes *from*, judged by the direction its traffic drives on
//! the last [`APPROACH_M`] before the stop line (a vehicle heading south comes from the north),
//! so a curved or offset approach is named for how it reaches the junction. Points are the
//! 8-point compass (`N`, `NE`, …), or the 16-point one (`NNE`, …) where two approaches share an
//! 8-point one; approaches that share even a 16-point one keep their edge id. The net's +y is
//! north (a projected OSM net's is; a hand-drawn net's is what its author drew as up).

use std::collections::{BTreeMap, BTreeSet};

use crate::map::net::{EdgeFunction, Net};
use crate::map::signals::SignalGroups;
use crate::scene::Movement;

/// How far back from the stop line an approach's direction is read, m.
pub const APPROACH_M: f64 = 20.0;

const POINTS_16: [&str; 16] = [
    "N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE", "S", "SSW", "SW", "WSW", "W", "WNW", "NW",
    "NNW",
];

/// Names for the groups of the light controlling `junction` in `groups` (as derived, none declared): name →
/// the entries `[signal_groups]` takes (an incoming edge, or `edge:s|l|r` where the edge's other
/// links are in other groups). Empty where the junction has no groups, or where names would not
/// tell two groups apart.
pub fn by_compass(
    net: &Net,
    junction: &str,
    groups: &SignalGroups,
) -> BTreeMap<String, Vec<String>> {
    // The light's id may be another than the junction's (one light over several junctions).
    let tl = groups.light().unwrap_or(junction);
    // Group → incoming edge → the movements of its links there (`None`: a U-turn).
    let mut held: BTreeMap<&str, BTreeMap<&str, BTreeSet<Option<Movement>>>> = BTreeMap::new();
    // Incoming edge → (movement → the groups of its links).
    let mut of_edge: BTreeMap<&str, BTreeMap<Option<Movement>, BTreeSet<&str>>> = BTreeMap::new();
    for c in net
        .connections
        .iter()
        .filter(|c| c.tl.as_deref() == Some(tl))
    {
        let Some(group) = c.link_index.and_then(|i| groups.group_of_link(i)) else {
            continue;
        };
        let movement = Movement::from_sumo_dir(&c.dir);
        held.entry(group)
            .or_default()
            .entry(&c.from)
            .or_default()
            .insert(movement);
        of_edge
            .entry(&c.from)
            .or_default()
            .entry(movement)
            .or_default()
            .insert(group);
    }
    let labels = approach_labels(net, of_edge.keys().copied());
    let mut names = BTreeMap::new();
    let mut intended: BTreeMap<String, &str> = BTreeMap::new();
    for (group, edges) in &held {
        // Clockwise from north, as one reads a junction.
        let mut parts: Vec<(f64, String, Vec<String>)> = Vec::new();
        for (edge, movements) in edges {
            let (bearing, label) = &labels[edge];
            let letters: String = Movement::ALL
                .into_iter()
                .filter(|m| movements.contains(&Some(*m)))
                .map(Movement::letter)
                .collect();
            let letters = if letters.is_empty() {
                "u".to_owned()
            } else {
                letters
            };
            // The whole edge where all its held links are this group's; else the movements
            // whose links all are (a U-turn has no entry of its own: the others name the group).
            let whole = of_edge[edge]
                .values()
                .all(|g| g.len() == 1 && g.contains(group));
            let entries = if whole {
                vec![(*edge).to_owned()]
            } else {
                movements
                    .iter()
                    .flatten()
                    .filter(|m| of_edge[edge][&Some(**m)].len() == 1)
                    .map(|m| format!("{edge}:{}", m.letter()))
                    .collect()
            };
            parts.push((*bearing, format!("{label}.{letters}"), entries));
        }
        // By 16-point sector, so an approach from 355° (N) comes before one from 175° (S).
        let sector = |b: f64| (b / 22.5).round().rem_euclid(16.0);
        parts.sort_by(|a, b| {
            sector(a.0)
                .total_cmp(&sector(b.0))
                .then_with(|| a.1.cmp(&b.1))
        });
        let name = parts
            .iter()
            .map(|p| p.1.as_str())
            .collect::<Vec<_>>()
            .join("+");
        let entries: Vec<String> = parts.into_iter().flat_map(|p| p.2).collect();
        if entries.is_empty() || names.insert(name.clone(), entries).is_some() {
            return BTreeMap::new();
        }
        intended.insert(name, group);
    }
    // By construction each name resolves to its group; checked, so a net this reasoning did not
    // foresee keeps its derived names rather than getting wrong ones.
    let same = SignalGroups::new(net, junction, &names).is_ok_and(|named| {
        intended.len() == groups.ids().count()
            && intended
                .iter()
                .all(|(name, group)| named.links_of(name) == groups.links_of(group))
    });
    if same { names } else { BTreeMap::new() }
}

/// [`by_compass`] for the groups of the light controlling `junction`; empty where it has none
/// or they cannot be derived (a registration of the net is then refused with the reason).
pub fn by_compass_derived(net: &Net, junction: &str) -> BTreeMap<String, Vec<String>> {
    SignalGroups::new(net, junction, &BTreeMap::new())
        .map(|groups| by_compass(net, junction, &groups))
        .unwrap_or_default()
}

/// Incoming edge → (the bearing it comes from, degrees clockwise from north; its label).
fn approach_labels<'a>(
    net: &Net,
    edges: impl Iterator<Item = &'a str>,
) -> BTreeMap<&'a str, (f64, String)> {
    let bearings: BTreeMap<&str, f64> = edges
        .map(|e| (e, from_bearing(net, e).unwrap_or(f64::NAN)))
        .collect();
    let labels = labels(&bearings);
    bearings
        .into_iter()
        .map(|(e, b)| (e, (b, labels[e].clone())))
        .collect()
}

/// Each approach's label from the bearings (NaN: none known): its 8-point compass point, or
/// every approach's 16-point one where two share an 8-point one; an approach that shares even
/// that one, or whose bearing is not known, keeps its edge id.
fn labels<'a>(bearings: &BTreeMap<&'a str, f64>) -> BTreeMap<&'a str, String> {
    let point = |b: f64, n: usize| -> Option<&'static str> {
        if !b.is_finite() {
            return None;
        }
        let step = 360.0 / n as f64;
        let k = ((b / step).round() as usize) % n;
        Some(POINTS_16[k * 16 / n])
    };
    let unique = |n: usize, e: &str| -> Option<&'static str> {
        let p = point(bearings[e], n)?;
        let shared = bearings
            .iter()
            .filter(|(other, b)| **other != e && point(**b, n) == Some(p))
            .count();
        (shared == 0).then_some(p)
    };
    let clash_at_8 = bearings
        .iter()
        .any(|(e, b)| b.is_finite() && unique(8, e).is_none());
    let n = if clash_at_8 { 16 } else { 8 };
    bearings
        .keys()
        .map(|e| {
            (
                *e,
                unique(n, e).map_or_else(|| (*e).to_owned(), str::to_owned),
            )
        })
        .collect()
}

/// Where edge `id`'s traffic comes from, degrees clockwise from north: the reverse of its
/// direction of travel over the last [`APPROACH_M`] of its first vehicle lane.
fn from_bearing(net: &Net, id: &str) -> Option<f64> {
    let edge = net.edges.get(id)?;
    if edge.function != EdgeFunction::Normal {
        return None;
    }
    let lane = edge
        .lanes
        .iter()
        .filter_map(|l| net.lanes.get(l))
        .find(|l| l.vehicle)?;
    let end = *lane.shape.last()?;
    // Walk back along the shape until APPROACH_M is covered.
    let mut back = end;
    let mut left = APPROACH_M;
    for pair in lane.shape.windows(2).rev() {
        let (a, b) = (pair[0], pair[1]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        if len >= left {
            let t = left / len;
            back = [b[0] + (a[0] - b[0]) * t, b[1] + (a[1] - b[1]) * t];
            break;
        }
        left -= len;
        back = a;
    }
    let (dx, dy) = (back[0] - end[0], back[1] - end[1]);
    if dx.hypot(dy) < 1e-6 {
        return None;
    }
    Some(dx.atan2(dy).to_degrees().rem_euclid(360.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    fn shipped(name: &str) -> (Net, SignalGroups, String) {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name);
        let s = Scenario::load(&dir).unwrap();
        let net = Net::from_xml(&std::fs::read_to_string(&s.net).unwrap()).unwrap();
        let groups = SignalGroups::new(&net, &s.junction, &Default::default()).unwrap();
        (net, groups, s.junction)
    }

    /// The family's arms are named by where they lie (`N2J` comes from the north): where a
    /// map's arms are compass points, the names by compass are its derived names without the
    /// `2J`. Independent of the bearings' arithmetic: the generator named the arms by hand.
    #[test]
    fn the_family_s_compass_named_arms_get_their_own_names() {
        for map in [
            "arterial",
            "bike-lanes",
            "compact",
            "offset",
            "protected-t",
            "t-junction",
            "far-origin",
        ] {
            let (net, groups, tl) = shipped(map);
            let names = by_compass(&net, &tl, &groups);
            let expected: BTreeSet<String> = groups.ids().map(|g| g.replace("2J", "")).collect();
            let got: BTreeSet<String> = names.keys().cloned().collect();
            assert_eq!(got, expected, "{map}");
        }
    }

    #[test]
    fn names_resolve_to_the_groups_they_name() {
        for map in [
            "arterial",
            "skewed",
            "protected-t",
            "wide-y",
            "five-arm",
            "side-road",
        ] {
            let (net, groups, tl) = shipped(map);
            let names = by_compass(&net, &tl, &groups);
            assert_eq!(names.len(), groups.ids().count(), "{map}: {names:?}");
            let named = SignalGroups::new(&net, &tl, &names).unwrap();
            // The same partition of the links, under the new names.
            let mut a: Vec<Vec<usize>> = groups
                .ids()
                .map(|g| groups.links_of(g).unwrap().to_vec())
                .collect();
            let mut b: Vec<Vec<usize>> = named
                .ids()
                .map(|g| named.links_of(g).unwrap().to_vec())
                .collect();
            a.sort();
            b.sort();
            assert_eq!(a, b, "{map}");
        }
    }

    /// A protected left is its own group: its entry names the movement, not the edge.
    #[test]
    fn a_group_of_part_of_an_approach_names_its_movements() {
        let (net, groups, tl) = shipped("arterial");
        let names = by_compass(&net, &tl, &groups);
        assert_eq!(names["E.l+W.l"], ["E2J:l", "W2J:l"]);
        assert_eq!(names["E.sr+W.sr"], ["E2J:s", "E2J:r", "W2J:s", "W2J:r"]);
        assert_eq!(names["N.slr+S.slr"], ["N2J", "S2J"]);
    }

    #[test]
    fn an_unsignalised_junction_has_no_names() {
        let (net, groups, tl) = shipped("priority");
        assert!(by_compass(&net, &tl, &groups).is_empty());
    }

    #[test]
    fn bearings_are_where_traffic_comes_from() {
        let (net, _, _) = shipped("intersection");
        let incoming: Vec<(String, f64)> = net
            .incoming_edges("C")
            .map(|e| (e.id.clone(), from_bearing(&net, &e.id).unwrap()))
            .collect();
        assert!(!incoming.is_empty());
        for (edge, b) in incoming {
            let want = match &edge[..1] {
                "N" => 0.0,
                "E" => 90.0,
                "S" => 180.0,
                "W" => 270.0,
                _ => continue,
            };
            let off = (b - want + 180.0).rem_euclid(360.0) - 180.0;
            assert!(off.abs() < 5.0, "{edge}: {b}°");
        }
    }

    #[test]
    fn labels_go_finer_where_points_are_shared_and_fall_back_to_the_edge() {
        let of = |b: &[(&'static str, f64)]| -> Vec<String> {
            labels(&b.iter().copied().collect()).into_values().collect()
        };
        assert_eq!(
            of(&[("a", 2.0), ("b", 93.0), ("c", 181.0), ("d", 268.0)]),
            ["N", "E", "S", "W"]
        );
        // 30° is NE on the 8-point compass: no clash.
        assert_eq!(
            of(&[("a", 0.0), ("b", 30.0), ("c", 180.0)]),
            ["N", "NE", "S"]
        );
        // 20° is N there too: every approach gets its 16-point name.
        assert_eq!(
            of(&[("a", 0.0), ("b", 20.0), ("c", 180.0)]),
            ["N", "NNE", "S"]
        );
        // 5° is N even so: those two keep their edge ids.
        assert_eq!(of(&[("a", 0.0), ("b", 5.0), ("c", 180.0)]), ["a", "b", "S"]);
        // An approach of unknown bearing keeps its id and makes nobody else's finer.
        assert_eq!(
            of(&[("a", f64::NAN), ("b", 90.0), ("c", 270.0)]),
            ["a", "E", "W"]
        );
    }
}
