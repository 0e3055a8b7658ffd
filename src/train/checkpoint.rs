//! The resumable state of a run: `model.bpk`, `optim.bpk` (Adam's moments) and `state.json`.

use std::path::{Path, PathBuf};

use burn::module::Module;
use burn::optim::ModuleOptimizer;
use serde::{Deserialize, Serialize};

use super::{TrainConfig, TrainError};
use crate::model::Maip;
use crate::model::artifact::EpochSummary;

/// Progress after the last finished epoch.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct State {
    pub config: TrainConfig,
    /// Epochs finished.
    pub epoch: usize,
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

impl State {
    pub fn new(config: &TrainConfig) -> Self {
        Self {
            config: config.clone(),
            epoch: 0,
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

    pub fn load_model(&self, model: Maip) -> Result<Maip, TrainError> {
        model
            .try_load_file(self.dir.join("model.bpk"))
            .map_err(|e| self.err(e))
    }

    pub fn load_optim(&self, optim: ModuleOptimizer) -> Result<ModuleOptimizer, TrainError> {
        optim
            .load(self.dir.join("optim.bpk"))
            .map_err(|e| self.err(e))
    }

    /// Writes the three files, the state last (a run killed mid-save resumes from the epoch
    /// before).
    pub fn save(
        &self,
        model: &Maip,
        optim: &ModuleOptimizer,
        state: &State,
    ) -> Result<(), TrainError> {
        std::fs::create_dir_all(&self.dir).map_err(|e| self.err(e))?;
        model
            .clone()
            .save_file(self.dir.join("model.bpk"))
            .map_err(|e| self.err(e))?;
        optim
            .save(self.dir.join("optim.bpk"))
            .map_err(|e| self.err(e))?;
        let tmp = self.dir.join("state.json.tmp");
        let text = serde_json::to_string_pretty(state).map_err(|e| self.err(e))?;
        std::fs::write(&tmp, text).map_err(|e| self.err(e))?;
        std::fs::rename(&tmp, self.dir.join("state.json")).map_err(|e| self.err(e))
    }
}
