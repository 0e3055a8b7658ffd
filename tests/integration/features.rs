//! One feature pipeline: a scene taken from a recorded data-set window and the same scene
//! written by hand as a client would send it (no SUMO lane ids, no true movements, vehicles in
//! another order) give identical tensors.

use crate::common;

use maip::dataset::{WindowSpec, windows};
use maip::features::{FeatureBuilder, Normalizer};
use maip::scene::Frame;
use maip::sim::{RecordSettings, record};

#[test]
fn dataset_window_and_hand_written_scene_give_identical_tensors() {
    let s = common::scenario();
    let (_, _, layout) = maip::map::load(&s, maip::map::DEFAULT_RESOLUTION).unwrap();
    let settings = RecordSettings {
        seed: 11,
        duration_s: 60.0,
        scale: 2.0,
    };
    let episode = record(&common::sumo(), &s, &settings).unwrap();
    let spec = WindowSpec::DEFAULT;
    let all = windows(&episode.frames, spec);
    // A frame with several targets, some with a short history.
    let t = all
        .iter()
        .map(|w| w.current)
        .max_by_key(|&t| all.iter().filter(|w| w.current == t).count())
        .unwrap();
    let targets: Vec<&str> = all
        .iter()
        .filter(|w| w.current == t)
        .map(|w| w.vehicle.as_str())
        .collect();
    assert!(targets.len() >= 3, "{targets:?}");

    // Fit the normaliser on the episode's windows, as training does.
    let plain = FeatureBuilder::new(&layout, spec.history, Normalizer::identity()).unwrap();
    let norm = plain
        .fit_normalizer(std::slice::from_ref(&episode), spec, 7)
        .unwrap();
    assert!(
        norm.std.iter().all(|s| *s > 0.0) && norm.std[4] > 1.0,
        "speed spread: {norm:?}"
    );
    let builder = FeatureBuilder::new(&layout, spec.history, norm).unwrap();

    let from_dataset = builder.build(&episode.frames[..=t], &targets).unwrap();

    let start = (t + 1).saturating_sub(spec.history);
    let by_hand: Vec<Frame> = episode.frames[start..=t]
        .iter()
        .map(|f| {
            let mut f = f.clone();
            f.vehicles.reverse();
            for v in &mut f.vehicles {
                v.lane.clear();
                v.lane_pos = 0.0;
                v.movement = None;
            }
            for p in &mut f.pedestrians {
                p.edge.clear();
            }
            f
        })
        .collect();
    let from_client = builder.build(&by_hand, &targets).unwrap();
    assert_eq!(from_dataset, from_client);
    // And the tensors carry something: masked dynamic maps are not empty.
    assert!(from_dataset.x2.nonzeros() > 100);
}
