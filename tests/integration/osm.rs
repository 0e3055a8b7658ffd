//! A junction of one's own, from OpenStreetMap, the way docs/service.md ("A map from
//! OpenStreetMap") says: `docs/examples/osm/` — `junction.osm` (a signalised four-arm junction
//! at 84–98°, a side street, a cycleway and a footway), the net `netconvert -c osm.netccfg`
//! builds from it in its UTM frame (5.8 million metres north), demand over it — recorded with
//! SUMO, and served in its own frame and moved to the origin.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use maip::scenario::Scenario;
use maip::scenario::init::Source;
use maip::scene::{Frame, Movement};
use maip::sim::{RecordSettings, record};
use maip_api::v1 as pb;

use crate::common;
use crate::serve::{settings, start};

fn example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/examples/osm")
}

/// The net's `netOffset` (net = projected + offset).
fn net_offset(net: &Path) -> (f64, f64) {
    let text = std::fs::read_to_string(net).unwrap();
    let at = text.find("netOffset=\"").expect("a location element") + "netOffset=\"".len();
    let value = &text[at..at + text[at..].find('"').unwrap()];
    let (x, y) = value.split_once(',').unwrap();
    (x.parse().unwrap(), y.parse().unwrap())
}

/// The example's registration under `id`, with the net at `net` (`maip-client map register
/// --scenario` sends the same).
fn registration(s: &Scenario, id: &str, net: &Path) -> pb::RegisterMapRequest {
    pb::RegisterMapRequest {
        net: std::fs::read(net).unwrap(),
        ..s.registration(Some(id)).unwrap()
    }
}

/// The T_h frames up to `t` on map `id`, every position moved by (dx, dy).
fn scene(frames: &[Frame], t: usize, id: &str, (dx, dy): (f64, f64)) -> pb::PredictRequest {
    let mut frames: Vec<pb::Frame> = frames[t + 1 - 10..=t].iter().map(Frame::to_wire).collect();
    for f in &mut frames {
        for v in &mut f.vehicles {
            v.x += dx;
            v.y += dy;
        }
        for p in &mut f.pedestrians {
            p.x += dx;
            p.y += dy;
        }
    }
    pb::PredictRequest {
        map_id: id.into(),
        frames,
        options: Some(pb::PredictOptions {
            samples: 20,
            seed: Some(7),
            ..Default::default()
        }),
    }
}

