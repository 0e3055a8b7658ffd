//! `maip::train` end to end on a small SUMO data set: the smoke preset trains, saves and
//! reloads; training is deterministic for a seed; a resumed run equals an uninterrupted one,
//! whether it stopped at an epoch's end, at SIGTERM mid-epoch or killed after a checkpoint.

use crate::common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use burn::tensor::Device;
use maip::dataset::{Manifest, WindowSpec, build, windows};
use maip::infer::{Convolver, Sampler};
use maip::model::{Artifact, ModelKind};
use maip::scenario::{Scenario, Split};
use maip::serve::Backend;
use maip::train::{ConvPath, TrainConfig, TrainJob, train};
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
        convs: ConvPath::Active,
        checkpoint_every: None,
        stop: None,
        log_every: 50,
        backend: Backend::Flex,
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
        noise: None,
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
    // Four baselines (constant velocity, CTRA, fitted CTRA, IDM), then the two networks.
    assert_eq!(
        kinds,
        [
            json!(null),
            json!(null),
            json!(null),
            json!(null),
            json!("maip"),
            json!("cnn-lstm")
        ]
    );
}

/// `maip train` on the small data set, its model in `dir/<name>` and its checkpoint and run
/// log in `dir/<name>.ckpt`, a log line per batch.
fn train_command(dir: &Path, name: &str, extra: &[&str]) -> std::process::Command {
    let (root, scenario) = dataset();
    let mut cmd = common::maip();
    cmd.args([
        "train",
        "--preset",
        "smoke",
        "--epochs",
        "2",
        "--log-every",
        "1",
    ])
    .args(["--data", &root.display().to_string()])
    .args(["--scenario", &scenario.dir.display().to_string()])
    .args(["--out", &dir.join(name).display().to_string()])
    .args([
        "--checkpoint-dir",
        &dir.join(format!("{name}.ckpt")).display().to_string(),
    ])
    .args(extra);
    cmd
}

/// Every parameter's values of the model in `dir`, in the network's order: what a resumed run
/// must repeat bit for bit. (Not `weights.bpk`'s bytes: the file also holds each parameter's
/// id, drawn afresh by every process.)
fn weights(dir: &Path) -> Vec<Vec<f32>> {
    use burn::module::{Module, ModuleVisitor, Param};
    struct Collect(Vec<Vec<f32>>);
    impl ModuleVisitor for Collect {
        fn visit_float<const D: usize>(&mut self, p: &Param<burn::tensor::Tensor<D>>) {
            self.0
                .push(p.val().into_data().try_to_vec::<f32>().unwrap());
        }
    }
    let mut c = Collect(Vec::new());
    Artifact::load(dir, &Device::flex())
        .unwrap()
        .model
        .visit(&mut c);
    c.0
}

/// The run log's lines without their clocks: what must repeat exactly.
fn logged_losses(checkpoint: &Path) -> Vec<maip::model::runlog::Entry> {
    use maip::model::runlog::{Entry, RunLog};
    let mut lines = RunLog::read(&checkpoint.join("training.jsonl")).unwrap();
    for e in &mut lines {
        match e {
            Entry::Train {
                windows_per_s,
                elapsed_s,
                ..
            } => (*windows_per_s, *elapsed_s) = (0.0, 0.0),
            Entry::Validation { elapsed_s, .. } => *elapsed_s = 0.0,
        }
    }
    lines
}

