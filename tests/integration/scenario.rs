//! The intersection scenario as built: the committed net is what netconvert makes of the plain
//! XML sources, and its lanes and signal program are the paper's scene.

use crate::common;

use std::collections::BTreeSet;

use maip::map::{Net, SignalGroups};
use maip::scene::Movement;

#[test]
fn every_committed_net_is_rebuilt_from_its_sources() {
    let family = common::family();
    assert!(family.len() >= 13, "{} scenarios", family.len());
    let dir = tempfile::tempdir().unwrap();
    for s in family {
        let fresh = dir.path().join(format!("{}.net.xml", s.id));
        common::sumo()
            .build_net(s.netccfg.as_ref().unwrap(), &fresh)
            .unwrap();
        let fresh = std::fs::read_to_string(fresh).unwrap();
        let committed = std::fs::read_to_string(&s.net).unwrap();
        assert!(
            common::without_header(&fresh) == common::without_header(&committed),
            "{} is stale: run `maip build-net --scenario {}` and commit it",
            s.net.display(),
            s.dir.display()
        );
    }
}

/// Every scenario simulates and records: vehicles in the area, every movement the map has,
/// colours for each of its signal groups (none on unsignalised junctions), cyclists among the
/// pedestrians where there are bicycle lanes, and nobody on a lane the map does not know.
#[test]
fn every_scenario_simulates_and_records() {
    let sumo = common::sumo();
    for s in common::family() {
        let (_, groups, layout) = maip::map::load(&s, 1.0).unwrap();
        let settings = maip::sim::RecordSettings {
            seed: 3,
            duration_s: 120.0,
            scale: 1.5,
        };
        let e = maip::sim::record(&sumo, &s, &settings).unwrap();
        let vehicles: BTreeSet<&str> = e
            .frames
            .iter()
            .flat_map(|f| f.vehicles.iter().map(|v| v.id.as_str()))
            .collect();
        assert!(
            vehicles.len() >= 10,
            "{}: {} vehicles",
            s.id,
            vehicles.len()
        );
        let movements: BTreeSet<Movement> = e
            .frames
            .iter()
            .flat_map(|f| f.vehicles.iter().filter_map(|v| v.movement))
            .collect();
        assert!(movements.len() >= 2, "{}: {movements:?}", s.id);
        let want: BTreeSet<&str> = groups.ids().collect();
        for f in &e.frames {
            let got: BTreeSet<&str> = f.signals.keys().map(String::as_str).collect();
            assert_eq!(got, want, "{} at {}", s.id, f.time);
        }
        // Vehicles are matched to the map's lanes (a few are between lanes at any time).
        let (mut matched, mut all, mut missed) = (0, 0, BTreeSet::new());
        for f in e.frames.iter().step_by(10) {
            for v in &f.vehicles {
                all += 1;
                match layout.locate(v.x, v.y, v.yaw) {
                    Some(_) => matched += 1,
                    None => _ = missed.insert(v.lane.as_str()),
                }
            }
        }
        assert!(
            matched as f64 >= 0.9 * all as f64,
            "{}: {matched} of {all} matched; missed on {missed:?}",
            s.id
        );
        if s.id == "bike-lanes" {
            let cyclists = e
                .frames
                .iter()
                .flat_map(|f| &f.pedestrians)
                .filter(|p| p.id.starts_with("bike_"))
                .count();
            assert!(cyclists > 0, "cyclists are recorded among the pedestrians");
            assert!(
                e.frames
                    .iter()
                    .flat_map(|f| &f.vehicles)
                    .all(|v| !v.id.starts_with("bike_"))
            );
        }
    }
}