/// SUMO records the junction's traffic, the vehicles that take no movement through it
/// included; the net in its UTM frame and the net moved to the origin are one map (the same
/// X1 version and signal groups), and a scene recorded on it gets the same futures in either
/// frame, to 1e-6 m, each vehicle's within the map. Built for left-hand traffic, the map says
/// so.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_junction_from_openstreetmap_is_recorded_and_served_in_its_own_frame() {
    let s = Scenario::load(&example()).unwrap();
    let sumo = common::sumo();
    let dir = tempfile::tempdir().unwrap();
    // The committed net is what the documented options make of the extract.
    let fresh = dir.path().join("fresh.net.xml");
    sumo.build_net(s.netccfg.as_ref().unwrap(), &fresh).unwrap();
    let committed = std::fs::read_to_string(&s.net).unwrap();
    assert!(
        common::without_header(&std::fs::read_to_string(&fresh).unwrap())
            == common::without_header(&committed),
        "{} is stale: run `maip build-net --scenario {}` and commit it",
        s.net.display(),
        s.dir.display()
    );
    assert_eq!(net_offset(&s.net), (0.0, 0.0), "the UTM frame kept");
    // The same extract moved near the origin, as netconvert does by default.
    let near = dir.path().join("near.net.xml");
    let mut cmd = sumo.command("netconvert");
    cmd.arg("-c")
        .arg(s.netccfg.as_ref().unwrap())
        .arg("--output-file")
        .arg(&near)
        .args(["--offset.disable-normalization", "false"])
        .current_dir(&s.dir);
    sumo.run("netconvert", &mut cmd).unwrap();
    let (ox, oy) = net_offset(&near);
    assert!(
        oy < -5.8e6 && ox < -3.9e5,
        "netOffset {ox}, {oy}: UTM zone 33 north"
    );

    let two_minutes = RecordSettings {
        seed: 3,
        duration_s: 120.0,
        scale: 1.0,
    };
    let episode = record(&sumo, &s, &two_minutes).unwrap();
    let mut movements = BTreeSet::new();
    for v in episode.frames.iter().flat_map(|f| &f.vehicles) {
        movements.insert((v.id.split('.').next().unwrap().to_owned(), v.movement));
    }
    for (flow, movement) in [
        ("we", Some(Movement::Straight)),
        ("ns", Some(Movement::Straight)),
        ("wn", Some(Movement::Left)),
        ("ws", Some(Movement::Right)),
        ("side", None),
        ("uturn", None),
        ("short", None),
    ] {
        assert!(
            movements.contains(&(flow.to_owned(), movement)),
            "{flow}: {movements:?}"
        );
    }
    // Both signal groups change in two minutes.
    let colours: BTreeSet<_> = episode
        .frames
        .iter()
        .flat_map(|f| f.signals.values().copied())
        .collect();
    assert!(colours.len() >= 2, "{colours:?}");

    let store = tempfile::tempdir().unwrap();
    let mut admin = settings();
    admin.admin_token = Some("token".into());
    admin.map_store = store.path().to_owned();
    let running = start(&admin).await;
    let utm_info = running
        .engine
        .register_map(registration(&s, "osm-utm", &s.net))
        .await
        .unwrap()
        .map
        .unwrap();
    let near_info = running
        .engine
        .register_map(registration(&s, "osm", &near))
        .await
        .unwrap()
        .map
        .unwrap();
    assert!(!near_info.trained);
    assert_eq!(
        near_info.version, utm_info.version,
        "one X1 in either frame"
    );
    assert_eq!(near_info.signal_groups, utm_info.signal_groups);
    assert_eq!(near_info.signal_groups.len(), 2, "{near_info:?}");
    assert!((utm_info.origin_y - near_info.origin_y + oy).abs() < 1e-6);
    // Built for left-hand traffic, the extract is a map that says so.
    assert!(!utm_info.left_hand_traffic);
    let left = dir.path().join("left.net.xml");
    let mut cmd = sumo.command("netconvert");
    cmd.arg("-c")
        .arg(s.netccfg.as_ref().unwrap())
        .arg("--output-file")
        .arg(&left)
        .args(["--lefthand", "true"])
        .current_dir(&s.dir);
    sumo.run("netconvert", &mut cmd).unwrap();
    let left_info = running
        .engine
        .register_map(registration(&s, "osm-left", &left))
        .await
        .unwrap()
        .map
        .unwrap();
    assert!(left_info.left_hand_traffic, "{left_info:?}");
    assert_eq!(left_info.signal_groups.len(), 2, "{left_info:?}");
    assert_ne!(left_info.version, utm_info.version, "another X1");

    let f = &episode.frames;
    let busiest = (9..f.len()).max_by_key(|&t| f[t].vehicles.len()).unwrap();
    let mut compared = 0;
    for t in [busiest, 9 + (f.len() - 10) / 2, f.len() - 1] {
        let a = running
            .engine
            .predict(scene(f, t, "osm", (ox, oy)), None)
            .await
            .unwrap();
        let b = running
            .engine
            .predict(scene(f, t, "osm-utm", (0.0, 0.0)), None)
            .await
            .unwrap();
        assert!(a.vehicles_outside_map.is_empty());
        assert_eq!(a.vehicles.len(), f[t].vehicles.len());
        assert_eq!(a.vehicles.len(), b.vehicles.len());
        for (va, vb) in a.vehicles.iter().zip(&b.vehicles) {
            assert_eq!(va.vehicle_id, vb.vehicle_id);
            for (sa, sb) in va.samples.iter().zip(&vb.samples) {
                for (pa, pb) in sa.points.iter().zip(&sb.points) {
                    let (x, y) = (pb.x + ox, pb.y + oy);
                    assert!(
                        (pa.x - x).abs() < 1e-6 && (pa.y - y).abs() < 1e-6,
                        "{} at t = {}: ({}, {}) against ({x}, {y})",
                        va.vehicle_id,
                        pa.t,
                        pa.x,
                        pa.y
                    );
                    assert!((pa.speed - pb.speed).abs() < 1e-9 && (pa.yaw - pb.yaw).abs() < 1e-9);
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 3 * 20 * 15, "{compared} points compared");
    running.shutdown().await;
}

/// A data set built at the example's map is read with that map by `maip dataset stats` (and
/// `train`, `eval`: one function picks it) and `render` without `--scenario` — before, they
/// took the shipped intersection's (render: `scenarios/<the map>`, not there) — and another
/// map's `--scenario` is refused, naming both.
#[test]
fn a_data_set_is_read_with_the_map_it_was_recorded_at() {
    let dir = tempfile::tempdir().unwrap();
    for e in std::fs::read_dir(example()).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), dir.path().join(e.file_name())).unwrap();
    }
    let toml = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&toml).unwrap();
    std::fs::write(
        &toml,
        text.replace("episode_s = 1000.0", "episode_s = 60.0"),
    )
    .unwrap();
    let s = Scenario::load(dir.path()).unwrap();
    let root = dir.path().join("data");
    let manifest =
        maip::dataset::build(&common::sumo(), &s, "default", 1.0, &root, 2, |_, _, _| {}).unwrap();
    assert_eq!(manifest.scenario, "osm-example");

    let stats = || {
        let mut cmd = common::maip();
        cmd.args(["dataset", "stats", "--data"]).arg(&root);
        cmd
    };
    let stdout = common::succeeds(&mut stats());
    // Situations are found on the map's own lanes: on another map's, where none of the
    // recorded lanes is, there would be none.
    let count = |label: &str| -> u32 {
        let row = stdout
            .lines()
            .find(|l| l.starts_with(&format!("| {label}")))
            .unwrap_or_else(|| panic!("no {label} in {stdout}"));
        row.split('|')
            .filter_map(|c| c.trim().parse::<u32>().ok())
            .sum()
    };
    assert!(count("queued behind a stopped vehicle") > 0, "{stdout}");
    assert!(count("vehicles through no movement") > 0, "{stdout}");

    // `maip render` finds the map of an episode of the data set the same way.
    let pictures = dir.path().join("pictures");
    common::succeeds(
        common::maip()
            .args(["render", "--episode"])
            .arg(root.join("test/seed-9001"))
            .args(["--frame", "100", "--out"])
            .arg(&pictures),
    );
    assert!(pictures.join("x1.png").is_file());

    let other = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection");
    let stderr = common::fails(stats().arg("--scenario").arg(&other));
    assert!(
        stderr.contains("recorded at map \"osm-example\"")
            && stderr.contains("is map \"intersection\""),
        "{stderr}"
    );
}

