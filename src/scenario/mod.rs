//! A scenario directory (`scenarios/<name>/`): SUMO's plain-XML sources, the net netconvert built
//! from them, and `scenario.toml` with what maip adds (area of interest, signal groups, density
//! presets, split seeds). [`init`] writes one around a net or an OpenStreetMap extract one
//! already has, with demand derived from the net's connections ([`demand`]).

pub mod demand;
pub mod generate;
pub mod init;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("cannot read scenario file {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("scenario file {path} is not valid: {source}")]
    Toml {
        path: String,
        source: toml::de::Error,
    },
    #[error("scenario {id}: {what}")]
    Invalid { id: String, what: String },
    #[error("unknown density preset {name:?}; this scenario has {known}")]
    UnknownPreset { name: String, known: String },
}

/// The seeds of one split.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    serde::Serialize,
    Deserialize,
    clap::ValueEnum,
)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    Train,
    Validation,
    Test,
}

impl Split {
    pub const ALL: [Split; 3] = [Split::Train, Split::Validation, Split::Test];

    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::Validation => "validation",
            Split::Test => "test",
        }
    }
}

/// `scenario.toml`'s `[splits]`: the seeds of each split and the recorded seconds per episode.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Splits {
    /// Recorded seconds per episode (after the warm-up).
    pub episode_s: f64,
    pub train: Vec<u64>,
    pub validation: Vec<u64>,
    pub test: Vec<u64>,
}

impl Default for Splits {
    /// What `maip scenario init` writes: one training and one validation episode, two test
    /// episodes of 1 000 s — enough to score a model at a junction of one's own.
    fn default() -> Self {
        Self {
            episode_s: 1000.0,
            train: vec![1],
            validation: vec![101],
            test: vec![9001, 9002],
        }
    }
}

impl Splits {
    pub fn seeds(&self, split: Split) -> &[u64] {
        match split {
            Split::Train => &self.train,
            Split::Validation => &self.validation,
            Split::Test => &self.test,
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    id: String,
    sumocfg: PathBuf,
    /// netconvert's configuration for the net's sources; absent where the net came as it is
    /// (`maip scenario init`).
    #[serde(default)]
    netccfg: Option<PathBuf>,
    net: PathBuf,
    junction: String,
    aoi_half_size_m: f64,
    warmup_s: f64,
    #[serde(default)]
    signal_groups: BTreeMap<String, Vec<String>>,
    density: BTreeMap<String, f64>,
    splits: Splits,
}

/// A loaded scenario with absolute paths.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub id: String,
    pub dir: PathBuf,
    pub sumocfg: PathBuf,
    /// netconvert's configuration that builds [`Scenario::net`] from plain-XML sources; `None`
    /// for a net imported as it is.
    pub netccfg: Option<PathBuf>,
    pub net: PathBuf,
    pub junction: String,
    pub aoi_half_size_m: f64,
    pub warmup_s: f64,
    /// Names for signal groups derived from the program (`map::signals`): group id →
    /// incoming edges or `edge:movement`. Groups not named here are named by their links.
    pub signal_groups: BTreeMap<String, Vec<String>>,
    pub density: BTreeMap<String, f64>,
    pub splits: Splits,
}

impl Scenario {
    /// This scenario's map as a server registers it at run time (`MapAdmin.RegisterMap`): its
    /// net as the file holds it, junction, area and group names, under `id` (else its own).
    pub fn registration(
        &self,
        id: Option<&str>,
    ) -> Result<maip_api::v1::RegisterMapRequest, ScenarioError> {
        let net = std::fs::read(&self.net).map_err(|source| ScenarioError::Io {
            path: self.net.display().to_string(),
            source,
        })?;
        Ok(maip_api::v1::RegisterMapRequest {
            map_id: id.unwrap_or(&self.id).to_owned(),
            net,
            junction: self.junction.clone(),
            area_half_size_m: self.aoi_half_size_m,
            signal_groups: self
                .signal_groups
                .iter()
                .map(|(id, links)| maip_api::v1::SignalGroupName {
                    id: id.clone(),
                    links: links.clone(),
                })
                .collect(),
        })
    }

    /// Reads `<dir>/scenario.toml`.
    pub fn load(dir: &Path) -> Result<Self, ScenarioError> {
        let path = dir.join("scenario.toml");
        let text = std::fs::read_to_string(&path).map_err(|source| ScenarioError::Io {
            path: path.display().to_string(),
            source,
        })?;
        let f: File = toml::from_str(&text).map_err(|source| ScenarioError::Toml {
            path: path.display().to_string(),
            source,
        })?;
        let dir = std::path::absolute(dir).map_err(|source| ScenarioError::Io {
            path: dir.display().to_string(),
            source,
        })?;
        let s = Self {
            sumocfg: dir.join(&f.sumocfg),
            netccfg: f.netccfg.map(|p| dir.join(p)),
            net: dir.join(&f.net),
            dir,
            id: f.id,
            junction: f.junction,
            aoi_half_size_m: f.aoi_half_size_m,
            warmup_s: f.warmup_s,
            signal_groups: f.signal_groups,
            density: f.density,
            splits: f.splits,
        };
        s.validate()?;
        Ok(s)
    }

