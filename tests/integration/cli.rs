//! The `maip` binary as a newcomer meets it.

use std::process::Command;

fn maip() -> Command {
    Command::new(env!("CARGO_BIN_EXE_maip"))
}

#[test]
fn without_sumo_it_says_how_to_install_it() {
    let out = maip()
        .args(["simulate", "--duration", "10"])
        .env_remove("SUMO_HOME")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("SUMO_HOME is not set"), "{err}");
    assert!(err.contains("scripts/install-sumo.sh"), "{err}");
}

#[test]
fn serve_refuses_a_missing_model_and_bad_settings_by_name() {
    let out = maip()
        .args([
            "serve",
            "--model",
            "/nonexistent/model",
            "--http-port",
            "0",
            "--grpc-port",
            "0",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("loading the model /nonexistent/model"),
        "{err}"
    );
    let out = maip()
        .args(["serve", "--default-samples", "200"])
        .env("MAIP_HTTP_PORT", "0")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--default-samples 200 is over --max-samples 100"),
        "{err}"
    );
}

#[test]
fn unknown_presets_are_named() {
    let out = maip()
        .args(["simulate", "--preset", "rush-hour", "--sumo-home"])
        .arg(std::env::var("SUMO_HOME").unwrap_or_default())
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("rush-hour") && err.contains("dense"), "{err}");
}

#[test]
fn train_names_the_models_and_presets_it_knows() {
    let out = maip()
        .args(["train", "--model", "transformer"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("maip, cnn-lstm, cnn-cvae, maip-recursive"),
        "{err}"
    );
    let out = maip()
        .args(["train", "--preset", "huge", "--data", "/nonexistent"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("unknown preset \"huge\"; one of full, table, smoke"),
        "{err}"
    );
}

#[test]
fn the_shipped_model_loads_and_matches_the_shipped_map() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    #[allow(deprecated)] // NdArray is the service's CPU backend
    let device = burn::tensor::Device::ndarray();
    let a = maip::model::Artifact::load(&root.join("models/maip"), &device).unwrap();
    assert_eq!(a.meta.name, "maip");
    let s = maip::scenario::Scenario::load(&root.join("scenarios/intersection")).unwrap();
    let (_, _, layout) = maip::map::load(&s, a.meta.model.resolution_m).unwrap();
    a.map(&s.id)
        .expect("trained on the shipped map")
        .check(&layout)
        .unwrap();
    let t = a.meta.training.as_ref().expect("a training summary");
    assert_eq!(t.preset, "full");
    assert!(t.best_epoch >= 1 && t.history.len() == t.epochs_run);
}
