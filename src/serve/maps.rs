//! The maps a server serves: each scenario's network rasterised once at start-up, on the grid
//! the model was trained on.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use maip_api::v1 as pb;

use super::error::{ServeError, quote};
use crate::map::Layout;
use crate::model::{ArtifactMeta, MapInfo};
use crate::scenario::Scenario;

/// One served map.
#[derive(Debug)]
pub struct MapEntry {
    pub id: String,
    pub layout: Layout,
    /// The signal group ids a frame may give colours for.
    pub signal_groups: Vec<String>,
    /// Whether the model was trained on this map.
    pub trained: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum MapLoadError {
    #[error("scenario {dir}: {source}")]
    Scenario {
        dir: String,
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    #[error("map {0:?} is given twice")]
    Duplicate(String),
    #[error("no maps to serve")]
    Empty,
    #[error(transparent)]
    Artifact(#[from] crate::model::ArtifactError),
}

/// The scenario directories `dirs` name: each one itself when it holds a `scenario.toml`,
/// else every subdirectory that does (`scenarios/`: every shipped map), in name order.
fn scenario_dirs(dirs: &[impl AsRef<Path>]) -> Result<Vec<std::path::PathBuf>, MapLoadError> {
    let mut out = Vec::new();
    for dir in dirs {
        let dir = dir.as_ref();
        if dir.join("scenario.toml").exists() {
            out.push(dir.to_owned());
            continue;
        }
        let err = |e: std::io::Error| MapLoadError::Scenario {
            dir: dir.display().to_string(),
            source: Box::new(e),
        };
        let mut found: Vec<_> = std::fs::read_dir(dir)
            .map_err(err)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.join("scenario.toml").exists())
            .collect();
        if found.is_empty() {
            return Err(MapLoadError::Scenario {
                dir: dir.display().to_string(),
                source: "neither a scenario directory (scenario.toml) nor a directory of them"
                    .into(),
            });
        }
        found.sort();
        out.extend(found);
    }
    Ok(out)
}

/// The maps by id.
#[derive(Debug, Clone, Default)]
pub struct MapRegistry {
    maps: BTreeMap<String, Arc<MapEntry>>,
}

impl MapRegistry {
    /// Loads every scenario directory on the model's grid. A map the model was trained on must
    /// rasterise exactly as it did then (its X1 fingerprint); another map of the same grid is
    /// served with a warning, since the network has not seen it.
    pub fn load(dirs: &[impl AsRef<Path>], meta: &ArtifactMeta) -> Result<Self, MapLoadError> {
        let mut maps = BTreeMap::new();
        for dir in scenario_dirs(dirs)? {
            let dir = dir.as_path();
            let err = |e: Box<dyn std::error::Error + Send + Sync>| MapLoadError::Scenario {
                dir: dir.display().to_string(),
                source: e,
            };
            let scenario = Scenario::load(dir).map_err(|e| err(Box::new(e)))?;
            let (_, groups, layout) = crate::map::load(&scenario, meta.model.resolution_m)
                .map_err(|e| err(Box::new(e)))?;
            let trained = meta.maps.iter().find(|m| m.id == scenario.id);
            match trained {
                Some(trained) => trained.check(&layout)?,
                None => {
                    let info = MapInfo::of(&scenario.id, &layout);
                    if info.cells != meta.model.grid_cells {
                        return Err(err(format!(
                            "rasterises to {} cells a side; the model takes {}",
                            info.cells, meta.model.grid_cells
                        )
                        .into()));
                    }
                    tracing::warn!(map = %scenario.id, "the model was not trained on this map");
                }
            }
            let entry = MapEntry {
                id: scenario.id.clone(),
                signal_groups: groups.ids().map(str::to_owned).collect(),
                trained: trained.is_some(),
                layout,
            };
            if maps.insert(scenario.id.clone(), Arc::new(entry)).is_some() {
                return Err(MapLoadError::Duplicate(scenario.id));
            }
        }
        if maps.is_empty() {
            return Err(MapLoadError::Empty);
        }
        Ok(Self { maps })
    }

    pub fn get(&self, id: &str) -> Result<Arc<MapEntry>, ServeError> {
        self.maps.get(id).cloned().ok_or_else(|| {
            ServeError::NotFound(format!(
                "map {} is not served here; maps: {}",
                quote(id),
                self.ids().join(", ")
            ))
        })
    }

    pub fn ids(&self) -> Vec<String> {
        self.maps.keys().cloned().collect()
    }

    pub fn iter(&self) -> impl Iterator<Item = &Arc<MapEntry>> {
        self.maps.values()
    }

    pub fn infos(&self) -> Vec<pb::MapInfo> {
        self.maps
            .values()
            .map(|m| pb::MapInfo {
                id: m.id.clone(),
                resolution_m: m.layout.grid.resolution,
                cells: m.layout.grid.cells as u32,
                signal_groups: m.signal_groups.clone(),
                trained: m.trained,
            })
            .collect()
    }
}
