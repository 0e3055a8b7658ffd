//! A family of intersections for one model: which maps train it, which select it and which
//! are held out to test it (`scenarios/family.toml`), and the data set built from them, one
//! single-map data set per map under its id with `family.json` at the root.
//!
//! What each map's seeds are used for:
//! - training maps: their **train** seeds train the model; their **test** seeds measure it on
//!   the maps it was trained on (new traffic, known geometry);
//! - validation maps: their **validation** seeds give the validation loss that picks the
//!   epoch (model selection); they are never trained on;
//! - test maps: their **test** seeds alone, the held-out geometries; never used to train, tune
//!   or pick a model.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::build::{BuildError, Manifest, build_splits, write_json};
use crate::scenario::{Scenario, Split};
use crate::scene::Episode;
use crate::sim::Sumo;

#[derive(Debug, thiserror::Error)]
pub enum FamilyError {
    #[error("family file {path}: {detail}")]
    Spec { path: String, detail: String },
    #[error("map {map}: {source}")]
    Scenario {
        map: String,
        source: Box<crate::scenario::ScenarioError>,
    },
    #[error("generated map {map}: {detail}")]
    Generate { map: String, detail: String },
    #[error(transparent)]
    Build(#[from] BuildError),
}

/// What a map is for in a family.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize, clap::ValueEnum,
)]
#[serde(rename_all = "lowercase")]
pub enum MapGroup {
    Train,
    Validation,
    Test,
}

impl MapGroup {
    /// The splits of a map's seeds this group uses.
    pub fn splits(self) -> &'static [Split] {
        match self {
            MapGroup::Train => &[Split::Train, Split::Test],
            MapGroup::Validation => &[Split::Validation],
            MapGroup::Test => &[Split::Test],
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            MapGroup::Train => "train",
            MapGroup::Validation => "validation",
            MapGroup::Test => "test",
        }
    }
}

/// `scenarios/family.toml`: map ids (scenario directories beside the file) per group, and
/// maps drawn by `maip scenario generate` per group.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FamilySpec {
    pub train: Vec<String>,
    pub validation: Vec<String>,
    pub test: Vec<String>,
    #[serde(default)]
    pub generated: Option<Generated>,
}

/// Maps drawn by [`crate::scenario::generate`], named `gen-<seed>`: inclusive ranges of
/// generator seeds per group, written into the data set's `scenarios/` as it is built (a seed
/// always draws the same map, so the data set's manifest and the ranges say which is which).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Generated {
    pub train: [u64; 2],
    pub validation: [u64; 2],
    pub test: [u64; 2],
    /// Simulation seeds of each generated map's episodes, per split.
    pub train_seeds: Vec<u64>,
    pub validation_seeds: Vec<u64>,
    pub test_seeds: Vec<u64>,
    /// Recorded seconds per episode.
    pub episode_s: f64,
}

impl Generated {
    /// The id of the map generator seed `seed` draws.
    pub fn id(seed: u64) -> String {
        format!("gen-{seed}")
    }

    fn seeds(&self, group: MapGroup) -> std::ops::RangeInclusive<u64> {
        let [a, b] = match group {
            MapGroup::Train => self.train,
            MapGroup::Validation => self.validation,
            MapGroup::Test => self.test,
        };
        a..=b
    }

    /// `scenario.toml`'s seeds for a generated map.
    pub fn episode_seeds(&self) -> crate::scenario::Splits {
        crate::scenario::Splits {
            episode_s: self.episode_s,
            train: self.train_seeds.clone(),
            validation: self.validation_seeds.clone(),
            test: self.test_seeds.clone(),
        }
    }
}

impl FamilySpec {
    pub fn load(path: &Path) -> Result<Self, FamilyError> {
        let err = |detail: String| FamilyError::Spec {
            path: path.display().to_string(),
            detail,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
        let spec: Self = toml::from_str(&text).map_err(|e| err(e.to_string()))?;
        spec.check().map_err(err)?;
        Ok(spec)
    }

    fn check(&self) -> Result<(), String> {
        let mut seen = std::collections::BTreeMap::new();
        for (group, id) in self.maps() {
            if let Some(other) = seen.insert(id.clone(), group) {
                return Err(format!(
                    "map {id:?} is in both the {} and the {} group",
                    other.name(),
                    group.name()
                ));
            }
        }
        let maps = self.maps();
        if [MapGroup::Train, MapGroup::Validation, MapGroup::Test]
            .iter()
            .any(|g| !maps.iter().any(|(group, _)| group == g))
        {
            return Err("every group needs at least one map".into());
        }
        Ok(())
    }

    /// Every map with its group, train maps first: the named ones, then the generated ones.
    pub fn maps(&self) -> Vec<(MapGroup, String)> {
        let mut out = Vec::new();
        for (group, ids) in [
            (MapGroup::Train, &self.train),
            (MapGroup::Validation, &self.validation),
            (MapGroup::Test, &self.test),
        ] {
            out.extend(ids.iter().map(|id| (group, id.clone())));
            if let Some(g) = &self.generated {
                out.extend(g.seeds(group).map(|s| (group, Generated::id(s))));
            }
        }
        out
    }
}

/// `family.json` at a family data set's root.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FamilyManifest {
    /// What the groups are for (the rule above, for whoever reads the file).
    pub note: String,
    pub maps: Vec<FamilyMap>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FamilyMap {
    pub id: String,
    pub group: MapGroup,
    /// The scenario directory it was built from.
    pub scenario: String,
    /// Its single-map data set, relative to the root.
    pub dir: String,
    pub splits: Vec<Split>,
}

const NOTE: &str = "training maps: train seeds train the model, test seeds measure it on known \
    geometry; validation maps: validation seeds pick the epoch; test maps: held out, test seeds \
    only, never used to train, tune or pick a model";

impl FamilyManifest {
    pub const FILE: &str = "family.json";