/// `maip scenario init` at three of the family's nets, recorded: at the side-road map the side
/// street's flows (turns at the junction 32 m east) are driven, at the bicycle-lane map
/// cyclists ride the bicycle lanes straight through the junction (recorded among the
/// pedestrians, as the family's are), and at the shipped intersection, which has none, they
/// share the car lanes and turn, with no teleport or collision.
#[test]
fn scenario_init_drives_side_streets_and_bicycles() {
    use maip::scenario::init::{Options, Source, write};
    let sumo = common::sumo();
    let dir = tempfile::tempdir().unwrap();
    let settings = maip::sim::RecordSettings {
        seed: 1,
        duration_s: 300.0,
        scale: 1.0,
    };
    let init = |name: &str| {
        let family = common::family();
        let theirs = family.iter().find(|s| s.id == name).unwrap();
        let options = Options {
            id: format!("init-{name}"),
            junction: None,
            area_half_size_m: theirs.aoi_half_size_m,
            command: "test".into(),
            ..Options::default()
        };
        write(Source::Net(&theirs.net), &dir.path().join(name), &options).unwrap()
    };

    let w = init("side-road");
    let side: BTreeSet<String> = w
        .demand
        .flows
        .iter()
        .filter(|f| f.junction == "K")
        .map(|f| format!("{}__{}", f.approach, f.exit))
        .collect();
    assert_eq!(side.len(), 4);
    let e = maip::sim::record(&sumo, &w.scenario, &settings).unwrap();
    let driven: BTreeSet<&str> = e
        .frames
        .iter()
        .flat_map(|f| &f.vehicles)
        .filter_map(|v| v.id.rsplit_once('.').map(|(flow, _)| flow))
        .filter(|flow| side.contains(*flow))
        .collect();
    assert!(driven.len() >= 2, "side-street flows driven: {driven:?}");

    let w = init("bike-lanes");
    assert_eq!(w.demand.bicycles.len(), 4);
    let e = maip::sim::record(&sumo, &w.scenario, &settings).unwrap();
    let net = Net::from_file(&w.scenario.net).unwrap();
    let mut cyclists = BTreeSet::new();
    for p in e.frames.iter().flat_map(|f| &f.pedestrians) {
        if !p.id.starts_with("bike_") {
            continue;
        }
        cyclists.insert(p.id.as_str());
        // On a bicycle lane's edge, or inside the junction.
        assert!(
            p.edge.starts_with(':')
                || net.edges[&p.edge]
                    .lanes
                    .iter()
                    .any(|l| net.lanes[l].bicycle_only),
            "{} on {}",
            p.id,
            p.edge
        );
    }
    assert!(cyclists.len() >= 5, "cyclists: {cyclists:?}");
    assert!(
        e.frames
            .iter()
            .flat_map(|f| &f.vehicles)
            .all(|v| !v.id.starts_with("bike_")),
        "a cyclist recorded as a vehicle"
    );

    // No bicycle lanes: they share the car lanes, and turn as well as go straight on.
    let w = init("intersection");
    let turning: BTreeSet<String> = w
        .demand
        .bicycles
        .iter()
        .filter(|f| f.turn != maip::scenario::demand::Turn::Straight)
        .map(|f| format!("bike_{}__{}", f.approach, f.exit))
        .collect();
    assert_eq!(turning.len(), 8, "{:?}", w.demand.bicycles);
    let e = maip::sim::record(&sumo, &w.scenario, &settings).unwrap();
    let net = Net::from_file(&w.scenario.net).unwrap();
    let mut flows = BTreeSet::new();
    for p in e.frames.iter().flat_map(|f| &f.pedestrians) {
        let Some((flow, _)) = p.id.rsplit_once('.').filter(|_| p.id.starts_with("bike_")) else {
            continue;
        };
        flows.insert(flow.to_owned());
        // On a car lane's edge (the net has no other for them), or inside the junction.
        assert!(
            p.edge.starts_with(':')
                || net.edges[&p.edge]
                    .lanes
                    .iter()
                    .any(|l| net.lanes[l].vehicle && net.lanes[l].bicycle),
            "{} on {}",
            p.id,
            p.edge
        );
    }
    assert!(flows.len() >= 4, "bicycle flows seen: {flows:?}");
    assert!(
        flows.iter().any(|f| turning.contains(f)),
        "no turning bicycle in five minutes: {flows:?}"
    );
    assert!(
        e.meta.flagged_vehicles.is_empty(),
        "teleports or collisions: {:?}",
        e.meta
    );
}

fn net() -> Net {
    Net::from_file(&common::scenario().net).unwrap()
}

#[test]
fn every_approach_has_the_papers_three_lanes() {
    let net = net();
    let approaches: Vec<String> = net.incoming_edges("C").map(|e| e.id.clone()).collect();
    assert_eq!(approaches, ["E2C", "N2C", "S2C", "W2C"]);
    for a in &approaches {
        let moves = |lane: usize| -> BTreeSet<Movement> {
            net.connections
                .iter()
                .filter(|c| &c.from == a && c.from_lane == lane)
                .filter_map(|c| Movement::from_sumo_dir(&c.dir))
                .collect()
        };
        // Lane 0 is the sidewalk; 1 = L3 {F, R}, 2 = L1 {F}, 3 = L2 {F, L}.
        assert!(net.lanes[&format!("{a}_0")].pedestrian_only, "{a} sidewalk");
        assert_eq!(
            moves(1),
            BTreeSet::from([Movement::Straight, Movement::Right]),
            "{a}"
        );
        assert_eq!(moves(2), BTreeSet::from([Movement::Straight]), "{a}");
        assert_eq!(
            moves(3),
            BTreeSet::from([Movement::Straight, Movement::Left]),
            "{a}"
        );
        // Arms of about 120 m, well beyond the 50 m half-width of the area of interest.
        assert!(net.lanes[&format!("{a}_2")].length > 100.0);
    }
    let crossed: BTreeSet<String> = net
        .crossings()
        .flat_map(|c| c.crossing_edges.clone())
        .collect();
    assert_eq!(
        crossed.len(),
        8,
        "four crosswalks, each over both directions of one arm"
    );
}