    fn validate(&self) -> Result<(), ScenarioError> {
        let bad = |what: String| {
            Err(ScenarioError::Invalid {
                id: self.id.clone(),
                what,
            })
        };
        if !positive(self.aoi_half_size_m) {
            return bad(format!(
                "aoi_half_size_m must be > 0, got {}",
                self.aoi_half_size_m
            ));
        }
        if self.warmup_s.is_nan() || self.warmup_s < 0.0 || !positive(self.splits.episode_s) {
            return bad("warmup_s must be >= 0 and splits.episode_s > 0".into());
        }
        if self.density.values().any(|&d| !positive(d)) {
            return bad("every density scale must be > 0".into());
        }
        for name in self.signal_groups.keys() {
            if let Err(why) = crate::map::signals::check_group_name(name) {
                return bad(format!("signal group {name:?}: {why}"));
            }
        }
        let mut seen = BTreeMap::new();
        for split in Split::ALL {
            for &seed in self.splits.seeds(split) {
                if let Some(other) = seen.insert(seed, split) {
                    return bad(format!(
                        "seed {seed} is in both the {} and the {} split",
                        other.name(),
                        split.name()
                    ));
                }
            }
            if self.splits.seeds(split).is_empty() {
                return bad(format!("the {} split has no seeds", split.name()));
            }
        }
        Ok(())
    }

    /// The demand scale of a density preset.
    pub fn preset_scale(&self, name: &str) -> Result<f64, ScenarioError> {
        self.density
            .get(name)
            .copied()
            .ok_or_else(|| ScenarioError::UnknownPreset {
                name: name.to_owned(),
                known: self.density.keys().cloned().collect::<Vec<_>>().join(", "),
            })
    }
}

/// `x > 0`, false for NaN.
fn positive(x: f64) -> bool {
    x > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn repo_scenario() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection")
    }

    #[test]
    fn loads_the_shipped_intersection() {
        let s = Scenario::load(&repo_scenario()).unwrap();
        assert_eq!(s.id, "intersection");
        assert_eq!(s.junction, "C");
        assert!(
            s.net.is_absolute()
                && s.sumocfg.exists()
                && s.netccfg.as_ref().is_some_and(|p| p.exists())
        );
        assert_eq!(s.preset_scale("default").unwrap(), 1.0);
        assert!(s.preset_scale("dense").unwrap() > 1.0);
        assert!(matches!(
            s.preset_scale("rush-hour"),
            Err(ScenarioError::UnknownPreset { .. })
        ));
        // The paper trains on 37,265 frames at 5 Hz: the train split must hold at least that.
        let train_frames = s.splits.train.len() as f64 * s.splits.episode_s / crate::scene::DT;
        assert!(train_frames >= 37_265.0, "{train_frames}");
    }

    #[test]
    fn rejects_a_seed_in_two_splits() {
        let dir = tempfile::tempdir().unwrap();
        let text = std::fs::read_to_string(repo_scenario().join("scenario.toml"))
            .unwrap()
            .replace("test = [9001, 9002]", "test = [9001, 1]");
        std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
        let err = Scenario::load(dir.path()).unwrap_err().to_string();
        assert!(err.contains("seed 1 is in both"), "{err}");
    }

    /// A group name a registration would refuse is refused here too: a scenario loads at
    /// start-up exactly when it registers at run time.
    #[test]
    fn rejects_a_group_name_registration_would() {
        let dir = tempfile::tempdir().unwrap();
        let text = std::fs::read_to_string(repo_scenario().join("scenario.toml")).unwrap();
        for (name, ok) in [("\"N.s+S.s\"", true), ("\"north south\"", false)] {
            std::fs::write(
                dir.path().join("scenario.toml"),
                text.replace("\nns = ", &format!("\n{name} = ")),
            )
            .unwrap();
            let loaded = Scenario::load(dir.path());
            assert_eq!(loaded.is_ok(), ok, "{name}: {loaded:?}");
        }
        let err = Scenario::load(dir.path()).unwrap_err().to_string();
        assert!(
            err.contains("\"north south\"") && err.contains("' ' is not allowed"),
            "{err}"
        );
    }
}
