//! Which map a data set or an episode was recorded at, for the commands that read one
//! (`train`, `eval`, `dataset stats`, `render`): its rasters, lanes and signal groups must be
//! that map's, and episodes scored, trained on or drawn with another map's layout give
//! figures and pictures of nothing.

use std::path::{Path, PathBuf};

use anyhow::Context;
use maip::dataset::Manifest;
use maip::scenario::Scenario;

/// The scenario of the one-map data set at `data`: `flag` where given — refused when it is
/// another map than the data set's — else the directory its manifest records (where it still
/// is), else `scenarios/<the map's id>`.
pub fn scenario_of(data: &Path, flag: Option<&Path>) -> anyhow::Result<Scenario> {
    scenario_in(&Manifest::read(data)?, data, flag)
}

/// [`scenario_of`] for a data set whose manifest the caller has read.
pub fn scenario_in(
    manifest: &Manifest,
    data: &Path,
    flag: Option<&Path>,
) -> anyhow::Result<Scenario> {
    resolve(
        &format!("data set {}", data.display()),
        &manifest.scenario,
        manifest.scenario_dir.as_deref(),
        flag,
    )
}

/// The scenario of the episode at `base` (its path without `.frames.ndjson.gz`), recorded at
/// map `recorded_at`: as [`scenario_of`], the directory coming from the data set the episode
/// lies in (`<root>/<split>/seed-N`) where it is in one.
pub fn scenario_of_episode(
    base: &Path,
    recorded_at: &str,
    flag: Option<&Path>,
) -> anyhow::Result<Scenario> {
    let recorded = base
        .parent()
        .and_then(Path::parent)
        .and_then(|root| Manifest::read(root).ok())
        .filter(|m| m.scenario == recorded_at)
        .and_then(|m| m.scenario_dir);
    resolve(
        &format!("episode {}", base.display()),
        recorded_at,
        recorded.as_deref(),
        flag,
    )
}

fn resolve(
    what: &str,
    recorded_at: &str,
    recorded_dir: Option<&str>,
    flag: Option<&Path>,
) -> anyhow::Result<Scenario> {
    let dir = match flag {
        Some(dir) => dir.to_owned(),
        None => recorded_dir
            .map(PathBuf::from)
            .filter(|dir| dir.join("scenario.toml").is_file())
            .unwrap_or_else(|| Path::new("scenarios").join(recorded_at)),
    };
    let scenario = Scenario::load(&dir).with_context(|| {
        format!(
            "the map of {what} (recorded at {recorded_at:?}): pass its scenario directory \
             with --scenario"
        )
    })?;
    anyhow::ensure!(
        scenario.id == recorded_at,
        "{what} was recorded at map {recorded_at:?}, and --scenario {} is map {:?}",
        dir.display(),
        scenario.id
    );
    Ok(scenario)
}
