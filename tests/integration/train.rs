//! `maip::train` end to end on a small SUMO data set: the smoke preset trains, saves and
//! reloads; training is deterministic for a seed; a resumed run equals an uninterrupted one.

use crate::common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use burn::tensor::Device;
use maip::dataset::{Manifest, WindowSpec, build, windows};
use maip::infer::{Convolver, Sampler};
use maip::model::{Artifact, ModelKind};
use maip::scenario::{Scenario, Split};
use maip::train::{TrainConfig, TrainJob, train};
use rand::SeedableRng;

/// One small data set for every test of this file: 150 s per split.
fn dataset() -> &'static (PathBuf, Scenario) {
    static DATA: OnceLock<(PathBuf, Scenario)> = OnceLock::new();
    DATA.get_or_init(|| {
        let (dir, s) = common::scenario_copy(|t| {
            t.replace("episode_s = 1000.0", "episode_s = 150.0")
                .replace("train = [1, 2, 3, 4, 5, 6, 7, 8]", "train = [1]")
                .replace("validation = [101, 102]", "validation = [101]")
                .replace("test = [9001, 9002]", "test = [9001]")
        });
        let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join("train-data");
        let _ = std::fs::remove_dir_all(&root);
        build(&common::sumo(), &s, "default", 1.0, &root, 2, |_, _, _| {}).unwrap();
        // The scenario's files must outlive the tests that read its map.
        let scenario_dir = root.join("scenario");
        std::fs::create_dir_all(&scenario_dir).unwrap();
        for e in std::fs::read_dir(dir.path()).unwrap() {
            let e = e.unwrap();
            std::fs::copy(e.path(), scenario_dir.join(e.file_name())).unwrap();
        }
        let s = Scenario::load(&scenario_dir).unwrap();
        (root, s)
    })
}

fn job<'a>(config: TrainConfig, out: &'a Path, checkpoint: &'a Path, resume: bool) -> TrainJob<'a> {
    let (root, scenario) = dataset();
    TrainJob {
        config,
        preset: "smoke".into(),
        dataset: root,
        scenario: Some(scenario),
        out,
        checkpoint,
        resume,
        max_curvature: None,
        progress: false,
        command: "cargo test".into(),
    }
}

fn smoke(kind: ModelKind) -> TrainConfig {
    TrainConfig::preset("smoke", kind).unwrap()
}

#[allow(deprecated)] // NdArray is the service's CPU backend
fn ndarray() -> Device {
    Device::ndarray()
}

/// The scene [`predict`] predicts: the test episode's frames up to its 41st window's current
/// frame (the last).
fn test_scene() -> Vec<maip::scene::Frame> {
    let (root, _) = dataset();
    let mut test = Manifest::read(root)
        .unwrap()
        .load_split(root, Split::Test)
        .unwrap();
    let mut frames = std::mem::take(&mut test[0].frames);
    let current = windows(&frames, WindowSpec::DEFAULT)[40].current;
    frames.truncate(current + 1);
    frames
}

/// Every vehicle of [`test_scene`]'s last frame, through `artifact` with K = 20.
fn predict(artifact: &Artifact, device: &Device) -> maip::infer::Prediction {
    let (_, scenario) = dataset();
    let frames = test_scene();
    let (_, _, layout) = maip::map::load(scenario, artifact.meta.model.resolution_m).unwrap();
    artifact.meta.maps[0].check(&layout).unwrap();
    let fb = artifact.feature_builder(&layout).unwrap();
    let last = frames.last().unwrap();
    let ids: Vec<&str> = last.vehicles.iter().map(|v| v.id.as_str()).collect();
    let batch = fb.build(&frames, &ids).unwrap();
    let st = artifact.model.static_features(fb.x1_tensor(device));
    let mut rng = rand::rngs::StdRng::seed_from_u64(3);
    Sampler::new(artifact, Convolver::Device).sample(&st, batch, 20, &mut rng, device)
}

