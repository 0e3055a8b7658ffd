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
fn serve_says_what_exists_today() {
    let out = maip().arg("serve").output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("not built yet") && err.contains("maip dataset build"),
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
