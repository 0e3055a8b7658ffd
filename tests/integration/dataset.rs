//! `maip::dataset::build` on a small copy of the scenario: splits, manifest, windows, stats.

use crate::common;

use std::collections::BTreeSet;

use maip::dataset::situations::{Classifier, Situation};
use maip::dataset::stats::split_stats;
use maip::dataset::{Manifest, WindowSpec, build};
use maip::map::{Net, SignalGroups};
use maip::scenario::Split;

#[test]
fn builds_disjoint_splits_and_counts_situations() {
    let (_dir, s) = common::scenario_copy(|t| {
        t.replace("episode_s = 1000.0", "episode_s = 240.0")
            .replace("train = [1, 2, 3, 4, 5, 6, 7, 8]", "train = [1, 2]")
            .replace("validation = [101, 102]", "validation = [101]")
            .replace("test = [9001, 9002]", "test = [9001]")
    });
    let out = tempfile::tempdir().unwrap();
    let built = build(
        &common::sumo(),
        &s,
        "default",
        1.0,
        out.path(),
        2,
        |_, _, _| {},
    )
    .unwrap();
    assert_eq!(built, Manifest::read(out.path()).unwrap());
    let seeds: Vec<(Split, u64)> = built.episodes.iter().map(|e| (e.split, e.seed)).collect();
    assert_eq!(
        seeds,
        [
            (Split::Train, 1),
            (Split::Train, 2),
            (Split::Validation, 101),
            (Split::Test, 9001)
        ]
    );

    let net = Net::from_file(&s.net).unwrap();
    let groups = SignalGroups::new(&net, "C", &s.signal_groups).unwrap();
    let classifier = Classifier::new(&net, "C", groups);
    let mut ids_by_split = Vec::new();
    for split in Split::ALL {
        let episodes = built.load_split(out.path(), split).unwrap();
        let st = split_stats(&episodes, WindowSpec::DEFAULT, &classifier);
        assert_eq!(st.frames, episodes.len() * 1200);
        assert!(st.windows > st.windows_full_history && st.windows_full_history > 1000);
        assert!(st.vehicles_p5 <= st.vehicles_p95 && st.vehicles_mean > 1.0);
        ids_by_split.push(
            episodes
                .iter()
                .flat_map(|e| e.frames.iter().map(move |f| (e.meta.seed, f.step)))
                .collect::<BTreeSet<_>>(),
        );
        if split == Split::Train {
            // Eight simulated minutes of the default scene hold every challenging case.
            for k in [
                Situation::UnprotectedLeftTurn,
                Situation::RightTurnMerge,
                Situation::PedestrianYield,
                Situation::StopAtRed,
            ] {
                assert!(
                    st.situations[&k] > 0,
                    "{k:?} never occurs: {:?}",
                    st.situations
                );
            }
        }
    }
    // No frame (seed, step) is in two splits.
    assert!(ids_by_split[0].is_disjoint(&ids_by_split[1]));
    assert!(ids_by_split[0].is_disjoint(&ids_by_split[2]));
    assert!(ids_by_split[1].is_disjoint(&ids_by_split[2]));
}