#[test]
fn signal_program_has_two_groups_permissive_lefts_and_free_rights() {
    let net = net();
    let s = common::scenario();
    let groups = SignalGroups::new(&net, "C", &s.signal_groups).unwrap();
    let logic = net.tl_logic("C").unwrap();
    let link = |from: &str, dir: &str| -> Vec<usize> {
        net.connections
            .iter()
            .filter(|c| c.from == from && c.dir == dir)
            .filter_map(|c| c.link_index)
            .collect()
    };
    let mut seen = BTreeSet::new();
    for p in &logic.phases {
        let state: Vec<char> = p.state.chars().collect();
        let colours = groups.colours(&p.state).unwrap();
        seen.insert((colours["ns"], colours["ew"]));
        for (edge, group) in [("N2C", "ns"), ("S2C", "ns"), ("E2C", "ew"), ("W2C", "ew")] {
            // Right turns are never held by the signal; they yield ('g', minor).
            for i in link(edge, "r") {
                assert_eq!(state[i], 'g', "right turn of {edge} in {:?}", p.name);
            }
            // Left turns are permissive: minor green with their group, never protected.
            for i in link(edge, "l") {
                let expected = match colours[group] {
                    maip::scene::SignalColour::Green => 'g',
                    maip::scene::SignalColour::Yellow => 'y',
                    _ => 'r',
                };
                assert_eq!(state[i], expected, "left turn of {edge} in {:?}", p.name);
            }
        }
    }
    use maip::scene::SignalColour::*;
    // Each group gets green, yellow and red, never green together, and an all-red clearance.
    for combo in [
        (Green, Red),
        (Yellow, Red),
        (Red, Red),
        (Red, Green),
        (Red, Yellow),
    ] {
        assert!(seen.contains(&combo), "{combo:?} missing from the program");
    }
    assert!(!seen.contains(&(Green, Green)));
    let cycle: f64 = logic.phases.iter().map(|p| p.duration).sum();
    assert!((60.0..=120.0).contains(&cycle), "cycle {cycle} s");
}

/// `maip scenario generate`: a seed names one scenario (written twice, the same files); each
/// generated net is what its own sources give, its map builds as a server builds it, and it
/// simulates with vehicles of several car-following models in the area.
#[test]
fn generated_scenarios_are_one_per_seed_rebuild_and_simulate() {
    let sumo = common::sumo();
    let dir = tempfile::tempdir().unwrap();
    let seeds = maip::scenario::Splits {
        episode_s: 60.0,
        train: vec![1],
        validation: vec![101],
        test: vec![9001],
    };
    let mut models = BTreeSet::new();
    for seed in 1..=6u64 {
        let id = format!("gen-{seed}");
        let out = dir.path().join(&id);
        let (design, w) =
            maip::scenario::generate::write(&sumo, seed, &out, &id, seeds.clone(), "test").unwrap();
        assert!((3..=5).contains(&design.arms.len()));
        let (_, groups, _) = maip::map::load(&w.scenario, 1.0).unwrap();
        let signalised = matches!(
            design.control,
            maip::scenario::generate::Control::Signal { .. }
        );
        assert_eq!(!groups.is_empty(), signalised, "seed {seed}");
        // The net is what the sources give.
        let fresh = dir.path().join(format!("{id}.rebuilt.net.xml"));
        sumo.build_net(w.scenario.netccfg.as_ref().unwrap(), &fresh)
            .unwrap();
        assert_eq!(
            common::without_header(&std::fs::read_to_string(&fresh).unwrap()),
            common::without_header(&std::fs::read_to_string(&w.scenario.net).unwrap()),
            "seed {seed}"
        );
        let routes = std::fs::read_to_string(out.join(format!("{id}.rou.xml"))).unwrap();
        for m in ["Krauss", "IDM", "EIDM"] {
            if routes.contains(&format!("carFollowModel=\"{m}\"")) {
                models.insert(m);
            }
        }
        if seed == 1 {
            // The same seed again: the same files.
            let again = dir.path().join("again");
            maip::scenario::generate::write(&sumo, seed, &again, &id, seeds.clone(), "test")
                .unwrap();
            for name in ["nod.xml", "edg.xml", "con.xml", "rou.xml", "netccfg"] {
                let f = format!("{id}.{name}");
                assert_eq!(
                    std::fs::read(out.join(&f)).unwrap(),
                    std::fs::read(again.join(&f)).unwrap(),
                    "{f}"
                );
            }
            let settings = maip::sim::RecordSettings {
                seed: 1,
                duration_s: 60.0,
                scale: 2.0,
            };
            let e = maip::sim::record(&sumo, &w.scenario, &settings).unwrap();
            let seen: BTreeSet<&str> = e
                .frames
                .iter()
                .flat_map(|f| f.vehicles.iter().map(|v| v.id.as_str()))
                .collect();
            assert!(seen.len() >= 5, "{} vehicles", seen.len());
        }
    }
    assert!(models.len() >= 2, "{models:?}");
}