/// `maip scenario init` around the example's net — what a user with only a net does — writes a
/// scenario SUMO runs: in five minutes at density 1 every kind of movement is driven (U-turns
/// recorded without one), each flow of 100 veh/h or more is seen, pedestrians cross, and no
/// vehicle teleports or collides. A second init into the same directory is refused, and
/// `build-net` says the scenario has no sources to rebuild its net from.
#[test]
fn a_scenario_written_around_a_net_records_every_movement() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("mine");
    let init = || {
        let mut cmd = common::maip();
        cmd.args(["scenario", "init", "--net"])
            .arg(example().join("osm.net.xml"))
            .arg("--out")
            .arg(&out);
        cmd
    };
    common::succeeds(&mut init());
    let s = Scenario::load(&out).unwrap();
    assert_eq!((s.id.as_str(), s.junction.as_str()), ("mine", "1"));
    let net = maip::map::Net::from_file(&s.net).unwrap();
    let demand = maip::scenario::demand::at_junction(&net, "1", s.aoi_half_size_m).unwrap();

    let five_minutes = RecordSettings {
        seed: 1,
        duration_s: 300.0,
        scale: 1.0,
    };
    let episode = record(&common::sumo(), &s, &five_minutes).unwrap();
    let mut seen: BTreeSet<(String, Option<Movement>)> = BTreeSet::new();
    for v in episode.frames.iter().flat_map(|f| &f.vehicles) {
        let flow = v.id.rsplit_once('.').map_or(v.id.as_str(), |(f, _)| f);
        seen.insert((flow.to_owned(), v.movement));
    }
    for f in &demand.flows {
        // The movement through the junction on the flow's route: its own for the junction's
        // flows, straight on or none for the side street's (junction 6, 34 m west).
        let want = f
            .route
            .windows(2)
            .find(|p| net.edges[&p[0]].to.as_deref() == Some("1"))
            .and_then(|p| net.movement(&p[0], &p[1]));
        let id = format!("{}__{}", f.approach, f.exit);
        let recorded: Vec<_> = seen.iter().filter(|(flow, _)| *flow == id).collect();
        assert!(
            recorded.iter().all(|(_, m)| *m == want),
            "{id}: {recorded:?}, want {want:?}"
        );
        if f.per_hour >= 100.0 {
            assert!(!recorded.is_empty(), "{id} ({} veh/h) not seen", f.per_hour);
        }
    }
    // Into and out of the side street: its turns at junction 6, and with them vehicles that
    // take no movement through the junction.
    let side: Vec<String> = demand
        .flows
        .iter()
        .filter(|f| f.junction == "6")
        .map(|f| format!("{}__{}", f.approach, f.exit))
        .collect();
    assert_eq!(side.len(), 4, "{:?}", demand.flows);
    assert!(
        seen.iter().any(|(flow, _)| side.contains(flow)),
        "no side-street vehicle: {seen:?}"
    );
    for want in [
        Some(Movement::Straight),
        Some(Movement::Left),
        Some(Movement::Right),
        None,
    ] {
        assert!(seen.iter().any(|(_, m)| *m == want), "{want:?}: {seen:?}");
    }
    assert!(
        episode.frames.iter().any(|f| !f.pedestrians.is_empty()),
        "no pedestrians"
    );
    assert!(
        episode.meta.flagged_vehicles.is_empty(),
        "{:?}",
        episode.meta
    );

    let again = common::fails(&mut init());
    assert!(again.contains("exists"), "{again}");
    let rebuild = common::fails(common::maip().args(["build-net", "--scenario"]).arg(&out));
    assert!(rebuild.contains("has no netccfg"), "{rebuild}");
}

