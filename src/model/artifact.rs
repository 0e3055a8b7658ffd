//! The trained model as it ships: a directory with `model.json` (configuration, feature
//! statistics, the maps it was trained on, a training summary) and `weights.bpk` (burnpack).
//! Loading it needs nothing from the training code.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use burn::module::Module;
use burn::tensor::Device;
use serde::{Deserialize, Serialize};

use super::config::ModelConfig;
use super::network::Maip;
use super::sparse::SparseBranches;
use crate::features::{Normalizer, TargetScale};
use crate::map::Layout;

/// Bumped when `model.json` changes incompatibly.
pub const FORMAT_VERSION: u32 = 1;
const META: &str = "model.json";
const WEIGHTS: &str = "weights.bpk";

#[derive(Debug, thiserror::Error)]
pub enum ArtifactError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: {source}")]
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("{path}: format version {got}, this build reads {FORMAT_VERSION}")]
    Format { path: PathBuf, got: u32 },
    #[error("{path}: invalid model: {detail}")]
    Invalid { path: PathBuf, detail: String },
    #[error("{path}: weights: {detail}")]
    Weights { path: PathBuf, detail: String },
    #[error("map {id:?} does not match the one the model was trained on: {detail}")]
    MapMismatch { id: String, detail: String },
}

/// A map a model was trained on, with a fingerprint of its rasterised X1 so that a server can
/// check it rasterises the map the same way.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapInfo {
    pub id: String,
    pub resolution_m: f64,
    pub cells: usize,
    /// FNV-1a over X1's f32 cells (little endian), hex.
    pub x1_fnv1a: String,
}

impl MapInfo {
    pub fn of(id: &str, layout: &Layout) -> Self {
        Self {
            id: id.to_owned(),
            resolution_m: layout.grid.resolution,
            cells: layout.grid.cells,
            x1_fnv1a: format!("{:016x}", fnv1a(&layout.x1)),
        }
    }

    /// Whether `layout` rasterises to the X1 this model was trained on.
    pub fn check(&self, layout: &Layout) -> Result<(), ArtifactError> {
        let got = Self::of(&self.id, layout);
        if got != *self {
            return Err(ArtifactError::MapMismatch {
                id: self.id.clone(),
                detail: format!(
                    "trained on {} cells of {} m (X1 {}), given {} cells of {} m (X1 {})",
                    self.cells,
                    self.resolution_m,
                    self.x1_fnv1a,
                    got.cells,
                    got.resolution_m,
                    got.x1_fnv1a
                ),
            });
        }
        Ok(())
    }
}

fn fnv1a(cells: &[f32]) -> u64 {
    cells
        .iter()
        .flat_map(|c| c.to_le_bytes())
        .fold(0xcbf2_9ce4_8422_2325, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
        })
}

/// How the model was trained and how well (filled in by `maip train`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainingSummary {
    /// The command line that made this artifact.
    pub command: String,
    pub preset: String,
    pub seed: u64,
    pub dataset: String,
    pub train_windows: usize,
    pub validation_windows: usize,
    pub batch_size: usize,
    pub learning_rate: f64,
    pub epochs_run: usize,
    pub best_epoch: usize,
    /// Per epoch: mean training loss (eq. 5), validation loss and its two terms.
    pub history: Vec<EpochSummary>,
    pub wall_s: f64,
    pub samples_per_s: f64,
    pub backend: String,
    /// How CNN2 and CNN3 ran (`active-cell` or `dense`; absent in runs before the choice).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub convolutions: Option<String>,
    /// Where the training passes spent their time (absent in runs before it was measured).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stages: Option<StageTimes>,
    pub stopped: String,
    /// The artifact this run started from (`maip train --init`), when it did not start from
    /// random weights.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub init: Option<InitSummary>,
}

