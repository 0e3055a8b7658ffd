// `--bench` prints its measurement on stdout.
#![allow(clippy::print_stdout)]
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use anyhow::Context;
use maip::features::InputFrame;
use maip::model::ModelKind;
use maip::serve::settings::Backend;
use maip::train::{ConvPath, TrainConfig, TrainJob, train};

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
    /// Train on histories perturbed as a tracker reports them: half the windows clean, the
    /// others with position, yaw, speed and acceleration noise, dropped frames and late tracks
    /// at up to 1.5× the evaluation's tracker level (src/dataset/tracker.rs).
    #[arg(long)]
    sensor_noise: bool,
    /// How the convolutions run: over the rasters' active cells (the same values and
    /// gradients as `dense`, burn's convolutions over the densified rasters, without
    /// convolving zeros).
    #[arg(long, value_enum, default_value_t = ConvPath::Active)]
    convs: ConvPath,
    /// Write the checkpoint at least this often during an epoch (minutes), besides at each
    /// epoch's end. SIGTERM or Ctrl-C also checkpoints, after the batch in hand, and stops:
    /// `--resume` then continues the run exactly where it stopped.
    #[arg(long, default_value_t = 10.0)]
    checkpoint_minutes: f64,
    /// Measure training throughput instead of training a model: one epoch over
    /// `--train-limit` windows (12 800 unless given) and 256 validation windows, into a
    /// temporary directory that is then removed; prints the training passes' windows/s.
    #[arg(long)]
    bench: bool,
    /// Batches between two lines of the run log (`training.jsonl` in --checkpoint-dir).
    #[arg(long, default_value_t = 50)]
    log_every: usize,
    /// Where to train: burn's flex CPU backend, NdArray (`cpu`), or wgpu (a GPU, or Mesa's
    /// software Vulkan; a build with `--features wgpu`).
    #[arg(long, value_enum, default_value_t = Backend::Flex)]
    backend: Backend,
}

/// Set when SIGTERM or SIGINT arrives: the run checkpoints and stops after its batch.
static STOP: AtomicBool = AtomicBool::new(false);

/// Listens for SIGTERM and SIGINT on a thread of its own and sets [`STOP`] at the first; a
/// second SIGINT ends the process at once.
fn stop_on_signals() -> anyhow::Result<()> {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_io()
        .build()
        .context("starting the signal listener")?;
    std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            rt.block_on(async {
                use tokio::signal::unix::{SignalKind, signal};
                let (Ok(mut term), Ok(mut int)) = (
                    signal(SignalKind::terminate()),
                    signal(SignalKind::interrupt()),
                ) else {
                    tracing::warn!("no signal handlers: SIGTERM ends training without a checkpoint");
                    return;
                };
                tokio::select! {
                    _ = term.recv() => tracing::info!("SIGTERM: checkpointing after this batch"),
                    _ = int.recv() => tracing::info!("interrupted: checkpointing after this batch (again to quit now)"),
                }
                STOP.store(true, Ordering::Relaxed);
                int.recv().await;
                std::process::exit(130);
            })
        })
        .context("starting the signal listener")?;
    Ok(())
}

pub fn run(a: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        a.checkpoint_minutes.is_finite() && a.checkpoint_minutes >= 0.0,
        "--checkpoint-minutes must be a non-negative number of minutes (0: only at epoch ends)"
    );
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
    config.sensor_noise = a
        .sensor_noise
        .then_some(maip::dataset::tracker::SensorSchedule::DEFAULT);
    config.init = a.init.map(|p| p.display().to_string());
    // Allocentric stays `None`, as models and checkpoints written before the option have it.
    config.model.input_frame = (a.input == InputFrame::Egocentric).then_some(a.input);
    // A benchmark writes nothing that outlives it.
    let scratch = match a.bench {
        true => {
            config.max_epochs = 1;
            config.train_limit = Some(a.train_limit.unwrap_or(12_800));
            config.val_limit = Some(a.val_limit.unwrap_or(256));
            Some(tempfile::tempdir().context("a directory for the benchmark's files")?)
        }
        false => None,
    };
    let (out, checkpoint) = match &scratch {
        Some(dir) => (dir.path().join("model"), dir.path().join("checkpoint")),
        None => (
            a.out
                .unwrap_or_else(|| PathBuf::from("models").join(a.model.name())),
            a.checkpoint_dir.unwrap_or_else(|| {
                PathBuf::from("data/checkpoints")
                    .join(format!("{}-{}-seed{}", a.model, a.preset, a.seed))
            }),
        ),
    };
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
        convs: a.convs,
        checkpoint_every: (a.checkpoint_minutes > 0.0)
            .then(|| Duration::from_secs_f64(a.checkpoint_minutes * 60.0)),
        stop: Some(&STOP),
        log_every: a.log_every,
        backend: a.backend,
    };
    stop_on_signals()?;
    let summary = train(&job).with_context(|| format!("training {}", a.model))?;
    if a.bench {
        println!(
            "{:.1} windows/s ({} windows, batch {}, {} convolutions, {}, {} threads)",
            summary.samples_per_s,
            summary.train_windows,
            summary.batch_size,
            a.convs.name(),
            summary.backend,
            rayon::current_num_threads(),
        );
        if let Some(t) = summary.stages {
            let [f, p, w, fw, bw, o] = t.per_batch_ms();
            println!(
                "ms per batch: batch thread: features {f:.2}, plans {p:.2}; training thread: \
                 waiting {w:.2}, forward {fw:.2}, backward {bw:.2}, optimizer {o:.2}"
            );
        }
        return Ok(());
    }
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