/// Two junctions under one traffic light (a divided road's two crossings, as netconvert joins
/// them; the light's id is neither node's): each is signalised with the light's groups, and
/// an episode there records that light's colours.
#[test]
fn junctions_sharing_one_light_are_signalised_by_it() {
    let sumo = common::sumo();
    let dir = tempfile::tempdir().unwrap();
    let nodes = r#"<nodes>
    <node id="J1" x="0" y="-5" type="traffic_light" tl="joint"/>
    <node id="J2" x="0" y="5" type="traffic_light" tl="joint"/>
    <node id="W1" x="-150" y="-5" type="dead_end"/>
    <node id="E1" x="150" y="-5" type="dead_end"/>
    <node id="W2" x="-150" y="5" type="dead_end"/>
    <node id="E2" x="150" y="5" type="dead_end"/>
    <node id="N" x="0" y="150" type="dead_end"/>
    <node id="S" x="0" y="-150" type="dead_end"/>
</nodes>
"#;
    let edges = r#"<edges>
    <edge id="W1J1" from="W1" to="J1" numLanes="2" speed="13.9"/>
    <edge id="J1E1" from="J1" to="E1" numLanes="2" speed="13.9"/>
    <edge id="E2J2" from="E2" to="J2" numLanes="2" speed="13.9"/>
    <edge id="J2W2" from="J2" to="W2" numLanes="2" speed="13.9"/>
    <edge id="NJ2" from="N" to="J2" numLanes="1" speed="13.9"/>
    <edge id="J2N" from="J2" to="N" numLanes="1" speed="13.9"/>
    <edge id="J2J1" from="J2" to="J1" numLanes="1" speed="13.9"/>
    <edge id="J1J2" from="J1" to="J2" numLanes="1" speed="13.9"/>
    <edge id="SJ1" from="S" to="J1" numLanes="1" speed="13.9"/>
    <edge id="J1S" from="J1" to="S" numLanes="1" speed="13.9"/>
</edges>
"#;
    let cfg = r#"<netconvertConfiguration>
    <input>
        <node-files value="d.nod.xml"/>
        <edge-files value="d.edg.xml"/>
    </input>
    <output>
        <output-file value="d.net.xml"/>
    </output>
    <processing>
        <no-turnarounds value="true"/>
        <offset.disable-normalization value="true"/>
    </processing>
</netconvertConfiguration>
"#;
    let files = [
        ("d.nod.xml".to_owned(), nodes.to_owned()),
        ("d.edg.xml".to_owned(), edges.to_owned()),
        ("d.netccfg".to_owned(), cfg.to_owned()),
    ];
    let options = maip::scenario::init::Options {
        id: "divided-light".into(),
        junction: Some("J1".into()),
        command: "test".into(),
        ..Default::default()
    };
    let w = maip::scenario::init::write(
        maip::scenario::init::Source::Plain {
            sumo: &sumo,
            files: &files,
            netccfg: "d.netccfg",
        },
        &dir.path().join("divided-light"),
        &options,
    )
    .unwrap();
    assert!(!w.signal_groups.is_empty(), "served as unsignalised");
    let net = Net::from_file(&w.scenario.net).unwrap();
    for junction in ["J1", "J2"] {
        let groups = SignalGroups::new(&net, junction, &Default::default()).unwrap();
        assert_eq!(groups.light(), Some("joint"), "{junction}");
        assert!(!groups.is_empty(), "{junction}");
    }
    let e = maip::sim::record(
        &sumo,
        &w.scenario,
        &maip::sim::RecordSettings {
            seed: 1,
            duration_s: 30.0,
            scale: 1.0,
        },
    )
    .unwrap();
    assert!(
        e.frames.iter().any(|f| !f.signals.is_empty()),
        "no colours recorded"
    );
    // The colours reach the model: the lights' raster (X2) of a frame differs with them.
    let (_, groups, layout) = maip::map::load(&w.scenario, 1.0).unwrap();
    let frame = |colour| maip::scene::Frame {
        step: 0,
        time: 0.0,
        vehicles: vec![],
        pedestrians: vec![],
        signals: groups.ids().map(|g| (g.to_owned(), colour)).collect(),
    };
    let red = maip::features::dynamic::draw_x2(&layout, &frame(maip::scene::SignalColour::Red));
    let green = maip::features::dynamic::draw_x2(&layout, &frame(maip::scene::SignalColour::Green));
    assert!(red != green, "the lights' colours are not drawn");
}