#[test]
fn smoke_preset_trains_saves_and_reloads_on_both_cpu_backends() {
    use maip::features::InputFrame::{Allocentric, Egocentric};
    for (kind, frame) in [
        (ModelKind::Maip, Allocentric),
        (ModelKind::MaipRecursive, Allocentric),
        (ModelKind::Maip, Egocentric),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let (out, ckpt) = (dir.path().join("model"), dir.path().join("ckpt"));
        let mut config = smoke(kind);
        config.model.input_frame = Some(frame);
        let summary = train(&job(config, &out, &ckpt, false)).unwrap();
        assert_eq!(summary.epochs_run, 2);
        assert!(summary.history.iter().all(|e| e.val_loss.is_finite()));
        assert!(summary.samples_per_s > 0.0);

        let a = Artifact::load(&out, &ndarray()).unwrap();
        assert_eq!(a.meta.name, kind.name());
        assert_eq!(a.meta.model.frame(), frame);
        assert_eq!(a.meta.training.as_ref().unwrap(), &summary);
        let p = predict(&a, &ndarray());
        assert_eq!((p.samples, p.steps), (20, 5));
        assert!(p.vehicles > 0);
        assert!(p.speed.iter().all(|v| v.is_finite() && *v >= 0.0));
        assert!(p.yaw.iter().all(|y| y.abs() <= std::f32::consts::PI + 1e-6));
        // 0.2 s ahead every sample's yaw is near the vehicle's own heading, in either frame
        // (an egocentric model's X4 yaw is 0 now: the future must decode from the heading).
        let now = test_scene().pop().unwrap();
        for (b, h) in now.vehicles.iter().map(|v| v.yaw as f32).enumerate() {
            for k in 0..p.samples {
                let d = maip::scene::wrap_angle(f64::from(p.yaw(b, k)[0] - h));
                assert!(
                    d.abs() < 0.5,
                    "{kind} {frame}: vehicle {b} heading {h}, yaw {}",
                    p.yaw(b, k)[0]
                );
            }
        }
        // z ~ N(0, I) makes the samples differ.
        assert_ne!(p.speed(0, 0), p.speed(0, 1));

        let flex = Device::flex();
        let q = predict(&Artifact::load(&out, &flex).unwrap(), &flex);
        let worst = p
            .speed
            .iter()
            .zip(&q.speed)
            .chain(p.yaw.iter().zip(&q.yaw))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(
            worst < 1e-4,
            "{kind} {frame}: NdArray and flex differ by {worst}"
        );
    }
}

#[test]
fn deterministic_cnn_lstm_repeats_its_one_future() {
    let dir = tempfile::tempdir().unwrap();
    let (out, ckpt) = (dir.path().join("model"), dir.path().join("ckpt"));
    train(&job(
        smoke(ModelKind::CnnLstm).with_max_epochs(1),
        &out,
        &ckpt,
        false,
    ))
    .unwrap();
    let a = Artifact::load(&out, &ndarray()).unwrap();
    let p = predict(&a, &ndarray());
    assert_eq!(p.speed(0, 0), p.speed(0, 19));
}

#[test]
fn same_seed_same_model_and_a_resumed_run_equals_an_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let kind = ModelKind::CnnCvae;
    train(&job(smoke(kind), &d.join("a"), &d.join("ca"), false)).unwrap();
    train(&job(smoke(kind), &d.join("b"), &d.join("cb"), false)).unwrap();
    // Stopped after one epoch, then resumed to two.
    train(&job(
        smoke(kind).with_max_epochs(1),
        &d.join("c"),
        &d.join("cc"),
        false,
    ))
    .unwrap();
    let resumed = train(&job(smoke(kind), &d.join("c"), &d.join("cc"), true)).unwrap();
    assert_eq!(resumed.epochs_run, 2);
    assert_eq!(resumed.history.len(), 2);
    // A different seed trains a different model.
    train(&job(
        smoke(kind).with_seed(7),
        &d.join("e"),
        &d.join("ce"),
        false,
    ))
    .unwrap();

    let device = ndarray();
    let p = |name: &str| predict(&Artifact::load(&d.join(name), &device).unwrap(), &device);
    let a = p("a");
    assert_eq!(a, p("b"));
    assert_eq!(a, p("c"));
    assert_ne!(a, p("e"));
}

