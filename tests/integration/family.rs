//! A small family built and scored end to end: `maip::dataset::build_family` over copies of two
//! shipped maps (one training, one held out; short episodes) and
//! `maip::eval::family::evaluate_family` on them, as they are and with every map and its
//! scenes turned about its junction (`maip eval --rotate-deg`).

use crate::common;

use std::path::Path;

use maip::dataset::family::{FamilySpec, build_family};
use maip::dataset::{FamilyManifest, MapGroup};
use maip::eval::family::{FamilyScores, FamilySplit, evaluate_family};
use maip::eval::{EvalSettings, Group, Method, MethodScores};
use maip::model::Artifact;
use maip::scenario::Split;

/// `ids`' scenario directories copied under `to`, one 150 s episode per split.
fn short_copies(ids: &[&str], to: &Path) {
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    for id in ids {
        let dir = to.join(id);
        std::fs::create_dir_all(&dir).unwrap();
        for e in std::fs::read_dir(shipped.join(id)).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_file() {
                std::fs::copy(e.path(), dir.join(e.file_name())).unwrap();
            }
        }
        let toml = dir.join("scenario.toml");
        let text = std::fs::read_to_string(&toml).unwrap();
        let short = text
            .replace("episode_s = 1000.0", "episode_s = 150.0")
            .replace("train = [1, 2, 3, 4]", "train = [1]")
            .replace("test = [9001, 9002]", "test = [9001]");
        assert_ne!(
            short, text,
            "{id}'s splits are not the ones this test shortens"
        );
        std::fs::write(&toml, short).unwrap();
    }
}

#[allow(deprecated)] // NdArray is the service's CPU backend
fn device() -> burn::tensor::Device {
    burn::tensor::Device::ndarray()
}

fn group(scores: &FamilyScores, g: MapGroup) -> &[MethodScores] {
    &scores.groups.iter().find(|(x, _)| *x == g).unwrap().1
}

/// A family's generated maps are drawn into the data set's `scenarios/` as it is built, named
/// by their generator seed, in their group, with the seeds the spec gives them.
#[test]
fn a_family_draws_its_generated_maps_into_the_data_set() {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path().join("data");
    let spec = FamilySpec {
        train: Vec::new(),
        validation: Vec::new(),
        test: Vec::new(),
        generated: Some(maip::dataset::family::Generated {
            train: [4, 4],
            validation: [1, 0],
            test: [7, 7],
            train_seeds: vec![1],
            validation_seeds: vec![101],
            test_seeds: vec![9001],
            episode_s: 20.0,
        }),
    };
    let built = build_family(
        &common::sumo(),
        &spec,
        &tmp.path().join("scenarios"),
        "default",
        &root,
        2,
        |_, _, _, _| {},
    )
    .unwrap();
    let ids: Vec<(&str, MapGroup)> = built
        .maps
        .iter()
        .map(|m| (m.id.as_str(), m.group))
        .collect();
    assert_eq!(ids, [("gen-4", MapGroup::Train), ("gen-7", MapGroup::Test)]);
    for m in &built.maps {
        let s = maip::scenario::Scenario::load(Path::new(&m.scenario)).unwrap();
        assert_eq!(s.id, m.id);
        assert_eq!(Path::new(&m.scenario), root.join("scenarios").join(&m.id));
        assert_eq!(s.splits.test, [9001]);
    }
    assert_eq!(
        built.maps[0].splits,
        [maip::scenario::Split::Train, maip::scenario::Split::Test]
    );
}