    pub fn read(root: &Path) -> Result<Self, BuildError> {
        let path = root.join(Self::FILE);
        let err = |detail: String| BuildError::Manifest {
            path: path.display().to_string(),
            detail,
        };
        let text = std::fs::read_to_string(&path).map_err(|e| err(e.to_string()))?;
        serde_json::from_str(&text).map_err(|e| err(e.to_string()))
    }

    /// Whether `root` holds a family data set (else a single-map one).
    pub fn exists(root: &Path) -> bool {
        root.join(Self::FILE).exists()
    }

    pub fn in_group(&self, group: MapGroup) -> impl Iterator<Item = &FamilyMap> {
        self.maps.iter().filter(move |m| m.group == group)
    }

    /// The episodes of `split` of one map.
    pub fn load(
        &self,
        root: &Path,
        map: &FamilyMap,
        split: Split,
    ) -> Result<Vec<Episode>, BuildError> {
        let dir = root.join(&map.dir);
        Manifest::read(&dir)?.load_split(&dir, split)
    }
}

/// Builds every map of `spec` (scenario directories under `scenarios`) into `root/<id>/`, the
/// seeds its group uses, then `family.json`.
#[allow(clippy::too_many_arguments)]
pub fn build_family(
    sumo: &Sumo,
    spec: &FamilySpec,
    scenarios: &Path,
    preset: &str,
    root: &Path,
    jobs: usize,
    on_done: impl Fn(&str, Split, u64, &Episode) + Sync,
) -> Result<FamilyManifest, FamilyError> {
    let mut maps = Vec::new();
    for (group, id) in spec.maps() {
        let id = id.as_str();
        let dir = match (&spec.generated, id.strip_prefix("gen-")) {
            (Some(g), Some(seed)) if !scenarios.join(id).exists() => {
                generated(sumo, g, seed, &root.join("scenarios").join(id))?
            }
            _ => scenarios.join(id),
        };
        let err = |source| FamilyError::Scenario {
            map: id.to_owned(),
            source: Box::new(source),
        };
        let scenario = Scenario::load(&dir).map_err(err)?;
        let scale = scenario.preset_scale(preset).map_err(err)?;
        build_splits(
            sumo,
            &scenario,
            preset,
            scale,
            &root.join(id),
            jobs,
            group.splits(),
            |split, seed, e| on_done(id, split, seed, e),
        )?;
        maps.push(FamilyMap {
            id: id.to_owned(),
            group,
            scenario: dir.display().to_string(),
            dir: id.to_owned(),
            splits: group.splits().to_vec(),
        });
    }
    let manifest = FamilyManifest {
        note: NOTE.to_owned(),
        maps,
    };
    write_json(&root.join(FamilyManifest::FILE), &manifest)?;
    Ok(manifest)
}

/// The scenario directory `dir` of generated map seed `seed` (written there unless it is).
fn generated(
    sumo: &Sumo,
    spec: &Generated,
    seed: &str,
    dir: &Path,
) -> Result<std::path::PathBuf, FamilyError> {
    let err = |detail: String| FamilyError::Generate {
        map: Generated::id(seed.parse().unwrap_or_default()),
        detail,
    };
    let seed: u64 = seed
        .parse()
        .map_err(|_| err(format!("gen-{seed} does not name a generator seed")))?;
    if !dir.exists() {
        crate::scenario::generate::write(
            sumo,
            seed,
            dir,
            &Generated::id(seed),
            spec.episode_seeds(),
            &format!("maip dataset build (generator seed {seed})"),
        )
        .map_err(|e| err(e.to_string()))?;
    }
    Ok(dir.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_family_keeps_its_groups_apart() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/family.toml");
        let spec = FamilySpec::load(&path).unwrap();
        assert!(spec.train.len() >= 8, "{:?}", spec.train);
        assert!(spec.validation.len() >= 2 && spec.test.len() >= 2);
        for (_, id) in spec.maps() {
            let dir = path.parent().unwrap().join(&id);
            Scenario::load(&dir).unwrap_or_else(|e| panic!("{id}: {e}"));
        }
        // The varied family: the same named maps in the same groups, and every group with
        // drawn maps of its own.
        let varied =
            FamilySpec::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/varied.toml"))
                .unwrap();
        assert_eq!(
            (&varied.train, &varied.validation, &varied.test),
            (&spec.train, &spec.validation, &spec.test)
        );
        let maps = varied.maps();
        for g in [MapGroup::Train, MapGroup::Validation, MapGroup::Test] {
            let drawn = maps
                .iter()
                .filter(|(group, id)| *group == g && id.starts_with("gen-"))
                .count();
            assert!(drawn >= 8, "{} drawn {} maps", g.name(), drawn);
        }
        assert!(maps.iter().filter(|(g, _)| *g == MapGroup::Train).count() >= 60);
        let dir = tempfile::tempdir().unwrap();
        let bad = dir.path().join("family.toml");
        std::fs::write(
            &bad,
            "train = [\"a\", \"b\"]\nvalidation = [\"c\"]\ntest = [\"b\"]\n",
        )
        .unwrap();
        let e = FamilySpec::load(&bad).unwrap_err().to_string();
        assert!(
            e.contains("\"b\" is in both the train and the test group"),
            "{e}"
        );
    }
}