#[test]
fn fine_tuning_starts_from_an_artifact_in_other_units_and_records_it() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let base = smoke(ModelKind::Maip).with_max_epochs(1);
    train(&job(base.clone(), &d.join("base"), &d.join("cb"), false)).unwrap();
    let parent = Artifact::read_meta(&d.join("base")).unwrap();
    let tuned = base
        .with_init(Some(d.join("base").display().to_string()))
        .with_step_scales(true)
        .with_censor_standing(true)
        .with_learning_rate(1e-3)
        .with_max_epochs(3);
    let (out, ckpt) = (d.join("tuned"), d.join("ct"));
    let mut j = job(tuned, &out, &ckpt, false);
    j.max_curvature = Some(0.35);
    let summary = train(&j).unwrap();
    let meta = Artifact::read_meta(&d.join("tuned")).unwrap();
    assert_eq!(
        meta.version,
        format!("{}.tune{}", parent.version, summary.best_epoch)
    );
    // Its inputs are its parent's; its outputs have a scale per frame; the bound is stored.
    assert_eq!(meta.normalizer, parent.normalizer);
    assert_eq!(meta.step_scales.as_ref().map(Vec::len), Some(5));
    assert_eq!(meta.max_curvature, Some(0.35));
    // The parent's whole training is on record, and the kept epoch beat the parent's own loss.
    let init = summary.init.as_ref().unwrap();
    assert_eq!(init.training.as_deref(), parent.training.as_ref());
    let kept = &summary.history[summary.best_epoch - 1];
    assert!(kept.val_loss < init.val_loss, "{summary:?}");
    let p = predict(
        &Artifact::load(&d.join("tuned"), &ndarray()).unwrap(),
        &ndarray(),
    );
    assert!(p.speed.iter().all(|v| v.is_finite() && *v >= 0.0));
    // A network of another shape is refused.
    let other = smoke(ModelKind::CnnLstm).with_init(Some(d.join("base").display().to_string()));
    let err = train(&job(other, &d.join("x"), &d.join("cx"), false))
        .unwrap_err()
        .to_string();
    assert!(err.contains("is not this run's"), "{err}");
}

#[test]
fn resume_refuses_a_checkpoint_of_other_settings() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let c = smoke(ModelKind::Maip).with_max_epochs(1);
    train(&job(c.clone(), &d.join("a"), &d.join("ck"), false)).unwrap();
    let err = train(&job(
        c.with_learning_rate(0.01),
        &d.join("a"),
        &d.join("ck"),
        true,
    ))
    .unwrap_err()
    .to_string();
    assert!(err.contains("other settings"), "{err}");
}

#[test]
fn evaluation_of_a_tiny_model_end_to_end() {
    use maip::baselines::idm::IdmParams;
    use maip::dataset::situations::Classifier;
    use maip::eval::{EvalSettings, Group, Method, evaluate, report};

    let dir = tempfile::tempdir().unwrap();
    let (out, ckpt) = (dir.path().join("model"), dir.path().join("ckpt"));
    train(&job(
        smoke(ModelKind::Maip).with_max_epochs(1),
        &out,
        &ckpt,
        false,
    ))
    .unwrap();
    let device = ndarray();
    let (root, scenario) = dataset();
    let manifest = Manifest::read(root).unwrap();
    let test = manifest.load_split(root, Split::Test).unwrap();
    let (net, groups, layout) = maip::map::load(scenario, 2.0).unwrap();
    let classifier = Classifier::new(&net, &scenario.junction, groups);
    let s = EvalSettings {
        samples: 5,
        horizon: 5,
        frame_stride: 10,
        seed: 1,
        draws: Default::default(),
    };
    let methods = [
        Method::ConstantVelocity,
        Method::Idm(IdmParams::default()),
        Method::Model(Box::new(Artifact::load(&out, &device).unwrap())),
    ];
    let results: Vec<_> = methods
        .iter()
        .map(|m| evaluate(m, &layout, &classifier, &test, &s, &device).unwrap())
        .collect();
    let all: Vec<_> = results.iter().map(|r| &r.groups[&Group::All]).collect();
    assert!(all[0].windows > 50);
    assert!(all.iter().all(|s| s.windows == all[0].windows));
    assert_eq!((all[0].samples, all[2].samples), (1, 5));
    for sc in &all {
        assert!(sc.min_ade.is_finite() && sc.min_fde >= 0.0);
        assert!(sc.speed_rmse.iter().all(|m| m.mean.is_finite()));
        // Errors grow with the horizon for every method on real traffic.
        assert!(sc.speed_rmse[4].mean > sc.speed_rmse[0].mean);
    }
    // One deterministic sample: its best is its only one, and it has no spread.
    assert_eq!(all[0].min_fde, all[0].mean_fde);
    assert_eq!(all[0].yaw_rmse_deg[0].std, None);
    assert!(all[2].yaw_rmse_deg[0].std.is_some());
    // Windows fall into the situation groups; free flow plus the situations cover them all.
    let groups_total: usize = results[0]
        .groups
        .iter()
        .filter(|(g, _)| **g != Group::All)
        .map(|(_, s)| s.windows)
        .sum();
    assert!(groups_total >= all[0].windows);
    let md = report::table_one(&results, Group::All);
    assert!(
        md.contains("| constant velocity | θ (°) |") && md.contains(" ± "),
        "{md}"
    );
}

