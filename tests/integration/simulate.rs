//! End to end: the real SUMO on the shipped scenario, through `maip::sim::record` and the
//! on-disk format.

use crate::common;

use std::collections::BTreeSet;

use maip::dataset::format;
use maip::scene::{DT, Episode, Movement, SignalColour};
use maip::sim::{RecordSettings, record};

fn two_minutes(seed: u64) -> Episode {
    let settings = RecordSettings {
        seed,
        duration_s: 120.0,
        scale: 1.0,
    };
    record(&common::sumo(), &common::scenario(), &settings).unwrap()
}

#[test]
fn two_simulated_minutes_hold_the_scene() {
    let s = common::scenario();
    let e = two_minutes(7);
    assert_eq!(e.frames.len(), 600, "120 s at 5 Hz");
    assert_eq!(e.frames[0].step as f64 * DT, s.warmup_s);
    assert!(e.frames.windows(2).all(|w| w[1].step == w[0].step + 1));
    assert_eq!(e.meta.sumo_version, "1.28.0");

    let half = s.aoi_half_size_m;
    let mut movements = BTreeSet::new();
    let mut colours = BTreeSet::new();
    let mut on_crosswalk = 0;
    let mut vehicles_seen = 0;
    for f in &e.frames {
        for v in &f.vehicles {
            assert!(
                v.x.abs() <= half && v.y.abs() <= half,
                "{} outside the area",
                v.id
            );
            assert!(v.yaw > -std::f64::consts::PI && v.yaw <= std::f64::consts::PI);
            movements.insert(v.movement);
            vehicles_seen += 1;
        }
        on_crosswalk += f
            .pedestrians
            .iter()
            .filter(|p| p.edge.starts_with(":C_c"))
            .count();
        for (g, c) in &f.signals {
            colours.insert((g.clone(), *c));
        }
    }
    assert!(vehicles_seen as f64 / 600.0 > 2.0, "vehicles in the area");
    assert_eq!(
        movements,
        // Every route of the shipped demand crosses the junction: none without a movement.
        BTreeSet::from([
            Some(Movement::Straight),
            Some(Movement::Left),
            Some(Movement::Right)
        ])
    );
    for g in ["ns", "ew"] {
        for c in [SignalColour::Green, SignalColour::Yellow, SignalColour::Red] {
            assert!(colours.contains(&(g.to_owned(), c)), "{g} never {c:?}");
        }
    }
    assert!(
        on_crosswalk > 100,
        "pedestrians on crosswalks: {on_crosswalk}"
    );
}

#[test]
fn positions_are_centres_and_yaw_follows_the_lane() {
    let s = common::scenario();
    let net = maip::map::Net::from_file(&s.net).unwrap();
    let e = two_minutes(7);
    let mut checked = 0;
    for v in e.frames.iter().flat_map(|f| &f.vehicles) {
        // On the straight incoming lanes the front bumper is lane_pos along the centre line.
        let Some(lane) = net.lanes.get(&v.lane) else {
            continue;
        };
        // Whole vehicle on the straight lane (not partly still on a curve in the junction).
        if v.lane.starts_with(':') || lane.shape.len() != 2 || v.lane_pos < v.length + 0.5 {
            continue;
        }
        let [[x0, y0], [x1, y1]] = [lane.shape[0], lane.shape[1]];
        let heading = (y1 - y0).atan2(x1 - x0);
        let t = v.lane_pos / lane.length;
        let front = (x0 + t * (x1 - x0), y0 + t * (y1 - y0));
        let centre = (
            front.0 - 0.5 * v.length * heading.cos(),
            front.1 - 0.5 * v.length * heading.sin(),
        );
        assert!(
            (v.x - centre.0).abs() < 0.05 && (v.y - centre.1).abs() < 0.05,
            "{} at ({}, {}) vs lane-based centre {centre:?}",
            v.id,
            v.x,
            v.y
        );
        assert!(
            maip::scene::wrap_angle(v.yaw - heading).abs() < 0.02,
            "{} yaw",
            v.id
        );
        checked += 1;
    }
    assert!(checked > 500, "checked {checked}");
}

#[test]
fn same_seed_same_bytes_other_seed_other_traffic() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a");
    let b = dir.path().join("b");
    let first = two_minutes(3);
    format::write_episode(&a, &first).unwrap();
    format::write_episode(&b, &two_minutes(3)).unwrap();
    let bytes = |p: &std::path::Path| std::fs::read(format::paths(p).0).unwrap();
    assert_eq!(bytes(&a), bytes(&b));
    // The round trip through the file gives back the same episode.
    assert_eq!(format::read_episode(&a).unwrap(), first);
    assert_ne!(two_minutes(4).frames, first.frames);
}