/// `maip scenario init` names the groups by compass; the scenario it writes registers on a
/// running server (as `maip-client map register --scenario` sends it) under those names, and
/// its traffic is recorded with them.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_written_scenario_registers_with_its_compass_named_groups() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("mine");
    let options = maip::scenario::init::Options {
        id: "mine".into(),
        junction: None,
        area_half_size_m: 50.0,
        command: "test".into(),
        ..Default::default()
    };
    let w =
        maip::scenario::init::write(Source::Net(&example().join("osm.net.xml")), &out, &options)
            .unwrap();
    let names = ["E.slr+W.slr", "N.slr+S.slr"];
    assert_eq!(w.signal_groups, names);

    let store = tempfile::tempdir().unwrap();
    let mut admin = settings();
    admin.admin_token = Some("token".into());
    admin.map_store = store.path().to_owned();
    let running = start(&admin).await;
    let info = running
        .engine
        .register_map(w.scenario.registration(None).unwrap())
        .await
        .unwrap()
        .map
        .unwrap();
    assert_eq!(info.signal_groups, names);

    let episode = record(
        &common::sumo(),
        &w.scenario,
        &RecordSettings {
            seed: 3,
            duration_s: 60.0,
            scale: 1.0,
        },
    )
    .unwrap();
    let recorded: BTreeSet<&str> = episode
        .frames
        .iter()
        .flat_map(|f| f.signals.keys().map(String::as_str))
        .collect();
    assert_eq!(recorded, names.into_iter().collect());
}

