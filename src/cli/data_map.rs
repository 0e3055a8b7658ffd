//! Which map a one-map data set was recorded at, for the commands that read one (`train`,
//! `eval`, `dataset stats`): its rasters, lanes and signal groups must be that map's, and
//! episodes scored or trained on another map's layout give figures for nothing.

use std::path::{Path, PathBuf};

use anyhow::Context;
use maip::dataset::Manifest;
use maip::scenario::Scenario;

/// The scenario of the one-map data set at `data`: `flag` where given — refused when it is
/// another map than the data set's — else the directory its manifest records (where it still
/// is), else `scenarios/<the map's id>`.
pub fn scenario_of(data: &Path, flag: Option<&Path>) -> anyhow::Result<Scenario> {
    let manifest = Manifest::read(data)?;
    let dir = match flag {
        Some(dir) => dir.to_owned(),
        None => manifest
            .scenario_dir
            .as_deref()
            .map(PathBuf::from)
            .filter(|dir| dir.join("scenario.toml").is_file())
            .unwrap_or_else(|| Path::new("scenarios").join(&manifest.scenario)),
    };
    let scenario = Scenario::load(&dir).with_context(|| {
        format!(
            "the map of data set {} (recorded at {:?}): pass its scenario directory with \
             --scenario",
            data.display(),
            manifest.scenario
        )
    })?;
    anyhow::ensure!(
        scenario.id == manifest.scenario,
        "data set {} was recorded at map {:?}, and --scenario {} is map {:?}",
        data.display(),
        manifest.scenario,
        dir.display(),
        scenario.id
    );
    Ok(scenario)
}
