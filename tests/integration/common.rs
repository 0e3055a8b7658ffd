//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use maip::scenario::Scenario;
use maip::sim::Sumo;

pub fn scenario_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection")
}

pub fn scenario() -> Scenario {
    Scenario::load(&scenario_dir()).expect("the shipped scenario loads")
}

/// Every scenario under `scenarios/` (the shipped intersection and the generated family), by id.
pub fn family() -> Vec<Scenario> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<Scenario> = std::fs::read_dir(root)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("scenario.toml").exists())
        .map(|e| Scenario::load(&e.path()).expect("every scenario loads"))
        .collect();
    v.sort_by(|a, b| a.id.cmp(&b.id));
    v
}

/// The SUMO the tests run. A missing SUMO fails the test: CI installs it with
/// scripts/install-sumo.sh, and the README's test command sets SUMO_HOME.
pub fn sumo() -> Sumo {
    match Sumo::locate(None) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

/// A copy of the shipped scenario in a temporary directory, with `edit` applied to its
/// scenario.toml (shorter episodes, fewer seeds).
pub fn scenario_copy(edit: impl Fn(String) -> String) -> (tempfile::TempDir, Scenario) {
    let dir = tempfile::tempdir().unwrap();
    for entry in std::fs::read_dir(scenario_dir()).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), dir.path().join(entry.file_name())).unwrap();
    }
    let toml = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&toml).unwrap();
    std::fs::write(&toml, edit(text)).unwrap();
    let s = Scenario::load(dir.path()).unwrap();
    (dir, s)
}
