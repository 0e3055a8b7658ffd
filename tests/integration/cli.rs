//! The `maip` binary as a newcomer meets it.

use crate::common::maip;

/// A user's mistake is an error message, not a crash: no backtrace even under
/// `RUST_BACKTRACE=1`.
#[test]
fn without_sumo_it_says_how_to_install_it() {
    let out = maip()
        .args(["simulate", "--duration", "10"])
        .env_remove("SUMO_HOME")
        .env("RUST_BACKTRACE", "1")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("SUMO_HOME is not set"), "{err}");
    assert!(err.contains("scripts/install-sumo.sh"), "{err}");
    assert!(err.starts_with("Error: "), "{err}");
    assert!(
        !err.contains("backtrace") && !err.contains("main.rs"),
        "{err}"
    );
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

#[cfg(feature = "train")]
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

/// A build without the `train` feature (what `cargo run --release -- serve` compiles) says how
/// to get one that trains. (The README's test command builds with it, so this runs in a plain
/// `cargo test`.)
#[cfg(not(feature = "train"))]
#[test]
fn train_without_the_feature_says_how_to_build_it() {
    let out = maip()
        .args(["train", "--model", "maip", "--epochs", "1"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cargo run --release --features train -- train"),
        "{err}"
    );
}

/// What `maip serve` loads by default: the family model, 3 s ahead, trained on exactly the
/// varied family's training maps (never a validation or test map; `scenarios/varied.toml`:
/// the named ones and the drawn ones), each shipped one rasterising as it did then.
#[test]
fn the_default_model_looks_3_s_ahead_and_was_trained_on_the_training_maps_only() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let defaults = maip::serve::Settings::defaults();
    assert_eq!(defaults.model, std::path::Path::new("models/maip-family"));
    #[allow(deprecated)] // NdArray is the service's CPU backend
    let device = burn::tensor::Device::ndarray();
    let a = maip::model::Artifact::load(&root.join(&defaults.model), &device).unwrap();
    assert_eq!(a.meta.model.horizon, 15);
    assert!((a.meta.dt - 0.2).abs() < 1e-9);
    let family =
        maip::dataset::family::FamilySpec::load(&root.join("scenarios/varied.toml")).unwrap();
    let mut trained: Vec<&str> = a.meta.maps.iter().map(|m| m.id.as_str()).collect();
    trained.sort();
    let maps = family.maps();
    let mut want: Vec<&str> = maps
        .iter()
        .filter(|(g, _)| *g == maip::dataset::MapGroup::Train)
        .map(|(_, id)| id.as_str())
        .collect();
    want.sort();
    assert_eq!(trained, want);
    for id in &family.train {
        let s = maip::scenario::Scenario::load(&root.join("scenarios").join(id)).unwrap();
        let (_, _, layout) = maip::map::load(&s, a.meta.model.resolution_m).unwrap();
        a.map(id).unwrap().check(&layout).unwrap();
    }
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