/// `maip eval --out` is the one command behind docs/results.md: the document must hold every
/// section, one model row per artifact, and a verdict on each of the bar's claims.
#[test]
fn eval_writes_the_results_document() {
    let dir = tempfile::tempdir().unwrap();
    let mut args: Vec<String> = Vec::new();
    for (name, kind, seed) in [
        ("maip", ModelKind::Maip, 1),
        ("lstm-1", ModelKind::CnnLstm, 1),
        ("lstm-2", ModelKind::CnnLstm, 2),
    ] {
        let out = dir.path().join(name);
        let config = smoke(kind).with_max_epochs(1).with_seed(seed);
        train(&job(
            config,
            &out,
            &dir.path().join(format!("{name}.ckpt")),
            false,
        ))
        .unwrap();
        let flag = if kind == ModelKind::CnnLstm {
            "--ensemble-member"
        } else {
            "--model"
        };
        args.extend([flag.to_owned(), out.display().to_string()]);
    }
    let (root, scenario) = dataset();
    let (doc, json) = (
        dir.path().join("results.md"),
        dir.path().join("results.json"),
    );
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_maip"))
        .arg("eval")
        .args(["--data", &root.display().to_string()])
        .args(["--scenario", &scenario.dir.display().to_string()])
        .args(&args)
        .args(["--k", "4", "--frame-stride", "15", "--figure", "img/a.png"])
        // Not the default horizon (5), so that the report's T_p is the one asked for.
        .args(["--horizon", "4"])
        .args([
            "--out",
            &doc.display().to_string(),
            "--json",
            &json.display().to_string(),
        ])
        .status()
        .unwrap();
    assert!(status.success());
    let md = std::fs::read_to_string(&doc).unwrap();
    for section in [
        "# Results",
        "## The models",
        "## Table I",
        "## Displacement",
        "## What sampling adds",
        "## By situation",
        "## Multimodality",
        "## The bar",
        "![img/a.png](img/a.png)",
    ] {
        assert!(md.contains(section), "{section} missing from\n{md}");
    }
    // The horizon scored is the one asked for, and the command is the one that ran.
    assert!(md.contains("with T_p = 4\nrecorded future frames"), "{md}");
    assert!(md.contains("Written by `maip eval`"), "{md}");
    assert!(md.contains(" eval --data "), "{md}");
    assert!(md.contains("| MAIP (smoke) | θ (°) |"), "{md}");
    assert!(
        md.contains("| CNN-LSTM (smoke), ensemble of 2 | θ (°) |"),
        "{md}"
    );
    // Two ensemble members and one MAIP: three rows in the models table.
    assert_eq!(md.matches("| smoke | 1 (1) |").count(), 3, "{md}");
    let verdicts = md
        .lines()
        .filter(|l| l.ends_with(')') && (l.contains(" — holds (") || l.contains(" — **fails** (")))
        .count();
    // MAIP: yaw, speed, minFDE; both learned methods against constant velocity.
    assert_eq!(verdicts, 5, "{md}");
    let scores: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let kinds: Vec<serde_json::Value> = scores
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["kind"].clone())
        .collect();
    use serde_json::json;
    assert_eq!(
        kinds,
        [
            json!(null),
            json!(null),
            json!(null),
            json!("maip"),
            json!("cnn-lstm")
        ]
    );
}