/// Where a run's training passes spent their time, in seconds summed over its batches (this
/// sitting's, for a resumed run). The batch thread's two stages run beside the other four.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct StageTimes {
    pub batches: usize,
    /// Batch thread: the windows' features and labels ([`crate::train::data::WindowSet::batch`]).
    pub features_s: f64,
    /// Batch thread: the active-cell plans of X̂2 and X3 ([`super::active::ActivePlan`]).
    pub plans_s: f64,
    /// Training thread: waiting for the next batch.
    pub waiting_s: f64,
    /// Training thread: the batch onto the device and forward through the loss.
    pub forward_s: f64,
    /// Training thread: autodiff's backward pass and the gradients gathered by parameter.
    pub backward_s: f64,
    /// Training thread: gradient clipping and Adam's step.
    pub optimizer_s: f64,
}

impl StageTimes {
    /// Milliseconds per batch of each stage, in the fields' order after `batches`.
    pub fn per_batch_ms(&self) -> [f64; 6] {
        let n = self.batches.max(1) as f64 / 1e3;
        [
            self.features_s / n,
            self.plans_s / n,
            self.waiting_s / n,
            self.forward_s / n,
            self.backward_s / n,
            self.optimizer_s / n,
        ]
    }
}

/// Where a fine-tuning run's weights came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitSummary {
    /// The artifact directory it was initialised from.
    pub from: String,
    /// Its version.
    pub version: String,
    /// Its validation loss under this run's loss, before the first step.
    pub val_loss: f64,
    /// How that artifact was trained (its own summary), so the whole training is on record.
    pub training: Option<Box<TrainingSummary>>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpochSummary {
    pub epoch: usize,
    pub train_loss: f64,
    pub val_loss: f64,
    pub val_recon: f64,
    pub val_kl: f64,
    pub wall_s: f64,
}

/// `model.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArtifactMeta {
    pub format: u32,
    /// e.g. "maip"
    pub name: String,
    /// Distinguishes trainings of the same model (date and data set, set by `maip train`).
    pub version: String,
    pub model: ModelConfig,
    pub normalizer: Normalizer,
    pub target_scale: TargetScale,
    /// Seconds between frames.
    pub dt: f64,
    pub maps: Vec<MapInfo>,
    pub training: Option<TrainingSummary>,
    /// The largest curvature (1/m) a decoded future may turn at: each frame's heading change
    /// is bounded by it times the distance the sample has driven
    /// ([`crate::infer::trajectory::bounded_turn`]). `None` (models written before it): no bound.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_curvature: Option<f32>,
    /// One target scale per output frame (`maip train --step-scales`), replacing
    /// `target_scale` frame by frame; `None` (models written before it): `target_scale` for
    /// every frame. Read them with [`Self::output_scales`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_scales: Option<Vec<TargetScale>>,
}

impl ArtifactMeta {
    /// The scale of each frame the network outputs per pass (S of them).
    pub fn output_scales(&self) -> Vec<TargetScale> {
        match &self.step_scales {
            Some(s) => s.clone(),
            None => vec![self.target_scale; self.model.net_steps()],
        }
    }
}

/// A loaded model: its metadata and weights on a device.
#[derive(Debug, Clone)]
pub struct Artifact {
    pub meta: ArtifactMeta,
    pub model: Maip,
    /// CNN2's and CNN3's convolutions on the host, built on first use by
    /// [`Artifact::sparse_branches`]; shared with the threads that prepare batches.
    sparse: std::sync::OnceLock<Option<Arc<SparseBranches>>>,
}

impl Artifact {
    /// Writes `dir/model.json` and `dir/weights.bpk` (creating `dir`).
    pub fn save(meta: &ArtifactMeta, model: Maip, dir: &Path) -> Result<(), ArtifactError> {
        std::fs::create_dir_all(dir).map_err(|source| ArtifactError::Io {
            path: dir.to_owned(),
            source,
        })?;
        let path = dir.join(META);
        let text = serde_json::to_string_pretty(meta).map_err(|source| ArtifactError::Json {
            path: path.clone(),
            source,
        })?;
        std::fs::write(&path, text + "\n").map_err(|source| ArtifactError::Io { path, source })?;
        let path = dir.join(WEIGHTS);
        model.save_file(&path).map_err(|e| ArtifactError::Weights {
            path,
            detail: e.to_string(),
        })
    }

