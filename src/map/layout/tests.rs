use super::build::{internal_link_index, lane_class};
use super::*;
use crate::map::grid::heading_at;
use crate::map::net::Net;
use crate::map::signals::SignalGroups;
use crate::scene::Movement;
use std::collections::BTreeSet;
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
    for link in &l.links {
        match link.movement {
            Movement::Right => assert_eq!(link.group, None),
            _ => assert!(link.group.is_some()),
        }
        assert!(!link.path.is_empty() && !link.attend.is_empty());
    }
    let p = l.locate(-4.8, 30.0, -std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!(p.lane, "N2C_2");
    assert_eq!(l.lanes[p.index].id, "N2C_2");
    assert_eq!(l.lane("N2C_2").map(|x| &x.id), Some(&l.lanes[p.index].id));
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

/// Every scenario of the family (`scenarios/*`), as the map code reads it.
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
                .lanes
                .iter()
                .filter(|x| matches!(x.role, Role::Incoming { .. }))
                .count();
            assert!(incoming >= 3, "{name}: {incoming} incoming lanes");
            for (i, lane) in l.lanes.iter().enumerate() {
                let id = &lane.id;
                assert!(net.lanes[id].vehicle, "{name}: {id} is no vehicle lane");
                if let Role::Incoming { movements, .. } = &lane.role {
                    assert!(!movements.is_empty(), "{name}: {id} allows nothing");
                    assert!(!lane.stop_line.is_empty(), "{name}: {id} has no stop line");
                    // Each movement the lane allows is a link of the map (none lost to another's
                    // index).
                    let linked: BTreeSet<Movement> = l.links_from(i).map(|k| k.movement).collect();
                    assert_eq!(&linked, movements, "{name}: {id}'s links");
                    // Every held link of the lane has a head showing its group.
                    for link in l.links_from(i) {
                        assert_eq!(link.from, i);
                        if let Some(g) = link.group {
                            assert!(
                                l.heads_of(i).any(|h| h.group == g),
                                "{name}: {id} has no head for {}",
                                l.group_name(g)
                            );
                        }
                    }
                }
                // Every cross reference points back.
                for h in l.heads_of(i) {
                    assert_eq!(h.lane, i);
                }
                if let Role::Internal { link } = lane.role {
                    assert!(l.links[link].path.contains(&i), "{name}: {id}");
                }
            }
            // The heads show exactly the map's groups.
            let shown: BTreeSet<&str> = l.heads.iter().map(|h| l.group_name(h.group)).collect();
            assert_eq!(shown, groups.ids().collect(), "{name}");
            for g in groups.ids() {
                assert_eq!(l.group(g).map(|g| l.group_name(g)), Some(g));
            }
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
            assert!(l.links.iter().all(|k| k.group.is_none()));
        }
        // A dedicated, protected left lane shows its own group beside the straight lane's.
        let (_, groups, l) = load("skewed");
        let at = |lane: &str| l.lanes.iter().position(|x| x.id == lane).unwrap();
        let g = |lane: &str| l.heads_of(at(lane)).map(|h| h.group).collect::<Vec<_>>();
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
            let at = l.lanes.iter().position(|x| x.id == lane).unwrap();
            assert_eq!(l.heads_of(at).count(), 1, "{lane}");
        }
        // Bicycle lanes are no vehicle lanes, and their leading signal decides no group.
        let (net, groups, l) = load("bike-lanes");
        assert!(!net.lanes["E2J_1"].vehicle && l.lane("E2J_1").is_none());
        assert_eq!(groups.ids().count(), 2);
        // Dedicated turn lanes get their movements' classes.
        let (_, _, l) = load("arterial");
        let class = |lane: &str| match &l.lane(lane).unwrap().role {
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
        // The second lane of a two-lane internal edge is the next link (priority's W2J).
        assert_eq!(internal_link_index("J", Some(":J_11_1")), Some(12));
        assert_eq!(internal_link_index("J", Some(":K_4_0")), None);
        assert_eq!(internal_link_index("J", None), None);
        for name in ["priority", "y-junction"] {
            let (_, _, l) = load(name);
            assert!(l.links.len() >= 6, "{name}: {} links", l.links.len());
            for link in &l.links {
                assert!(!link.path.is_empty(), "{name}: link {}", link.index);
                assert!(link.group.is_none());
            }
            // A left turn attends more than its own path and exit: the traffic it crosses.
            let left = l
                .links
                .iter()
                .find(|k| k.movement == Movement::Left)
                .unwrap();
            let own: usize = left
                .path
                .iter()
                .map(|&p| l.lanes[p].strip.cells.len())
                .sum();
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
        assert!(l.lane("D2K_1").is_some() && l.lane("E2K_1").is_some());
        assert!(matches!(l.lane("D2K_1").unwrap().role, Role::Other { .. }));
        assert!(
            l.lanes
                .iter()
                .any(|x| x.id.starts_with(":K_") && matches!(x.role, Role::Other { .. }))
        );
        assert!(!l.other_junctions.is_empty());
        // 15 m before the side road's end, inside the area.
        let s = &l.lane("D2K_1").unwrap().strip;
        let h = heading_at(&s.line, s.length);
        let end = s.line[s.line.len() - 1];
        let (x, y) = (end[0] - 15.0 * h.cos(), end[1] - 15.0 * h.sin());
        assert!(l.grid.index_of(x, y).is_some());
        assert_eq!(l.locate(x, y, h).map(|p| p.lane), Some("D2K_1"));
    }
}
