//! The maps a server serves: each scenario's network rasterised once at start-up, on the grid
//! the model was trained on, and the maps registered while it runs ([`register`], kept in the
//! [`store`]). Requests take an `Arc` of their map's entry: a map replaced or deleted while a
//! request is in flight stays alive for it.

pub mod examples;
pub mod geometry;
pub mod register;
pub mod store;

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Arc, RwLock};
use std::time::SystemTime;

use maip_api::v1 as pb;

use super::error::{ServeError, quote};
use crate::map::Layout;
use crate::model::{ArtifactMeta, MapInfo};
use crate::scenario::Scenario;

/// Where a served map came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// A scenario directory the server was started with: read-only.
    Shipped,
    /// Registered through the admin API, at this time.
    Registered(SystemTime),
}

/// One served map.
#[derive(Debug)]
pub struct MapEntry {
    pub id: String,
    pub layout: Layout,
    /// The signal group ids a frame may give colours for.
    pub signal_groups: Vec<String>,
    /// Whether the model was trained on this map.
    pub trained: bool,
    /// The X1 fingerprint ([`MapInfo::x1_fnv1a`]): the static features depend on X1 alone, so
    /// the worker's cache is keyed by it.
    pub version: String,
    pub source: Source,
}

impl MapEntry {
    /// `layout` as map `id`: trained if the model was trained on a map of this id that
    /// rasterised to the same X1.
    pub fn new(
        id: &str,
        layout: Layout,
        signal_groups: Vec<String>,
        meta: &ArtifactMeta,
        source: Source,
    ) -> Self {
        let info = MapInfo::of(id, &layout);
        let trained = meta.maps.contains(&info);
        if layout.left_hand() {
            tracing::info!(map = %id, "vehicles drive on the left here: the model, trained on \
                right-hand traffic, reads the map and its scenes mirrored");
        }
        Self {
            id: id.to_owned(),
            signal_groups,
            trained,
            version: info.x1_fnv1a,
            source,
            layout,
        }
    }

    /// Whether a vehicle centred at (x, y) is inside the raster square.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let g = &self.layout.grid;
        let size = g.resolution * g.cells as f64;
        (g.x0..g.x0 + size).contains(&x) && (g.y0..g.y0 + size).contains(&y)
    }

    pub fn info(&self) -> pb::MapInfo {
        let g = &self.layout.grid;
        let (source, registered_at) = match self.source {
            Source::Shipped => (pb::MapSource::Shipped, None),
            Source::Registered(at) => (
                pb::MapSource::Registered,
                Some(humantime::format_rfc3339_millis(at).to_string()),
            ),
        };
        pb::MapInfo {
            id: self.id.clone(),
            resolution_m: g.resolution,
            cells: g.cells as u32,
            signal_groups: self.signal_groups.clone(),
            trained: self.trained,
            version: self.version.clone(),
            source: source.into(),
            registered_at,
            origin_x: g.x0,
            origin_y: g.y0,
            left_hand_traffic: self.layout.left_hand(),
        }
    }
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

/// The maps by id. Reads take a read lock for a map lookup only; the admin path swaps entries.
#[derive(Debug, Default)]
pub struct MapRegistry {
    maps: RwLock<BTreeMap<String, Arc<MapEntry>>>,
    /// The shipped maps' example scenes ([`examples`]), by id.
    examples: BTreeMap<String, Arc<pb::Example>>,
}

