use std::io::IsTerminal;
use std::path::PathBuf;

use anyhow::Context;
use maip::features::InputFrame;
use maip::model::ModelKind;
use maip::train::{TrainConfig, TrainJob, train};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which network: maip, cnn-lstm, cnn-cvae or maip-recursive.
    #[arg(long, default_value = "maip")]
    model: ModelKind,
    /// Training settings: `full` (the shipped model), `table` (every Table I model, 3 epochs)
    /// or `smoke` (minutes, for CI).
    #[arg(long, default_value = "full")]
    preset: String,
    /// Data set directory (from `maip dataset build`; a family's, from `--family`, trains one
    /// model on all its training maps).
    #[arg(long, default_value = "data/default")]
    data: PathBuf,
    /// Scenario directory of a one-map data set (its map is rasterised for X1..X3); by default
    /// the one it was built from (`scenarios/<its map>` where that is gone). Another map's is
    /// refused.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Artifact directory; defaults to models/<model>.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Where the resumable state goes; defaults to data/checkpoints/<model>-<preset>-seed<seed>.
    #[arg(long)]
    checkpoint_dir: Option<PathBuf>,
    /// Continue the run in --checkpoint-dir (same settings) instead of starting over.
    #[arg(long)]
    resume: bool,
    #[arg(long, default_value_t = 42)]
    seed: u64,
    /// Override the preset's maximum number of epochs.
    #[arg(long)]
    epochs: Option<usize>,
    /// Override the preset's β (weight of the KL term in eq. 5).
    #[arg(long)]
    beta: Option<f64>,
    /// Override the preset's learning rate.
    #[arg(long)]
    lr: Option<f64>,
    /// Override the preset's cap on training windows (spread over the split).
    #[arg(long)]
    train_limit: Option<usize>,
    /// Override the preset's cap on validation windows.
    #[arg(long)]
    val_limit: Option<usize>,
    /// Frames to predict, T_p (5 Hz; the data set's windows must reach that far).
    #[arg(long)]
    horizon: Option<usize>,
    /// The frame of the inputs: the map's (allocentric, the paper's) or the predicted
    /// vehicle's (egocentric: rasters centred on it, its heading up; X4 relative to its pose).
    #[arg(long, default_value = "allocentric")]
    input: InputFrame,
    /// Count a speed output at or below the clamp as exact where the vehicle stood still (its
    /// samples may then all decode to 0 m/s; see `features::target::floors`).
    #[arg(long)]
    censor_standing: bool,
    /// Fine-tune: start from this artifact's weights, X4 normaliser and target scale (its
    /// network must be the one these options describe). An epoch is kept only if it beats the
    /// artifact's own validation loss.
    #[arg(long)]
    init: Option<PathBuf>,
    /// Bound the model's decoded futures to turn at most this curvature (1/m) per metre each
    /// sample drives (stored in the artifact; a standing vehicle then keeps its heading).
    #[arg(long)]
    max_curvature: Option<f32>,
    /// Scale each output frame's targets by their own RMS (the loss then weighs 0.2 s as
    /// much as 3 s) instead of one scale for all frames.
    #[arg(long)]
    step_scales: bool,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    // The settings are checked before any file is read.
    let mut config = TrainConfig::preset(&a.preset, a.model)?.with_seed(a.seed);
    if let Some(e) = a.epochs {
        config.max_epochs = e;
    }
    if let Some(b) = a.beta {
        config.model.beta = b;
    }
    if let Some(lr) = a.lr {
        config.learning_rate = lr;
    }
    if let Some(n) = a.train_limit {
        config.train_limit = Some(n);
    }
    if let Some(n) = a.val_limit {
        config.val_limit = Some(n);
    }
    if let Some(h) = a.horizon {
        config.model.horizon = h;
    }
    config.censor_standing = a.censor_standing;
    config.step_scales = a.step_scales;
    config.init = a.init.map(|p| p.display().to_string());
    // Allocentric stays `None`, as models and checkpoints written before the option have it.
    config.model.input_frame = (a.input == InputFrame::Egocentric).then_some(a.input);
    let out = a
        .out
        .unwrap_or_else(|| PathBuf::from("models").join(a.model.name()));
    let checkpoint = a.checkpoint_dir.unwrap_or_else(|| {
        PathBuf::from("data/checkpoints").join(format!("{}-{}-seed{}", a.model, a.preset, a.seed))
    });
    let scenario = match maip::dataset::FamilyManifest::exists(&a.data) {
        true => None,
        false => Some(super::data_map::scenario_of(
            &a.data,
            a.scenario.as_deref(),
        )?),
    };
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let job = TrainJob {
        config,
        preset: a.preset,
        dataset: &a.data,
        scenario: scenario.as_ref(),
        out: &out,
        checkpoint: &checkpoint,
        resume: a.resume,
        max_curvature: a.max_curvature,
        progress: std::io::stderr().is_terminal(),
        command,
    };
    let summary = train(&job).with_context(|| format!("training {}", a.model))?;
    let best = &summary.history[summary.best_epoch.max(1) - 1];
    tracing::info!(
        out = %out.display(),
        epochs = summary.epochs_run,
        best_epoch = summary.best_epoch,
        val_loss = format!("{:.4}", best.val_loss),
        wall_s = format!("{:.0}", summary.wall_s),
        samples_per_s = format!("{:.0}", summary.samples_per_s),
        stopped = %summary.stopped,
        "model written"
    );
    Ok(())
}
