//! `maip render` on a recorded episode writes its pictures (the allocentric inputs, the scene,
//! and the egocentric windows).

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
    for name in [
        "x1.png",
        "x2.png",
        "x2_masked.png",
        "x3.png",
        "scene.png",
        "ego-x1.png",
        "ego-x2_masked.png",
        "ego-x3.png",
    ] {
        let bytes = std::fs::read(out.join(name)).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{name}");
        assert!(bytes.len() > 1000, "{name} is {} bytes", bytes.len());
    }
}

/// Without `--scenario`, an episode is drawn on the map it was recorded at (here the held-out
/// junction 5 km from its net's origin: drawn on the default map its vehicles fell off the
/// grid and X2 came out black); a `--scenario` of another map is refused.
#[test]
fn render_draws_an_episode_on_its_own_map() {
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join("ep");
    let scenario = common::family()
        .into_iter()
        .find(|s| s.id == "far-origin")
        .unwrap();
    let settings = RecordSettings {
        seed: 9001,
        duration_s: 30.0,
        scale: 1.0,
    };
    let episode = record(&common::sumo(), &scenario, &settings).unwrap();
    let frame = (9..episode.frames.len())
        .max_by_key(|&t| episode.frames[t].vehicles.len())
        .unwrap();
    assert!(!episode.frames[frame].vehicles.is_empty());
    format::write_episode(&base, &episode).unwrap();
    let render = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_maip"))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .arg("render")
            .arg("--episode")
            .arg(&base)
            .args(["--frame", &frame.to_string(), "--out"])
            .arg(dir.path().join("pictures"))
            .args(extra)
            .output()
            .unwrap()
    };
    let out = render(&[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let x2 = tiny_skia::Pixmap::load_png(dir.path().join("pictures/x2.png")).unwrap();
    let lit = x2.pixels().iter().filter(|p| p.red() > 0).count();
    assert!(lit > 20, "{lit} lit pixels in X2");

    let out = render(&["--scenario", "scenarios/intersection"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("recorded at map \"far-origin\""), "{err}");
}
