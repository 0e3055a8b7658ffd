//! The run log a training writes beside its checkpoint, `training.jsonl`: one JSON object
//! per line, a `train` line every so many batches (the loss and throughput since the line
//! before; `maip train --log-every`) and a `validation` line per epoch. A resumed run first drops the lines written after its
//! checkpoint, so the log reads as one run straight through.

use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// One line of the log.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Entry {
    /// Training since the line before.
    Train {
        epoch: usize,
        /// Batches trained in all, this one included.
        step: usize,
        /// Windows trained in all.
        windows: usize,
        /// Mean training loss over the batches since the line before.
        loss: f64,
        /// Windows per second since the line before (training passes only).
        windows_per_s: f64,
        /// Wall-clock seconds of the run, all its sittings.
        elapsed_s: f64,
    },
    /// An epoch's end.
    Validation {
        epoch: usize,
        step: usize,
        /// Windows trained in all.
        windows: usize,
        /// The epoch's mean training loss.
        train_loss: f64,
        val_loss: f64,
        val_recon: f64,
        val_kl: f64,
        elapsed_s: f64,
    },
}

impl Entry {
    pub fn step(&self) -> usize {
        match self {
            Entry::Train { step, .. } | Entry::Validation { step, .. } => *step,
        }
    }
}

/// The log of a run, open for appending.
pub struct RunLog {
    path: PathBuf,
    file: File,
}

impl RunLog {
    /// The log in `dir`: emptied for a new run; for a resumed one, cut back to the lines of
    /// steps up to `step` (the checkpoint's), a `validation` line of that step included.
    pub fn open(dir: &Path, resume_at: Option<usize>) -> std::io::Result<Self> {
        std::fs::create_dir_all(dir)?;
        let path = dir.join("training.jsonl");
        let kept = match resume_at {
            Some(step) if path.exists() => Self::read(&path)?
                .into_iter()
                .filter(|e| e.step() <= step)
                .collect(),
            _ => Vec::new(),
        };
        let mut text = String::new();
        for e in &kept {
            text.push_str(&serde_json::to_string(e).expect("log entries serialise"));
            text.push('\n');
        }
        // Rewritten whole through a temporary file: a crash leaves the old log or the new.
        let tmp = dir.join("training.jsonl.tmp");
        std::fs::write(&tmp, text)?;
        std::fs::rename(&tmp, &path)?;
        let file = OpenOptions::new().append(true).open(&path)?;
        Ok(Self { path, file })
    }

    /// Every entry of the log at `path` (a torn last line, from a killed run, is skipped).
    pub fn read(path: &Path) -> std::io::Result<Vec<Entry>> {
        let mut out = Vec::new();
        for line in BufReader::new(File::open(path)?).lines() {
            if let Ok(e) = serde_json::from_str(&line?) {
                out.push(e);
            }
        }
        Ok(out)
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends `entry` as a line, flushed.
    pub fn write(&mut self, entry: &Entry) -> std::io::Result<()> {
        let mut line = serde_json::to_string(entry).expect("log entries serialise");
        line.push('\n');
        self.file.write_all(line.as_bytes())?;
        self.file.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn train(step: usize) -> Entry {
        Entry::Train {
            epoch: 1,
            step,
            windows: step * 64,
            loss: 1.0 / step as f64,
            windows_per_s: 900.0,
            elapsed_s: step as f64,
        }
    }

    #[test]
    fn a_resumed_log_drops_what_came_after_its_checkpoint() {
        let dir = tempfile::tempdir().unwrap();
        let mut log = RunLog::open(dir.path(), None).unwrap();
        for s in [50, 100, 150] {
            log.write(&train(s)).unwrap();
        }
        // A torn line, as a killed process leaves it.
        std::fs::OpenOptions::new()
            .append(true)
            .open(log.path())
            .unwrap()
            .write_all(b"{\"kind\":\"tra")
            .unwrap();
        drop(log);
        let mut log = RunLog::open(dir.path(), Some(100)).unwrap();
        log.write(&train(150)).unwrap();
        let read = RunLog::read(log.path()).unwrap();
        assert_eq!(read, vec![train(50), train(100), train(150)]);
        // A new run starts an empty log.
        let log = RunLog::open(dir.path(), None).unwrap();
        assert!(RunLog::read(log.path()).unwrap().is_empty());
    }
}
