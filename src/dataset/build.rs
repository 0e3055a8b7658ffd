//! Building a data set: one SUMO episode per seed of every split, written to disk, with a
//! manifest.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use serde::{Deserialize, Serialize};

use super::format::{self, FormatError};
use crate::scenario::{Scenario, Split};
use crate::scene::Episode;
use crate::sim::{self, RecordSettings, SimError, Sumo};

#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    #[error("seed {seed}: {source}")]
    Sim { seed: u64, source: SimError },
    #[error(transparent)]
    Format(#[from] FormatError),
    #[error("data set manifest {path}: {detail}")]
    Manifest { path: String, detail: String },
}

/// `manifest.json` at a data set's root.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The id of the map it was recorded at.
    pub scenario: String,
    /// The scenario directory it was built from, as `dataset build` was given it (relative to
    /// where that ran): `maip train`, `eval` and `dataset stats` read the map from it unless
    /// `--scenario` names one. Absent in data sets written before it was recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scenario_dir: Option<String>,
    pub preset: String,
    pub scale: f64,
    pub episode_s: f64,
    pub sumo_version: String,
    pub episodes: Vec<EpisodeEntry>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeEntry {
    pub split: Split,
    pub seed: u64,
    /// Base path relative to the data set root (see [`format::paths`]).
    pub path: String,
}

impl Manifest {
    pub fn read(root: &Path) -> Result<Self, BuildError> {
        let path = root.join("manifest.json");
        let err = |detail: String| BuildError::Manifest {
            path: path.display().to_string(),
            detail,
        };
        let text = std::fs::read_to_string(&path).map_err(|e| err(e.to_string()))?;
        serde_json::from_str(&text).map_err(|e| err(e.to_string()))
    }

    /// Loads the episodes of one split, in seed order.
    pub fn load_split(&self, root: &Path, split: Split) -> Result<Vec<Episode>, BuildError> {
        self.episodes
            .iter()
            .filter(|e| e.split == split)
            .map(|e| Ok(format::read_episode(&root.join(&e.path))?))
            .collect()
    }
}

/// Simulates every seed of every split (`jobs` SUMO runs at a time) and writes the episodes
/// under `root`, then the manifest. Returns the manifest.
pub fn build(
    sumo: &Sumo,
    scenario: &Scenario,
    preset: &str,
    scale: f64,
    root: &Path,
    jobs: usize,
    on_done: impl Fn(Split, u64, &Episode) + Sync,
) -> Result<Manifest, BuildError> {
    build_splits(
        sumo,
        scenario,
        preset,
        scale,
        root,
        jobs,
        &Split::ALL,
        on_done,
    )
}

/// [`build`] for the seeds of `splits` only (a map of a family is used for some of them).
#[allow(clippy::too_many_arguments)]
pub fn build_splits(
    sumo: &Sumo,
    scenario: &Scenario,
    preset: &str,
    scale: f64,
    root: &Path,
    jobs: usize,
    splits: &[Split],
    on_done: impl Fn(Split, u64, &Episode) + Sync,
) -> Result<Manifest, BuildError> {
    let work: Vec<(Split, u64)> = splits
        .iter()
        .flat_map(|&s| scenario.splits.seeds(s).iter().map(move |&seed| (s, seed)))
        .collect();
    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<Result<EpisodeEntry, BuildError>>> = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1).min(work.len()) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&(split, seed)) = work.get(i) else {
                        break;
                    };
                    let result = record_one(sumo, scenario, split, seed, scale, root, &on_done);
                    let failed = result.is_err();
                    done.lock().unwrap_or_else(|p| p.into_inner()).push(result);
                    if failed {
                        // Let the other workers finish their runs, but start no new one.
                        next.store(work.len(), Ordering::Relaxed);
                    }
                }
            });
        }
    });
    let mut episodes = done
        .into_inner()
        .unwrap_or_else(|p| p.into_inner())
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    episodes.sort_by_key(|e| (e.split, e.seed));
    let manifest = Manifest {
        scenario: scenario.id.clone(),
        scenario_dir: Some(scenario.dir.display().to_string()),
        preset: preset.to_owned(),
        scale,
        episode_s: scenario.splits.episode_s,
        sumo_version: sumo.version().to_owned(),
        episodes,
    };
    write_json(&root.join("manifest.json"), &manifest)?;
    Ok(manifest)
}

/// Writes `value` as pretty JSON to `path` through a temporary file and a rename, so a reader
/// never sees half a manifest.
pub(crate) fn write_json(path: &Path, value: &impl Serialize) -> Result<(), BuildError> {
    let err = |e: String| BuildError::Manifest {
        path: path.display().to_string(),
        detail: e,
    };
    let text = serde_json::to_string_pretty(value).map_err(|e| err(e.to_string()))?;
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| err(e.to_string()))?;
    }
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, text + "\n").map_err(|e| err(e.to_string()))?;
    std::fs::rename(&tmp, path).map_err(|e| err(e.to_string()))
}

fn record_one(
    sumo: &Sumo,
    scenario: &Scenario,
    split: Split,
    seed: u64,
    scale: f64,
    root: &Path,
    on_done: &(impl Fn(Split, u64, &Episode) + Sync),
) -> Result<EpisodeEntry, BuildError> {
    let settings = RecordSettings {
        seed,
        duration_s: scenario.splits.episode_s,
        scale,
    };
    let episode = sim::record(sumo, scenario, &settings)
        .map_err(|source| BuildError::Sim { seed, source })?;
    let rel = PathBuf::from(split.name()).join(format!("seed-{seed:04}"));
    format::write_episode(&root.join(&rel), &episode)?;
    on_done(split, seed, &episode);
    Ok(EpisodeEntry {
        split,
        seed,
        path: rel.to_string_lossy().into_owned(),
    })
}