/// Starts `cmd`, waits until its run log has `steps` training lines, stops it there with
/// `signal` (the process frozen while the signal is sent, so that it cannot run on far), and
/// returns its exit status and stderr.
fn interrupt(
    mut cmd: std::process::Command,
    checkpoint: &Path,
    steps: usize,
    signal: rustix::process::Signal,
) -> (std::process::ExitStatus, String) {
    use rustix::process::{Pid, Signal, kill_process};
    let child = cmd.stderr(std::process::Stdio::piped()).spawn().unwrap();
    let pid = Pid::from_child(&child);
    let log = checkpoint.join("training.jsonl");
    let started = std::time::Instant::now();
    loop {
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        if text.matches(r#""kind":"train""#).count() >= steps {
            break;
        }
        assert!(
            started.elapsed() < std::time::Duration::from_secs(300),
            "no {steps} training lines in {}",
            log.display()
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    kill_process(pid, Signal::STOP).unwrap();
    kill_process(pid, signal).unwrap();
    kill_process(pid, Signal::CONT).unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A run stopped by SIGTERM in the middle of an epoch checkpoints after its batch and says
/// so; `--resume` then trains the same weights, and logs the same losses, as a run straight
/// through. So does a run killed outright (SIGKILL) after a periodic checkpoint.
#[test]
fn a_run_stopped_by_sigterm_or_killed_resumes_to_the_same_weights() {
    use rustix::process::Signal;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    common::succeeds(&mut train_command(d, "straight", &[]));
    let straight = weights(&d.join("straight"));
    let straight_log = logged_losses(&d.join("straight.ckpt"));
    // Two epochs of 10 batches (the small data set has under 384 windows; batches of 32).
    let steps = straight_log
        .iter()
        .filter(|e| matches!(e, maip::model::runlog::Entry::Train { .. }))
        .count();
    assert_eq!(steps, 20);

    let ckpt = d.join("term.ckpt");
    let (status, stderr) = interrupt(train_command(d, "term", &[]), &ckpt, 3, Signal::TERM);
    assert!(!status.success(), "{stderr}");
    assert!(stderr.contains("stopped as asked after batch"), "{stderr}");
    assert!(stderr.contains("--resume"), "{stderr}");
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(ckpt.join("state.json")).unwrap()).unwrap();
    let at = state["step"].as_u64().unwrap();
    assert!((3..steps as u64).contains(&at), "stopped at step {at}");
    assert_ne!(state["batch"], 0, "stopped at an epoch's end: {state}");
    common::succeeds(&mut train_command(d, "term", &["--resume"]));
    assert!(
        weights(&d.join("term")) == straight,
        "the resumed run's weights differ from the straight run's"
    );
    assert_eq!(logged_losses(&ckpt), straight_log);

    // A checkpoint after every batch (every 0.6 ms), killed with no warning: it resumes from
    // the last one.
    let ckpt = d.join("kill.ckpt");
    let every = ["--checkpoint-minutes", "0.00001"];
    let (status, _) = interrupt(train_command(d, "kill", &every), &ckpt, 5, Signal::KILL);
    assert!(!status.success());
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(ckpt.join("state.json")).unwrap()).unwrap();
    assert_ne!(
        state["step"], 0,
        "no periodic checkpoint before the kill: {state}"
    );
    common::succeeds(&mut train_command(
        d,
        "kill",
        &["--resume", every[0], every[1]],
    ));
    assert!(
        weights(&d.join("kill")) == straight,
        "the run resumed after a kill differs from the straight run"
    );
    assert_eq!(logged_losses(&ckpt), straight_log);
}

/// Training runs on wgpu too (autodiff over burn-wgpu; on CI Mesa's software Vulkan): from the
/// same weights (fine-tuning one flex-trained artifact on both), a small epoch's losses on wgpu
/// are flex's up to float rounding, batch by batch. (Fresh weights would differ: each backend
/// draws them from its own generator.)
#[cfg(feature = "wgpu")]
#[test]
fn a_small_epoch_trains_on_wgpu_as_on_the_cpu() {
    use maip::model::runlog::{Entry, RunLog};
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let config = smoke(ModelKind::Maip)
        .with_max_epochs(1)
        .with_train_limit(Some(96))
        .with_val_limit(Some(32));
    train(&job(
        config.clone(),
        &d.join("init"),
        &d.join("init.ckpt"),
        false,
    ))
    .unwrap();
    let tune = config.with_init(Some(d.join("init").display().to_string()));
    let run = |backend: Backend| {
        let (out, ckpt) = (
            d.join(backend.name()),
            d.join(format!("{}.ckpt", backend.name())),
        );
        let mut j = job(tune.clone(), &out, &ckpt, false);
        (j.backend, j.log_every) = (backend, 1);
        // An epoch that does not beat the starting weights writes no model: the losses are
        // what is compared, so either ending will do.
        let summary = match train(&j) {
            Ok(s) => Some(s),
            Err(e) if e.to_string().contains("no epoch improved") => None,
            Err(e) => panic!("{}: {e}", backend.name()),
        };
        let losses: Vec<f64> = RunLog::read(&ckpt.join("training.jsonl"))
            .unwrap()
            .iter()
            .map(|e| match e {
                Entry::Train { loss, .. } => *loss,
                Entry::Validation { val_loss, .. } => *val_loss,
            })
            .collect();
        (summary, losses)
    };
    let (gpu, on_gpu) = run(Backend::Wgpu);
    let (cpu, on_cpu) = run(Backend::Flex);
    if let Some(s) = &gpu {
        assert_eq!(s.backend, "wgpu (autodiff)");
        let a = Artifact::load(&d.join("wgpu"), &ndarray()).unwrap();
        assert!(predict(&a, &ndarray()).speed.iter().all(|v| v.is_finite()));
    }
    assert_eq!(gpu.is_some(), cpu.is_some());
    // Three batches and the validation: the first batch's loss is the starting weights'.
    assert_eq!(
        (on_gpu.len(), on_cpu.len()),
        (4, 4),
        "{on_gpu:?} {on_cpu:?}"
    );
    for (i, (g, c)) in on_gpu.iter().zip(&on_cpu).enumerate() {
        let bound = if i == 0 { 1e-5 } else { 1e-3 };
        assert!(
            (g - c).abs() <= bound * c.abs(),
            "line {i} of the run log: wgpu {g}, flex {c} ({on_gpu:?}, {on_cpu:?})"
        );
    }
}