impl MapRegistry {
    /// Loads every scenario directory on the model's grid. A map the model was trained on must
    /// rasterise exactly as it did then (its X1 fingerprint); another map of the same grid is
    /// served as an unseen geometry, as the held-out maps are (one log line names them all: a
    /// clean start of the shipped service, whose 5 validation and test maps are unseen by
    /// design, logs no warning).
    pub fn load(dirs: &[impl AsRef<Path>], meta: &ArtifactMeta) -> Result<Self, MapLoadError> {
        let mut maps = BTreeMap::new();
        let mut examples = BTreeMap::new();
        let mut unseen = Vec::new();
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
                    unseen.push(scenario.id.clone());
                }
            }
            let groups = groups.ids().map(str::to_owned).collect();
            let entry = MapEntry::new(&scenario.id, layout, groups, meta, Source::Shipped);
            for mut example in examples::load(dir, &scenario.id).map_err(|e| err(Box::new(e)))? {
                let info = example.info.as_mut().expect("examples carry their info");
                info.trained_map = entry.trained;
                examples.insert(info.id.clone(), Arc::new(example));
            }
            if maps.insert(scenario.id.clone(), Arc::new(entry)).is_some() {
                return Err(MapLoadError::Duplicate(scenario.id));
            }
        }
        if maps.is_empty() {
            return Err(MapLoadError::Empty);
        }
        if !unseen.is_empty() {
            tracing::info!(
                maps = ?unseen,
                "maps the model was not trained on, served as unseen geometries (ListMaps: trained false)"
            );
        }
        Ok(Self {
            maps: RwLock::new(maps),
            examples,
        })
    }

    /// The examples of the served maps, in id order.
    pub fn examples(&self) -> pb::ListExamplesResponse {
        let maps = self.read();
        pb::ListExamplesResponse {
            examples: self
                .examples
                .values()
                .filter_map(|e| e.info.clone())
                .filter(|i| maps.contains_key(&i.map_id))
                .collect(),
        }
    }

    /// The example `id`, or NOT_FOUND naming the examples there are.
    pub fn example(&self, id: &str) -> Result<Arc<pb::Example>, ServeError> {
        self.examples.get(id).cloned().ok_or_else(|| {
            let ids: Vec<&str> = self.examples.keys().map(String::as_str).collect();
            let ids = if ids.is_empty() {
                "none".to_owned()
            } else {
                ids.join(", ")
            };
            ServeError::NotFound(format!(
                "example {} is not served here; examples: {ids}",
                quote(id)
            ))
        })
    }

    fn read(&self) -> std::sync::RwLockReadGuard<'_, BTreeMap<String, Arc<MapEntry>>> {
        // A writer only swaps Arcs and cannot leave the map half-changed: a poisoned lock's
        // data is whole.
        self.maps.read().unwrap_or_else(|e| e.into_inner())
    }

    fn write(&self) -> std::sync::RwLockWriteGuard<'_, BTreeMap<String, Arc<MapEntry>>> {
        self.maps.write().unwrap_or_else(|e| e.into_inner())
    }

    pub fn get(&self, id: &str) -> Result<Arc<MapEntry>, ServeError> {
        let maps = self.read();
        maps.get(id).cloned().ok_or_else(|| {
            let mut ids: Vec<&str> = maps.keys().map(String::as_str).collect();
            // A server with many registered maps names a few.
            let more = ids.len().saturating_sub(16);
            ids.truncate(16);
            let more = if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            };
            ServeError::NotFound(format!(
                "map {} is not served here; maps: {}{more}",
                quote(id),
                ids.join(", ")
            ))
        })
    }

    pub fn ids(&self) -> Vec<String> {
        self.read().keys().cloned().collect()
    }

    /// Every entry, in id order.
    pub fn entries(&self) -> Vec<Arc<MapEntry>> {
        self.read().values().cloned().collect()
    }

    pub fn infos(&self) -> Vec<pb::MapInfo> {
        self.read().values().map(|m| m.info()).collect()
    }

    /// Serves `entry` under its id; the entry it replaces, if any.
    pub fn insert(&self, entry: Arc<MapEntry>) -> Option<Arc<MapEntry>> {
        self.write().insert(entry.id.clone(), entry)
    }

    pub fn remove(&self, id: &str) -> Option<Arc<MapEntry>> {
        self.write().remove(id)
    }
}