/// A divided road from OpenStreetMap (`docs/examples/osm-divided/`): two one-way carriageways,
/// each crossing node tagged as a signal, are one junction (`cluster_1_2`) with one program of
/// two groups once netconvert joins them; `maip scenario init` finds it, and its walkers cross
/// the divided road through the median (each carriageway's crosswalk crosses one edge).
#[test]
fn a_divided_road_is_one_junction_walked_across_its_median() {
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/examples/osm-divided");
    let sumo = common::sumo();
    let dir = tempfile::tempdir().unwrap();
    let fresh = dir.path().join("fresh.net.xml");
    sumo.build_net(&example.join("divided.netccfg"), &fresh)
        .unwrap();
    let committed = example.join("divided.net.xml");
    assert!(
        common::without_header(&std::fs::read_to_string(&fresh).unwrap())
            == common::without_header(&std::fs::read_to_string(&committed).unwrap()),
        "{} is stale: run `netconvert -c divided.netccfg` there and commit it",
        committed.display()
    );

    let out = dir.path().join("divided");
    let options = maip::scenario::init::Options {
        id: "divided".into(),
        junction: None,
        area_half_size_m: 50.0,
        command: "test".into(),
        ..Default::default()
    };
    let w = maip::scenario::init::write(Source::Net(&committed), &out, &options).unwrap();
    assert_eq!(w.scenario.junction, "cluster_1_2");
    // Named by where the approaches come from: each carriageway is one approach.
    assert_eq!(w.signal_groups, ["E.slr+W.slr", "N.slr+S.slr"]);
    // Both roads' crosswalks are walked: the secondary road's two, and the divided road's two
    // pairs of one-way crosswalks, east and west of the secondary road.
    assert_eq!(w.demand.walks.len(), 8, "{:?}", w.demand.walks);
    assert!(w.demand.skipped_crossings.is_empty(), "{:?}", w.demand);

    let episode = record(
        &sumo,
        &w.scenario,
        &RecordSettings {
            seed: 2,
            duration_s: 300.0,
            scale: 1.0,
        },
    )
    .unwrap();
    // The carriageways' centre lines, m north in the net's frame.
    let net = maip::map::Net::from_file(&w.scenario.net).unwrap();
    let north = |edge: &str| net.lanes[&net.edges[edge].lanes[0]].shape[0][1];
    let (westbound, eastbound) = (north("20#0"), north("21#0"));
    assert!(westbound > eastbound + 5.0, "{westbound} {eastbound}");
    let mut tracks: std::collections::BTreeMap<&str, (f64, f64)> = Default::default();
    for p in episode.frames.iter().flat_map(|f| &f.pedestrians) {
        let t = tracks.entry(p.id.as_str()).or_insert((p.y, p.y));
        *t = (t.0.min(p.y), t.1.max(p.y));
    }
    let across = tracks
        .values()
        .filter(|(lo, hi)| *lo < eastbound && *hi > westbound)
        .count();
    assert!(
        across >= 2,
        "{across} of {} walkers crossed both carriageways",
        tracks.len()
    );
    let mut movements = BTreeSet::new();
    for v in episode.frames.iter().flat_map(|f| &f.vehicles) {
        movements.insert(v.movement);
    }
    assert!(movements.len() == 4, "{movements:?}");
}

/// `maip scenario init --osm` runs netconvert with the documented options: from each example's
/// extract it builds that example's committed net — the divided road's centred on the cluster
/// one of its OSM nodes was joined into — and the scenario has sources, so `build-net`
/// rebuilds the same net.
#[test]
fn a_scenario_from_an_openstreetmap_extract_has_its_sources() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    for (extract, junction, committed, want) in [
        (
            "docs/examples/osm/junction.osm",
            None,
            "docs/examples/osm/osm.net.xml",
            "1",
        ),
        (
            "docs/examples/osm-divided/divided.osm",
            Some("2"),
            "docs/examples/osm-divided/divided.net.xml",
            "cluster_1_2",
        ),
    ] {
        let out = dir.path().join(want);
        let mut init = common::maip();
        init.args(["scenario", "init", "--osm"])
            .arg(root.join(extract))
            .arg("--out")
            .arg(&out);
        if let Some(j) = junction {
            init.args(["--junction", j]);
        }
        common::succeeds(&mut init);
        let s = Scenario::load(&out).unwrap();
        assert_eq!(s.junction, want);
        let same = |net: &Path| {
            common::without_header(&std::fs::read_to_string(net).unwrap())
                == common::without_header(&std::fs::read_to_string(root.join(committed)).unwrap())
        };
        assert!(same(&s.net), "{extract}: not the committed {committed}");
        std::fs::remove_file(&s.net).unwrap();
        common::succeeds(common::maip().args(["build-net", "--scenario"]).arg(&out));
        assert!(same(&s.net), "{extract}: build-net built another net");
    }
    // A junction the net does not have is refused after netconvert ran, and nothing is left:
    // no directory, no staging directory beside it.
    let stderr = common::fails(
        common::maip()
            .args(["scenario", "init", "--junction", "99", "--osm"])
            .arg(root.join("docs/examples/osm-divided/divided.osm"))
            .arg("--out")
            .arg(dir.path().join("refused")),
    );
    assert!(
        stderr.contains("no junction \"99\"")
            && stderr.contains("cluster_1_2 (4 approaches, signalised)"),
        "{stderr}"
    );
    let mut left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["1", "cluster_1_2"]);
}