#[test]
fn a_family_is_scored_alike_by_the_baselines_when_every_map_and_its_scenes_are_turned() {
    let tmp = tempfile::tempdir().unwrap();
    let (scenarios, root) = (tmp.path().join("scenarios"), tmp.path().join("data"));
    short_copies(&["t-junction", "y-junction"], &scenarios);
    let spec = FamilySpec {
        train: vec!["t-junction".into()],
        validation: Vec::new(),
        test: vec!["y-junction".into()],
        generated: None,
    };
    let built = build_family(
        &common::sumo(),
        &spec,
        &scenarios,
        "default",
        &root,
        2,
        |_, _, _, _| {},
    )
    .unwrap();
    assert_eq!(built, FamilyManifest::read(&root).unwrap());

    let model = Artifact::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("models/maip-family"),
        &device(),
    )
    .unwrap();
    let methods = [
        Method::ConstantVelocity,
        Method::Ctra,
        Method::Model(Box::new(model)),
    ];
    let settings = EvalSettings {
        samples: 4,
        horizon: 15,
        frame_stride: 10,
        seed: 1,
        draws: Default::default(),
        noise: None,
    };
    let score = |rotate: Option<f64>| {
        let data = FamilySplit {
            root: &root,
            family: &built,
            split: Split::Test,
            rotate,
            groups: &[],
        };
        evaluate_family(
            &methods,
            &data,
            &settings,
            |_| maip::map::DEFAULT_RESOLUTION,
            &device(),
        )
        .unwrap()
    };
    let (plain, turned) = (score(None), score(Some(100f64.to_radians())));

    // `maip eval --json` on a family writes what it scored: per map, per map group, the bars.
    let json = tmp.path().join("scores.json");
    common::succeeds(
        common::maip()
            .arg("eval")
            .args(["--data".as_ref(), root.as_os_str()])
            .args([
                "--model",
                concat!(env!("CARGO_MANIFEST_DIR"), "/models/maip-family"),
            ])
            .args([
                "--k",
                "4",
                "--horizon",
                "15",
                "--frame-stride",
                "10",
                "--seed",
                "1",
            ])
            .args(["--json".as_ref(), json.as_os_str()])
            .args(["--out".as_ref(), tmp.path().join("scores.md").as_os_str()]),
    );
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let maps: Vec<&str> = written["scores"]["maps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["map"].as_str().unwrap())
        .collect();
    assert_eq!(maps, ["t-junction", "y-junction"]);
    // The model's held-out minADE as the library scored it (same seed, K, frames and draws).
    let cli_test = &written["scores"]["groups"]
        .as_array()
        .unwrap()
        .iter()
        .find(|g| g[0] == "test")
        .unwrap()[1];
    let cli_maip = cli_test
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["kind"] == "maip")
        .unwrap();
    let lib_maip = &group(&plain, MapGroup::Test)[2].groups[&Group::All];
    let cli_ade = cli_maip["groups"]["all"]["min_ade"].as_f64().unwrap();
    assert!(
        (cli_ade - lib_maip.min_ade).abs() < 1e-9,
        "{cli_ade} against {}",
        lib_maip.min_ade
    );
    assert!(
        written["bars"]
            .as_array()
            .unwrap()
            .iter()
            .any(|b| b["claim"].as_str().unwrap().contains("held-out") && b["holds"].is_boolean()),
        "{}",
        written["bars"]
    );
    for g in [MapGroup::Train, MapGroup::Test] {
        let (a, b) = (group(&plain, g), group(&turned, g));
        for (ma, mb) in a.iter().zip(b) {
            // The motion groups come from the map (lanes, the junction's area): the same
            // windows fall in each only if the map turned with its scenes.
            for (grp, sa) in &ma.groups {
                assert_eq!(sa.windows, mb.groups[grp].windows, "{} {grp:?}", ma.method);
            }
            let (sa, sb) = (&ma.groups[&Group::All], &mb.groups[&Group::All]);
            assert!(sa.windows > 50, "{g:?}: {} windows", sa.windows);
            // Alike to the rounding of the turned coordinates.
            let same = (sa.min_ade - sb.min_ade).abs() < 1e-6 * sa.min_ade
                && (sa.yaw_rmse_deg[14].mean - sb.yaw_rmse_deg[14].mean).abs() < 1e-4;
            match ma.method.as_str() {
                // A rigid motion changes nothing for extrapolation.
                "constant velocity" | "CTRA" => assert!(
                    same,
                    "{g:?} {}: minADE {} / {}",
                    ma.method, sa.min_ade, sb.min_ade
                ),
                // The allocentric model reads absolute headings and the map's orientation: its
                // answers change, but it still reads the turned map (off its roads, they would
                // be far worse than the plain map's).
                _ => {
                    assert!(!same, "{g:?}: the model's scores did not move");
                    assert!(
                        sb.min_ade < 1.5 * sa.min_ade,
                        "{g:?}: minADE {} turned against {}",
                        sb.min_ade,
                        sa.min_ade
                    );
                }
            }
        }
    }
}