    pub fn read_meta(dir: &Path) -> Result<ArtifactMeta, ArtifactError> {
        let path = dir.join(META);
        let text = std::fs::read_to_string(&path).map_err(|source| ArtifactError::Io {
            path: path.clone(),
            source,
        })?;
        let meta: ArtifactMeta =
            serde_json::from_str(&text).map_err(|source| ArtifactError::Json {
                path: path.clone(),
                source,
            })?;
        if meta.format != FORMAT_VERSION {
            return Err(ArtifactError::Format {
                path,
                got: meta.format,
            });
        }
        let invalid = |detail: String| ArtifactError::Invalid {
            path: path.clone(),
            detail,
        };
        meta.model.check().map_err(invalid)?;
        meta.normalizer
            .check()
            .map_err(|e| invalid(e.to_string()))?;
        meta.target_scale
            .check()
            .map_err(|e| invalid(e.to_string()))?;
        if let Some(steps) = &meta.step_scales {
            if steps.len() != meta.model.net_steps() {
                return Err(invalid(format!(
                    "{} step scales for a network of {} output frames",
                    steps.len(),
                    meta.model.net_steps()
                )));
            }
            for s in steps {
                s.check().map_err(|e| invalid(e.to_string()))?;
            }
        }
        if let Some(k) = meta.max_curvature.filter(|k| !(k.is_finite() && *k > 0.0)) {
            return Err(invalid(format!("max_curvature must be positive, got {k}")));
        }
        Ok(meta)
    }

    /// Loads `dir` onto `device` (any backend: the weights are backend-independent).
    pub fn load(dir: &Path, device: &Device) -> Result<Self, ArtifactError> {
        let meta = Self::read_meta(dir)?;
        let path = dir.join(WEIGHTS);
        let model =
            meta.model
                .init(device)
                .try_load_file(&path)
                .map_err(|e| ArtifactError::Weights {
                    path,
                    detail: e.to_string(),
                })?;
        Ok(Self {
            meta,
            model,
            sparse: std::sync::OnceLock::new(),
        })
    }

    /// CNN2's and CNN3's convolutions (and CNN1's, for egocentric input) on the host (built once), for preparing batches away
    /// ([`crate::infer::Convolver`]). `None` for a model without them.
    pub fn sparse_branches(&self) -> Option<Arc<SparseBranches>> {
        self.sparse
            .get_or_init(|| {
                let ego = self.meta.model.frame() == crate::features::InputFrame::Egocentric;
                self.model
                    .sparse_branches(self.meta.model.grid_cells, ego)
                    .map(Arc::new)
            })
            .clone()
    }

    /// Whether the host computes this network from end to end: its convolutions run there
    /// and it decodes every frame in one pass ([`super::head::HostHead::decodes`]).
    pub fn decodes_on_host(&self) -> bool {
        self.model.steps() >= self.meta.model.horizon
            && self.sparse_branches().is_some_and(|b| b.head.decodes())
    }

    /// The feature builder for this model's inputs on `layout`: its T_h, X4's normaliser and
    /// its input frame.
    pub fn feature_builder<'l>(
        &self,
        layout: &'l crate::map::Layout,
    ) -> Result<crate::features::FeatureBuilder<'l>, crate::features::FeatureError> {
        let m = &self.meta.model;
        crate::features::FeatureBuilder::new(layout, m.history, self.meta.normalizer.clone())
            .map(|fb| fb.with_frame(m.frame()))
    }

    pub fn map(&self, id: &str) -> Option<&MapInfo> {
        self.meta.maps.iter().find(|m| m.id == id)
    }
}
