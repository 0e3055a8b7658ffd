//! `maip render` on a recorded episode writes the five pictures.

use crate::common;

use std::process::Command;

use maip::dataset::format;
use maip::sim::{RecordSettings, record};

#[test]
fn render_writes_pngs_of_a_recorded_frame() {
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join("ep");
    let settings = RecordSettings {
        seed: 5,
        duration_s: 30.0,
        scale: 1.0,
    };
    format::write_episode(
        &base,
        &record(&common::sumo(), &common::scenario(), &settings).unwrap(),
    )
    .unwrap();
    let out = dir.path().join("pictures");
    let status = Command::new(env!("CARGO_BIN_EXE_maip"))
        .arg("render")
        .arg("--episode")
        .arg(&base)
        .args(["--frame", "100", "--scenario"])
        .arg(common::scenario_dir())
        .arg("--out")
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    for name in ["x1.png", "x2.png", "x2_masked.png", "x3.png", "scene.png"] {
        let bytes = std::fs::read(out.join(name)).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{name}");
        assert!(bytes.len() > 1000, "{name} is {} bytes", bytes.len());
    }
}
