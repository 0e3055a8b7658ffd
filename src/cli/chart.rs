use std::path::PathBuf;

use anyhow::Context;
use maip::eval::{Group, MethodScores, chart};
use maip::model::ArtifactMeta;
use maip::model::runlog::RunLog;

#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Each model's training and validation loss per epoch, from its `model.json`.
    Training {
        /// Trained model directories (their model.json).
        #[arg(long = "model", required = true)]
        models: Vec<PathBuf>,
        #[arg(long, default_value = "training and validation loss")]
        title: String,
        #[arg(long)]
        out: PathBuf,
    },
    /// One run's training and validation loss against the windows it trained, from its run
    /// log (`training.jsonl` in `maip train`'s checkpoint directory), all its sittings.
    Run {
        #[arg(long)]
        log: PathBuf,
        #[arg(long, default_value = "training run")]
        title: String,
        #[arg(long)]
        out: PathBuf,
    },
    /// Every method's error against the horizon (displacement, yaw and speed RMSE) from the
    /// scores `maip eval --json` wrote: the chart `maip eval --chart` draws, without
    /// evaluating again.
    Scores {
        #[arg(long)]
        json: PathBuf,
        /// The K the samplers drew (`maip eval --k`).
        #[arg(long, default_value_t = 20)]
        k: usize,
        #[arg(long, default_value = "error against horizon")]
        title: String,
        #[arg(long)]
        out: PathBuf,
    },
}

fn read(path: &std::path::Path) -> anyhow::Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))
}

pub fn run(c: Command) -> anyhow::Result<()> {
    let (svg, out) = match c {
        Command::Training { models, title, out } => {
            let mut metas = Vec::new();
            for m in &models {
                let path = m.join("model.json");
                let meta: ArtifactMeta = serde_json::from_str(&read(&path)?)
                    .with_context(|| format!("{}: not a model.json", path.display()))?;
                let label = m
                    .file_name()
                    .map_or_else(|| m.display().to_string(), |n| n.to_string_lossy().into());
                let mut training = meta
                    .training
                    .with_context(|| format!("{}: no training record", path.display()))?;
                // A fine-tuned model: the run it started from first, then its own epochs
                // numbered on from there (their loss is the fine-tune's, in its own units).
                if let Some(parent) = training.init.as_ref().and_then(|i| i.training.clone()) {
                    for e in &mut training.history {
                        e.epoch += parent.epochs_run;
                    }
                    training.best_epoch += parent.epochs_run;
                    metas.push((format!("{label} (run it was fine-tuned from)"), *parent));
                    metas.push((format!("{label}, fine-tuning"), training));
                    continue;
                }
                metas.push((label, training));
            }
            let runs: Vec<_> = metas.iter().map(|(l, t)| (l.clone(), t)).collect();
            (chart::training_svg(&runs, &title)?, out)
        }
        Command::Run { log, title, out } => {
            let entries =
                RunLog::read(&log).with_context(|| format!("reading {}", log.display()))?;
            (chart::run_log_svg(&entries, &title)?, out)
        }
        Command::Scores {
            json,
            k,
            title,
            out,
        } => {
            let scores: Vec<MethodScores> = serde_json::from_str(&read(&json)?)
                .with_context(|| format!("{}: not maip eval's scores", json.display()))?;
            (chart::horizon_svg(&scores, Group::All, k, &title)?, out)
        }
    };
    std::fs::write(&out, svg).with_context(|| format!("writing {}", out.display()))?;
    tracing::info!(out = %out.display(), "wrote the chart");
    Ok(())
}
