//! The resumable state of a run: `model.bpk`, `optim.bpk` (Adam's moments) and `state.json`.

use std::path::{Path, PathBuf};

use burn::module::Module;
use burn::optim::ModuleOptimizer;
use serde::{Deserialize, Serialize};

use super::{TrainConfig, TrainError};
use crate::model::Maip;
use crate::model::artifact::EpochSummary;

/// Where a run stands: after its last finished epoch and, for a checkpoint taken during an
/// epoch, how far into the next.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct State {
    pub config: TrainConfig,
    /// Epochs finished.
    pub epoch: usize,
    /// Batches of epoch `epoch + 1` already trained (0 between epochs), and their summed loss
    /// (per window) and windows: a run resumes after them.
    #[serde(default)]
    pub batch: usize,
    #[serde(default)]
    pub epoch_loss: f64,
    #[serde(default)]
    pub epoch_windows: usize,
    /// The run's wall-clock seconds when epoch `epoch + 1` started.
    #[serde(default)]
    pub epoch_started_s: f64,
    /// Batches trained in all (the run log's step).
    #[serde(default)]
    pub step: usize,
    /// The tag of this checkpoint's weight and moment files (`model-<tag>.bpk`); `None` for
    /// a checkpoint of `model.bpk` and `optim.bpk`.
    #[serde(default)]
    pub files: Option<String>,
    /// The lowest validation loss so far; infinite until an epoch has one (`null` in the
    /// file: JSON has no infinity).
    #[serde(with = "infinite_as_null")]
    pub best_val: f64,
    pub best_epoch: usize,
    pub bad_epochs: usize,
    pub history: Vec<EpochSummary>,
    /// Seconds spent in training passes, and the samples they saw (for samples/s).
    pub train_s: f64,
    pub train_samples: usize,
    /// Wall-clock seconds of every session of this run so far.
    pub wall_s: f64,
}

mod infinite_as_null {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        v.is_finite().then_some(*v).serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
    }
}

impl State {
    pub fn new(config: &TrainConfig) -> Self {
        Self {
            config: config.clone(),
            epoch: 0,
            batch: 0,
            epoch_loss: 0.0,
            epoch_windows: 0,
            epoch_started_s: 0.0,
            step: 0,
            files: None,
            best_val: f64::INFINITY,
            best_epoch: 0,
            bad_epochs: 0,
            history: Vec::new(),
            train_s: 0.0,
            train_samples: 0,
            wall_s: 0.0,
        }
    }
}

pub struct Checkpoint {
    dir: PathBuf,
}

impl Checkpoint {
    pub fn new(dir: &Path) -> Self {
        Self {
            dir: dir.to_owned(),
        }
    }

    fn err(&self, detail: impl ToString) -> TrainError {
        TrainError::Checkpoint {
            path: self.dir.clone(),
            detail: detail.to_string(),
        }
    }

    pub fn read_state(&self) -> Result<Option<State>, TrainError> {
        let path = self.dir.join("state.json");
        if !path.exists() {
            return Ok(None);
        }
        let text = std::fs::read_to_string(&path).map_err(|e| self.err(e))?;
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| self.err(e))
    }

    /// The checkpoint's file of `name` (`model`, `optim`): named by its step, or unnamed as
    /// runs before mid-epoch checkpoints wrote them.
    fn file(&self, state: &State, name: &str) -> PathBuf {
        match &state.files {
            Some(f) => self.dir.join(format!("{name}-{f}.bpk")),
            None => self.dir.join(format!("{name}.bpk")),
        }
    }

    pub fn load_model(&self, state: &State, model: Maip) -> Result<Maip, TrainError> {
        model
            .try_load_file(self.file(state, "model"))
            .map_err(|e| self.err(e))
    }

    pub fn load_optim(
        &self,
        state: &State,
        optim: ModuleOptimizer,
    ) -> Result<ModuleOptimizer, TrainError> {
        optim
            .load(self.file(state, "optim"))
            .map_err(|e| self.err(e))
    }

    /// Writes the weights and Adam's moments under names of their step, then the state that
    /// names them (through a temporary file renamed over the old), then removes the files of
    /// the checkpoint before: a run killed anywhere in a save resumes from a whole checkpoint,
    /// the new one or the one before, never from newer weights with an older state.
    pub fn save(
        &self,
        model: &Maip,
        optim: &ModuleOptimizer,
        state: &mut State,
    ) -> Result<(), TrainError> {
        std::fs::create_dir_all(&self.dir).map_err(|e| self.err(e))?;
        let before = state.files.clone();
        let files = format!("step{:09}", state.step);
        model
            .clone()
            .save_file(self.dir.join(format!("model-{files}.bpk")))
            .map_err(|e| self.err(e))?;
        optim
            .save(self.dir.join(format!("optim-{files}.bpk")))
            .map_err(|e| self.err(e))?;
        state.files = Some(files.clone());
        let tmp = self.dir.join("state.json.tmp");
        let text = serde_json::to_string_pretty(state).map_err(|e| self.err(e))?;
        std::fs::write(&tmp, text).map_err(|e| self.err(e))?;
        std::fs::rename(&tmp, self.dir.join("state.json")).map_err(|e| self.err(e))?;
        if before.as_ref() != Some(&files) {
            // The files of the checkpoint before (or of a run that wrote unnamed ones).
            for name in ["model", "optim"] {
                let old = match &before {
                    Some(b) => format!("{name}-{b}.bpk"),
                    None => format!("{name}.bpk"),
                };
                let _ = std::fs::remove_file(self.dir.join(old));
            }
        }
        Ok(())
    }
}
