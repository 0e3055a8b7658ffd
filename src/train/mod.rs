//! `maip train`: fits a [`ModelKind`] on a data set's training split with Adam, validates each
//! epoch, keeps the best weights as a shipped [`Artifact`], stops early, and resumes from its
//! checkpoint.
//!
//! The data set is one map's (its train and validation splits) or a family's
//! ([`crate::dataset::family`]): then the training maps' train seeds train one model for all
//! of them, each vehicle through its own map's X1 (the static branch runs over every map's X1
//! once per batch, and each vehicle takes its map's row), and the validation maps' validation
//! seeds pick the epoch. Held-out test maps are never read here.
//!
//! A run can also fine-tune an artifact (`init`): it starts from its weights and keeps its X4
//! normaliser and target scale, and an epoch is kept only if it beats the artifact's own
//! validation loss (measured under the run's loss before the first step).
//!
//! Runs on burn's flex CPU backend under autodiff (its convolution backward is ~3× NdArray's
//! here). Deterministic for a seed: the weights' initialisation, the batch order and the
//! reparameterisation noise all derive from it, per epoch, so a resumed run continues the
//! same sequence.

mod checkpoint;
pub mod data;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use burn::config::Config;
use burn::module::Module;
use burn::optim::grad_clipping::GradientClippingConfig;
use burn::optim::{AdamConfig, GradientsParams, ModuleOptimizer};
use burn::tensor::{Device, Int, Tensor, TensorData};
use indicatif::{ProgressBar, ProgressStyle};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};

use crate::dataset::{FamilyManifest, Manifest, MapGroup, WindowSpec};
use crate::features::STATE_FEATURES;
use crate::features::{FeatureBuilder, FeatureError, Normalizer, TARGET_CHANNELS, TargetScale};
use crate::model::active::{ActivePlan, LayerShape, stack_shapes};
use crate::model::artifact::{ArtifactMeta, EpochSummary, FORMAT_VERSION, InitSummary, StageTimes};
use crate::model::loss::{Loss, draw_normal, loss, normal};
use crate::model::runlog::{Entry, RunLog};
use crate::model::{
    Artifact, ArtifactError, Maip, MapInfo, ModelConfig, ModelKind, StaticFeatures, TrainingSummary,
};
use crate::scenario::{Scenario, Split};
use crate::scene::DT;
use crate::serve::settings::Backend;
use checkpoint::{Checkpoint, State};
use data::{LabelledBatch, WindowSet};

#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    #[error(transparent)]
    Dataset(#[from] crate::dataset::build::BuildError),
    #[error(transparent)]
    Map(#[from] crate::map::MapError),
    #[error(transparent)]
    Features(#[from] FeatureError),
    #[error(transparent)]
    Artifact(#[from] ArtifactError),
    #[error("checkpoint {path}: {detail}")]
    Checkpoint { path: PathBuf, detail: String },
    #[error("invalid training settings: {0}")]
    Settings(String),
    #[error("the {0} split has no windows")]
    Empty(&'static str),
    #[error(transparent)]
    Backend(#[from] crate::serve::settings::BackendError),
    #[error("the training loss is not finite at epoch {epoch}, batch {batch}")]
    Diverged { epoch: usize, batch: usize },
    #[error(
        "stopped as asked after batch {batch} of epoch {epoch}; checkpoint in {}: the same \
         command with --resume continues from there",
        checkpoint.display()
    )]
    Stopped {
        epoch: usize,
        batch: usize,
        checkpoint: PathBuf,
    },
}

/// Everything that decides a training run.
#[derive(Config, Debug, PartialEq)]
pub struct TrainConfig {
    pub model: ModelConfig,
    #[config(default = 64)]
    pub batch_size: usize,
    /// Adam's step size. 1e-3 left yaw unlearned after 200k samples; 3e-3 learns it in 64k.
    #[config(default = 3e-3)]
    pub learning_rate: f64,
    /// Gradients are clipped to this L2 norm.
    #[config(default = 5.0)]
    pub grad_clip: f32,
    #[config(default = 10)]
    pub max_epochs: usize,
    /// Epochs without a better validation loss before stopping.
    #[config(default = 2)]
    pub patience: usize,
    /// Use every n-th training window (consecutive ones are 0.2 s apart and nearly equal).
    #[config(default = 3)]
    pub train_stride: usize,
    #[config(default = 4)]
    pub val_stride: usize,
    /// At most this many training / validation windows (spread over the split).
    pub train_limit: Option<usize>,
    pub val_limit: Option<usize>,
    #[config(default = 42)]
    pub seed: u64,
    /// Censor the speed outputs at the clamp where the vehicle stood
    /// ([`crate::features::target::floors`]); off for the models trained before it existed.
    #[config(default = false)]
    pub censor_standing: bool,
    /// Fine-tune: the artifact directory whose weights, X4 normaliser and target scale the run
    /// starts from instead of random weights and fitted statistics (its network must be
    /// `model`). Part of the settings, so a resumed run must name the same one.
    pub init: Option<String>,
    /// Scale each output frame's targets by their own RMS ([`TargetScale::fit_steps`])
    /// instead of one scale for all frames.
    #[config(default = false)]
    pub step_scales: bool,
    /// Train on histories perturbed as a tracker reports them (part of the windows, at drawn
    /// levels); `None`: the recorded histories as they are.
    pub sensor_noise: Option<crate::dataset::tracker::SensorSchedule>,
}

impl TrainConfig {
    /// Names of the presets `maip train --preset` takes.
    pub const PRESETS: [&str; 3] = ["full", "table", "smoke"];

    /// `full`: the shipped model's training (≤ 10 epochs, ~50 min on two cores). `table`: the
    /// same with at most 3 epochs (~14 min), the one budget every learned method of Table I gets
    /// (`scripts/train-table.sh` trains eight models). `smoke`: end to end in well under 3
    /// minutes on two cores (a 2 m grid, a few hundred windows, two epochs), for CI.
    pub fn preset(name: &str, kind: ModelKind) -> Result<Self, TrainError> {
        let model = ModelConfig::of(kind);
        match name {
            "full" => Ok(Self::new(model)),
            "table" => Ok(Self::new(model).with_max_epochs(3)),
            "smoke" => Ok(Self::new(model.with_resolution_m(2.0))
                .with_batch_size(32)
                .with_max_epochs(2)
                .with_train_limit(Some(384))
                .with_val_limit(Some(96))),
            other => Err(TrainError::Settings(format!(
                "unknown preset {other:?}; one of {}",
                Self::PRESETS.join(", ")
            ))),
        }
    }

    fn check(&self) -> Result<(), TrainError> {
        self.model.check().map_err(TrainError::Settings)?;
        if self.batch_size == 0 || self.max_epochs == 0 {
            return Err(TrainError::Settings(
                "batch_size and max_epochs must be positive".into(),
            ));
        }
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return Err(TrainError::Settings(format!(
                "learning rate must be positive, got {}",
                self.learning_rate
            )));
        }
        Ok(())
    }
}

/// A training run: settings and where things are.
#[derive(Debug, Clone)]
pub struct TrainJob<'a> {
    pub config: TrainConfig,
    pub preset: String,
    pub dataset: &'a Path,
    /// The map of a single-map data set; `None` for a family's, whose maps name their own.
    pub scenario: Option<&'a Scenario>,
    /// The artifact directory (best weights so far, rewritten when validation improves).
    pub out: &'a Path,
    pub checkpoint: &'a Path,
    /// Continue from `checkpoint` if it holds a run of the same settings.
    pub resume: bool,
    /// Written into the artifact: the bound on its samples' turning per metre driven (1/m),
    /// applied when it is decoded, not in training.
    pub max_curvature: Option<f32>,
    pub progress: bool,
    /// Recorded in the artifact.
    pub command: String,
    /// How the convolutions run (not a setting of the run: both give the same weights up
    /// to float summation order).
    pub convs: ConvPath,
    /// Checkpoint at least this often during an epoch, besides at each epoch's end.
    pub checkpoint_every: Option<Duration>,
    /// Set (by a signal handler, say) to stop after the batch in hand: the run checkpoints and
    /// returns [`TrainError::Stopped`]; `--resume` continues it exactly.
    pub stop: Option<&'a AtomicBool>,
    /// Batches between two lines of the run log (`training.jsonl`).
    pub log_every: usize,
    /// Where to train (the run adds autodiff): flex on the CPU, or wgpu.
    pub backend: Backend,
}

/// A stopwatch from `start`: each call gives the seconds since the call before (or since
/// `start`).
fn stopwatch(start: Instant) -> impl FnMut() -> f64 {
    let mut last = start;
    move || {
        let now = Instant::now();
        let secs = (now - last).as_secs_f64();
        last = now;
        secs
    }
}

/// An epoch's RNG for the batch order and the noise, from the run's seed.
fn epoch_rng(seed: u64, epoch: usize, stream: u64) -> StdRng {
    StdRng::seed_from_u64(
        seed ^ (epoch as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ stream.rotate_left(32),
    )
}

/// The batch's labels `[B, S·2]` and, when the run censors at the clamp, their floors.
fn labels_tensor(
    b: &LabelledBatch,
    steps: usize,
    censor: bool,
    device: &Device,
) -> (Tensor<2>, Option<Tensor<2>>) {
    let shape = [b.inputs.len(), steps * TARGET_CHANNELS];
    let tensor = |v: &[f32]| Tensor::from_data(TensorData::new(v.to_vec(), shape), device);
    (tensor(&b.labels), censor.then(|| tensor(&b.floors)))
}

fn scalar(t: Tensor<1>) -> f64 {
    t.into_scalar::<f32>() as f64
}

/// Mean loss and its terms over a window set.
#[derive(Debug, Clone, Copy, Default)]
struct Eval {
    total: f64,
    recon: f64,
    kl: f64,
}

/// How the convolutions (CNN1..3) run in training: burn's over the densified rasters, or
/// over the active cells only ([`crate::model::active`]; the same values and gradients).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ConvPath {
    #[default]
    Active,
    Dense,
}

impl ConvPath {
    pub fn name(self) -> &'static str {
        match self {
            Self::Active => "active-cell",
            Self::Dense => "dense",
        }
    }
}

/// How [`Run::epoch`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum EpochEnd {
    Done,
    /// Stopped at a request, checkpointed after its last batch.
    Stopped,
}

/// One sitting of a run: where it stands, where it checkpoints and logs, and when it must
/// stop.
struct Session<'a> {
    ckpt: &'a Checkpoint,
    state: State,
    log: RunLog,
    /// Where this sitting's training passes spent their time.
    stages: StageTimes,
    /// Batches between two `train` lines of the log.
    log_every: usize,
    progress: bool,
    /// Checkpoint at least this often during an epoch (besides each epoch's end).
    every: Option<Duration>,
    last_save: Instant,
    stop: Option<&'a AtomicBool>,
    /// Wall-clock seconds of the run's earlier sittings, and when this one started.
    wall_before: f64,
    started: Instant,
}

impl Session<'_> {
    /// Wall-clock seconds of the run, all its sittings.
    fn elapsed(&self) -> f64 {
        self.wall_before + self.started.elapsed().as_secs_f64()
    }

    fn stop_requested(&self) -> bool {
        self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
    }

    fn checkpoint_due(&self) -> bool {
        self.every.is_some_and(|d| self.last_save.elapsed() >= d)
    }

    fn save(&mut self, model: &Maip, optim: &ModuleOptimizer) -> Result<(), TrainError> {
        self.state.wall_s = self.elapsed();
        self.ckpt.save(model, optim, &mut self.state)?;
        self.last_save = Instant::now();
        tracing::debug!(
            epoch = self.state.epoch,
            batch = self.state.batch,
            "checkpoint written"
        );
        Ok(())
    }

    fn write_log(&mut self, entry: &Entry) -> Result<(), TrainError> {
        self.log.write(entry).map_err(|e| TrainError::Checkpoint {
            path: self.log.path().to_owned(),
            detail: e.to_string(),
        })
    }

    /// A `train` line for the batches since the last: their summed loss, windows and seconds.
    fn log_training(
        &mut self,
        epoch: usize,
        (loss, windows, secs): (f64, usize, f64),
    ) -> Result<(), TrainError> {
        let entry = Entry::Train {
            epoch,
            step: self.state.step,
            windows: self.state.train_samples,
            loss: loss / windows.max(1) as f64,
            windows_per_s: windows as f64 / secs.max(1e-9),
            elapsed_s: self.elapsed(),
        };
        self.write_log(&entry)
    }
}

/// Every map's X1, `[M, 1, H, W]`, as CNN1 reads it: dense, and on the active path its plan
/// (the same every batch, so made once).
struct MapRasters {
    dense: Tensor<4>,
    plan: Option<ActivePlan>,
}

/// A batch ready for the network ([`Run::prepare`]).
struct Prepared {
    batch: LabelledBatch,
    /// The active path's plans of X̂2 and X3.
    plans: Option<[ActivePlan; 2]>,
    /// Seconds spent building the batch and its plans.
    features_s: f64,
    plans_s: f64,
}

struct Run<'a> {
    config: &'a TrainConfig,
    convs: ConvPath,
    /// CNN2's and CNN3's layer shapes (both read T_h planes).
    shapes: Vec<LayerShape>,
    /// One per map, in the maps' order (the samples' `map` indices).
    builders: Vec<FeatureBuilder<'a>>,
    /// Each output frame's target scale.
    scales: Vec<TargetScale>,
    steps: usize,
}

impl Run<'_> {
    /// Every map's X1 (`[M, 1, H, W]`) as CNN1 reads it.
    fn x1s(&self, device: &Device) -> MapRasters {
        let dense = Tensor::cat(
            self.builders.iter().map(|b| b.x1_tensor(device)).collect(),
            0,
        );
        let plan = (self.convs == ConvPath::Active).then(|| {
            let cells = self.config.model.grid_cells;
            let x1: Vec<f32> = self
                .builders
                .iter()
                .flat_map(|b| b.layout().x1.iter().copied())
                .collect();
            let x1 = crate::features::SparseRasters::from_dense(&x1, cells * cells);
            ActivePlan::new(
                &x1,
                self.builders.len(),
                &stack_shapes(&self.config.model, 1),
            )
        });
        MapRasters { dense, plan }
    }

    /// The static branch for a batch's vehicles `[B, units]`: CNN1 → FC1 over every map's X1
    /// once (`[M, units]`), each vehicle taking its map's row (`maps`) — or, for egocentric
    /// input, over each vehicle's own window `own` `[B, 1, H, W]`.
    fn static_features(
        model: &Maip,
        x1s: &MapRasters,
        own: Option<Tensor<4>>,
        maps: &[usize],
        device: &Device,
    ) -> StaticFeatures {
        if let Some(own) = own {
            return model.static_features(own);
        }
        let all = match &x1s.plan {
            Some(plan) => model.static_features_active(plan, device),
            None => model.static_features(x1s.dense.clone()),
        }
        .0;
        let idx: Vec<i64> = maps.iter().map(|&m| m as i64).collect();
        let n = idx.len();
        let idx = Tensor::<1, Int>::from_data(TensorData::new(idx, [n]), device);
        StaticFeatures(all.select(0, idx))
    }

    /// A batch of `set` ready for the network: its inputs and labels and, on the active path,
    /// where X̂2 and X3 are non-zero (the host's part of the work, done beside the compute).
    fn prepare(
        &self,
        set: &WindowSet,
        chunk: &[usize],
        salt: u64,
    ) -> Result<Prepared, FeatureError> {
        let started = Instant::now();
        let sensor = self.config.sensor_noise.as_ref().map(|s| (s, salt));
        let batch = set.batch(&self.builders, &self.scales, self.steps, chunk, sensor)?;
        let features_s = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let plans = (self.convs == ConvPath::Active).then(|| {
            let (b, shapes) = (batch.inputs.len(), &self.shapes);
            [
                ActivePlan::new(&batch.inputs.x2, b, shapes),
                ActivePlan::new(&batch.inputs.x3, b, shapes),
            ]
        });
        Ok(Prepared {
            batch,
            plans,
            features_s,
            plans_s: started.elapsed().as_secs_f64(),
        })
    }

    /// The loss of a prepared batch (`eps`: the reparameterisation noise `[B, L]`).
    fn loss(
        &self,
        model: &Maip,
        x1s: &MapRasters,
        p: Prepared,
        eps: Tensor<2>,
        device: &Device,
    ) -> Loss {
        let Prepared {
            batch: b, plans, ..
        } = p;
        let (y, floors) = labels_tensor(&b, self.steps, self.config.censor_standing, device);
        let x_out = match plans {
            Some([x2, x3]) => {
                let n = b.inputs.len();
                let x4 = TensorData::new(b.inputs.x4, [n, b.inputs.history, STATE_FEATURES]);
                let x1 = b.inputs.x1.map(|x1| {
                    let c = b.inputs.cells;
                    x1.to_tensor([n, 1, c, c], device)
                });
                let st = Run::static_features(model, x1s, x1, &b.maps, device);
                model.encode_active(&st, &x2, &x3, Tensor::from_data(x4, device), device)
            }
            None => {
                let t = b.inputs.into_tensors(device);
                let st = Run::static_features(model, x1s, t.x1, &b.maps, device);
                model.encode(&st, t.x2, t.x3, t.x4)
            }
        };
        loss(model, x_out, y, floors, eps, self.config.model.beta)
    }

    /// Epoch `session.state.epoch + 1` over `train_set` in a shuffled order (seeded by the
    /// epoch), from the batch the state says onwards: the updated model, and whether it ran to
    /// the epoch's end or stopped at a request (after checkpointing). Checkpoints on the way
    /// as often as the session asks.
    fn epoch(
        &self,
        model: Maip,
        optim: &mut ModuleOptimizer,
        train_set: &WindowSet,
        x1s: &MapRasters,
        session: &mut Session<'_>,
        device: &Device,
    ) -> Result<(Maip, EpochEnd), TrainError> {
        let config = self.config;
        let epoch = session.state.epoch + 1;
        let n_batches = train_set.len().div_ceil(config.batch_size);
        let mut order: Vec<usize> = (0..train_set.len()).collect();
        order.shuffle(&mut epoch_rng(config.seed, epoch, 0));
        let mut noise = epoch_rng(config.seed, epoch, 1);
        let latent = model.latent().max(1);
        // A resumed epoch: the noise of the batches already trained is drawn and dropped, so
        // the rest get what they would have got straight through.
        let done = session.state.batch;
        for chunk in order.chunks(config.batch_size).take(done) {
            draw_normal(&mut noise, chunk.len() * latent);
        }
        let bar = if session.progress {
            ProgressBar::new(n_batches as u64)
        } else {
            ProgressBar::hidden()
        };
        bar.set_style(
            ProgressStyle::with_template(
                "{prefix} {bar:30} {pos}/{len} batches · {msg} · {elapsed_precise} < {eta_precise}",
            )
            .expect("a valid template"),
        );
        bar.set_prefix(format!("epoch {epoch}/{}", config.max_epochs));
        bar.set_position(done as u64);
        // Since the last log line: summed loss, windows, seconds in training passes.
        let mut interval = (0f64, 0usize, 0f64);
        let mut end = EpochEnd::Done;
        // Batches are rasterised on a second thread while the model trains on this one.
        // The model moves into the scope and back out, updated.
        let current = model;
        let result = std::thread::scope(|scope| -> Result<Maip, TrainError> {
            let mut model = current;
            let (tx, rx) = mpsc::sync_channel::<Result<Prepared, FeatureError>>(4);
            let (run, order) = (self, &order);
            scope.spawn(move || {
                let salt = epoch_rng(run.config.seed, epoch, 3).random::<u64>();
                for chunk in order.chunks(run.config.batch_size).skip(done) {
                    let b = run.prepare(train_set, chunk, salt);
                    if tx.send(b).is_err() {
                        return;
                    }
                }
            });
            let mut pass = Instant::now();
            for (i, b) in (done..).zip(rx) {
                let b = b?;
                let t = &mut session.stages;
                t.batches += 1;
                (t.features_s, t.plans_s) = (t.features_s + b.features_s, t.plans_s + b.plans_s);
                let mut lap = stopwatch(pass);
                t.waiting_s += lap();
                let n = b.batch.inputs.len();
                let eps = normal(&mut noise, n, latent, device);
                let l = self.loss(&model, x1s, b, eps, device);
                let value = scalar(l.total.clone());
                t.forward_s += lap();
                if !value.is_finite() {
                    return Err(TrainError::Diverged { epoch, batch: i });
                }
                let grads = GradientsParams::from_grads(l.total.backward(), &model);
                t.backward_s += lap();
                model = optim.step(config.learning_rate, model, grads);
                t.optimizer_s += lap();
                let secs = pass.elapsed().as_secs_f64();
                let state = &mut session.state;
                state.batch = i + 1;
                state.step += 1;
                state.epoch_loss += value * n as f64;
                state.epoch_windows += n;
                state.train_s += secs;
                state.train_samples += n;
                interval = (
                    interval.0 + value * n as f64,
                    interval.1 + n,
                    interval.2 + secs,
                );
                bar.set_message(format!(
                    "loss {:.4} · {:.0} windows/s",
                    state.epoch_loss / state.epoch_windows as f64,
                    interval.1 as f64 / interval.2.max(1e-9)
                ));
                bar.inc(1);
                if state.step.is_multiple_of(session.log_every) || i + 1 == n_batches {
                    session.log_training(epoch, interval)?;
                    if !session.progress {
                        // No terminal (CI, a log file): the line as a log event too.
                        tracing::info!(epoch, batch = i + 1, of = n_batches, "{}", bar.message());
                    }
                    interval = (0.0, 0, 0.0);
                }
                let stop = session.stop_requested();
                if stop || (i + 1 < n_batches && session.checkpoint_due()) {
                    session.save(&model, optim)?;
                    if stop {
                        end = EpochEnd::Stopped;
                        return Ok(model);
                    }
                }
                pass = Instant::now();
            }
            Ok(model)
        });
        bar.finish_and_clear();
        Ok((result?, end))
    }

    /// Validation loss, with fixed noise so epochs compare.
    fn evaluate(&self, model: &Maip, set: &WindowSet, device: &Device) -> Result<Eval, TrainError> {
        let x1s = self.x1s(device);
        let mut rng = epoch_rng(self.config.seed, 0, 2);
        let (mut sum, mut n) = (Eval::default(), 0usize);
        let idx: Vec<usize> = (0..set.len()).collect();
        for chunk in idx.chunks(256) {
            // Validation windows get the same mix of clean and perturbed histories every epoch.
            let b = self.prepare(set, chunk, self.config.seed ^ 0x5eed)?;
            let eps = normal(&mut rng, chunk.len(), model.latent().max(1), device);
            let l = self.loss(model, &x1s, b, eps, device);
            let w = chunk.len() as f64;
            sum.total += scalar(l.total) * w;
            sum.recon += scalar(l.recon) * w;
            sum.kl += scalar(l.kl) * w;
            n += chunk.len();
        }
        let n = n.max(1) as f64;
        Ok(Eval {
            total: sum.total / n,
            recon: sum.recon / n,
            kl: sum.kl / n,
        })
    }
}

/// Trains, writes the best model to `job.out`, and returns its training summary.
pub fn train(job: &TrainJob<'_>) -> Result<TrainingSummary, TrainError> {
    let started = Instant::now();
    let mut config = job.config.clone();
    config.check()?;
    // The device weights are trained on: the backend's under autodiff.
    let plain = job.backend.device()?;
    let device = plain.clone().autodiff();
    let (data, train_set, val_set) = datasets(job, &mut config)?;
    let (grid, steps) = (config.model.grid_cells, config.model.net_steps());
    let layouts = &data.layouts;
    // Feature statistics come from the training split only.
    let builders = |norm: &Normalizer| {
        layouts
            .iter()
            .map(|l| {
                FeatureBuilder::new(l, config.model.history, norm.clone())
                    .map(|b| b.with_frame(config.model.frame()))
            })
            .collect::<Result<Vec<_>, _>>()
    };
    let init_dir = config.init.as_deref().map(Path::new);
    let parent = init_dir
        .map(|dir| load_init(dir, &config, &device))
        .transpose()?;
    let (normalizer, scale) = match &parent {
        // Fine-tuning keeps the inputs and outputs the weights were trained in.
        Some(p) => (p.meta.normalizer.clone(), p.meta.target_scale),
        None => (
            train_set.fit_normalizer(&builders(&Normalizer::identity())?, 10)?,
            TargetScale::fit(train_set.label_rows(10, steps).iter()),
        ),
    };
    let scales = match (config.step_scales, &parent) {
        (true, _) => TargetScale::fit_steps(&train_set.label_rows(10, steps), steps),
        (false, Some(p)) => p.meta.output_scales(),
        (false, None) => vec![scale; steps],
    };
    // Fine-tuning into other output units: the same function, its outputs rescaled.
    let parent = parent.map(|mut p| {
        let factors: Vec<f32> = p
            .meta
            .output_scales()
            .iter()
            .zip(&scales)
            .flat_map(|(old, new)| [old.speed / new.speed, old.yaw / new.yaw])
            .collect();
        if factors.iter().any(|f| *f != 1.0) {
            p.model = p.model.rescale_outputs(&factors);
        }
        p
    });
    let run = Run {
        config: &config,
        convs: job.convs,
        shapes: stack_shapes(&config.model, config.model.history),
        builders: builders(&normalizer)?,
        scales: scales.clone(),
        steps,
    };
    tracing::info!(
        model = %config.model.kind,
        maps = layouts.len(),
        train_windows = train_set.len(),
        validation_windows = val_set.len(),
        grid,
        ?scale,
        "training"
    );

    let ckpt = Checkpoint::new(job.checkpoint);
    let (mut model, mut optim, mut state) =
        start_or_resume(job, &ckpt, &config, parent.as_ref(), &device)?;
    let wall_before = state.wall_s;
    // The starting weights' validation loss under this run's loss: what fine-tuning must beat
    // for its epochs to be kept, and on record in the summary.
    let init = match (&parent, init_dir) {
        (Some(p), Some(dir)) => {
            let eval = run.evaluate(&p.model.valid(), &val_set, &valid_device(&device))?;
            tracing::info!(val_loss = format!("{:.4}", eval.total), from = %dir.display(), "initial weights");
            if state.epoch == 0 {
                state.best_val = eval.total;
            }
            Some(InitSummary {
                from: dir.display().to_string(),
                version: p.meta.version.clone(),
                val_loss: eval.total,
                training: p.meta.training.clone().map(Box::new),
            })
        }
        _ => None,
    };

    let meta = |summary: Option<TrainingSummary>, best_epoch: usize| ArtifactMeta {
        format: FORMAT_VERSION,
        name: config.model.kind.name().to_owned(),
        // A fine-tuned model's version extends its parent's.
        version: match &parent {
            Some(p) => format!("{}.tune{best_epoch}", p.meta.version),
            None => format!("1.0.0+seed{}.epoch{}", config.seed, best_epoch),
        },
        model: config.model.clone(),
        normalizer: normalizer.clone(),
        target_scale: scale,
        dt: DT,
        maps: data
            .trained
            .iter()
            .map(|&m| MapInfo::of(&layouts[m].id, &layouts[m]))
            .collect(),
        training: summary,
        max_curvature: job.max_curvature,
        step_scales: config.step_scales.then(|| scales.clone()),
    };
    let x1s = run.x1s(&device);
    let resume_at = job.resume.then_some(state.step);
    let log = RunLog::open(job.checkpoint, resume_at).map_err(|e| TrainError::Checkpoint {
        path: job.checkpoint.join("training.jsonl"),
        detail: e.to_string(),
    })?;
    let mut session = Session {
        ckpt: &ckpt,
        state,
        log,
        stages: StageTimes::default(),
        log_every: job.log_every.max(1),
        progress: job.progress,
        every: job.checkpoint_every,
        last_save: Instant::now(),
        stop: job.stop,
        wall_before,
        started,
    };
    let mut stopped = format!("max_epochs {} reached", config.max_epochs);
    while session.state.epoch < config.max_epochs {
        let epoch = session.state.epoch + 1;
        if session.state.batch == 0 {
            session.state.epoch_started_s = session.elapsed();
        }
        let (trained, end) =
            run.epoch(model, &mut optim, &train_set, &x1s, &mut session, &device)?;
        model = trained;
        if end == EpochEnd::Stopped {
            let state = &session.state;
            return Err(TrainError::Stopped {
                epoch,
                batch: state.batch,
                checkpoint: job.checkpoint.to_owned(),
            });
        }
        let valid = model.valid();
        let eval = run.evaluate(&valid, &val_set, &valid_device(&device))?;
        let elapsed = session.elapsed();
        let state = &mut session.state;
        let summary = EpochSummary {
            epoch,
            train_loss: state.epoch_loss / state.epoch_windows.max(1) as f64,
            val_loss: eval.total,
            val_recon: eval.recon,
            val_kl: eval.kl,
            wall_s: elapsed - state.epoch_started_s,
        };
        tracing::info!(
            epoch,
            train_loss = format!("{:.4}", summary.train_loss),
            val_loss = format!("{:.4}", eval.total),
            val_recon = format!("{:.4}", eval.recon),
            val_kl = format!("{:.4}", eval.kl),
            windows_per_s = format!(
                "{:.0}",
                state.train_samples as f64 / state.train_s.max(1e-9)
            ),
            "epoch done"
        );
        let line = Entry::Validation {
            epoch,
            step: state.step,
            windows: state.train_samples,
            train_loss: summary.train_loss,
            val_loss: eval.total,
            val_recon: eval.recon,
            val_kl: eval.kl,
            elapsed_s: elapsed,
        };
        state.history.push(summary);
        state.epoch = epoch;
        (state.batch, state.epoch_loss, state.epoch_windows) = (0, 0.0, 0);
        if eval.total < state.best_val - 1e-5 {
            state.best_val = eval.total;
            state.best_epoch = epoch;
            state.bad_epochs = 0;
            Artifact::save(&meta(None, epoch), valid, job.out)?;
        } else {
            state.bad_epochs += 1;
        }
        session.write_log(&line)?;
        session.save(&model, &optim)?;
        if session.state.bad_epochs >= config.patience {
            stopped = format!(
                "early stop: no better validation loss for {} epochs",
                config.patience
            );
            break;
        }
    }
    let (state, stages) = (session.state, session.stages);
    let summary = TrainingSummary {
        command: job.command.clone(),
        preset: job.preset.clone(),
        seed: config.seed,
        dataset: format!("{} ({})", job.dataset.display(), data.describe),
        train_windows: train_set.len(),
        validation_windows: val_set.len(),
        batch_size: config.batch_size,
        learning_rate: config.learning_rate,
        epochs_run: state.epoch,
        best_epoch: state.best_epoch,
        history: state.history.clone(),
        wall_s: wall_before + started.elapsed().as_secs_f64(),
        samples_per_s: state.train_samples as f64 / state.train_s.max(1e-9),
        backend: format!("{} (autodiff)", job.backend.name()),
        convolutions: Some(job.convs.name().into()),
        stages: Some(stages),
        stopped,
        init,
    };
    // The best weights are on disk; rewrite their metadata with the summary.
    if state.best_epoch == 0 {
        return Err(TrainError::Settings(format!(
            "no epoch improved on the initial weights' validation loss {:.4}; nothing written to {}",
            state.best_val,
            job.out.display()
        )));
    }
    let mut best = Artifact::read_meta(job.out)?;
    best.training = Some(summary.clone());
    best.version = meta(None, state.best_epoch).version;
    let weights = Artifact::load(job.out, &plain)?.model;
    Artifact::save(&best, weights, job.out)?;
    Ok(summary)
}

/// The run's data: every map's layout and episodes, the training and validation windows.
/// Sets `config`'s grid size from the maps (which must agree).
fn datasets(
    job: &TrainJob<'_>,
    config: &mut TrainConfig,
) -> Result<(TrainingData, WindowSet, WindowSet), TrainError> {
    let mut data = TrainingData::read(job, config.model.resolution_m)?;
    let grid = data.layouts[0].grid.cells;
    if let Some(l) = data.layouts.iter().find(|l| l.grid.cells != grid) {
        return Err(TrainError::Settings(format!(
            "map {} rasterises to {} cells a side, the first map to {grid}",
            l.id, l.grid.cells
        )));
    }
    config.model.grid_cells = grid;
    let spec = WindowSpec::new(config.model.history, config.model.horizon)
        .map_err(TrainError::Settings)?;
    let train_set = WindowSet::of_maps(
        std::mem::take(&mut data.train),
        spec,
        config.train_stride,
        config.train_limit,
    );
    let val_set = WindowSet::of_maps(
        std::mem::take(&mut data.validation),
        spec,
        config.val_stride,
        config.val_limit,
    );
    if train_set.is_empty() {
        return Err(TrainError::Empty("training"));
    }
    if val_set.is_empty() {
        return Err(TrainError::Empty("validation"));
    }
    Ok((data, train_set, val_set))
}

/// A fresh model and optimiser, or with `--resume` the checkpoint's (which must have been
/// written with the same settings, bar the epochs and the patience).
fn start_or_resume(
    job: &TrainJob<'_>,
    ckpt: &Checkpoint,
    config: &TrainConfig,
    parent: Option<&Artifact>,
    device: &Device,
) -> Result<(Maip, ModuleOptimizer, State), TrainError> {
    let model = match parent {
        Some(p) => p.model.clone(),
        None => config.model.init_seeded(device, config.seed),
    };
    let optim = AdamConfig::new()
        .with_grad_clipping(Some(GradientClippingConfig::Norm(config.grad_clip)))
        .init();
    let fresh = State::new(config);
    let Some(saved) = job.resume.then(|| ckpt.read_state()).transpose()?.flatten() else {
        return Ok((model, optim, fresh));
    };
    // Extending a run (more epochs, more patience) is what resuming is for; anything else
    // would silently mix two trainings.
    let same = TrainConfig {
        max_epochs: config.max_epochs,
        patience: config.patience,
        ..saved.config.clone()
    };
    if same != *config {
        return Err(TrainError::Checkpoint {
            path: job.checkpoint.to_owned(),
            detail: "it was written by a run with other settings; drop --resume or use \
                     another --checkpoint-dir"
                .into(),
        });
    }
    let model = ckpt.load_model(&saved, model)?;
    let optim = ckpt.load_optim(&saved, optim)?;
    tracing::info!(epoch = saved.epoch, batch = saved.batch, "resuming");
    let state = State {
        config: config.clone(),
        ..saved
    };
    Ok((model, optim, state))
}

/// The artifact a fine-tuning run starts from, on the training device; its network must be the
/// run's.
fn load_init(dir: &Path, config: &TrainConfig, device: &Device) -> Result<Artifact, TrainError> {
    let parent = Artifact::load(dir, device)?;
    if parent.meta.model != config.model {
        return Err(TrainError::Settings(format!(
            "--init {}: its network ({:?}) is not this run's ({:?})",
            dir.display(),
            parent.meta.model,
            config.model
        )));
    }
    Ok(parent)
}

/// What a run trains and validates on: the maps' layouts and, per split, each map's episodes.
struct TrainingData {
    layouts: Vec<crate::map::Layout>,
    train: Vec<(usize, Vec<crate::scene::Episode>)>,
    validation: Vec<(usize, Vec<crate::scene::Episode>)>,
    /// The maps trained on (indices into `layouts`), recorded in the artifact.
    trained: Vec<usize>,
    /// The data set in words, for the training summary.
    describe: String,
}

impl TrainingData {
    fn read(job: &TrainJob<'_>, resolution: f64) -> Result<Self, TrainError> {
        let root = job.dataset;
        if FamilyManifest::exists(root) {
            // Train maps' train seeds; validation maps' validation seeds. Test maps: never.
            let family = FamilyManifest::read(root)?;
            let (mut layouts, mut train, mut validation, mut trained) =
                (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let mut preset = String::new();
            for (group, split) in [
                (MapGroup::Train, Split::Train),
                (MapGroup::Validation, Split::Validation),
            ] {
                for m in family.in_group(group) {
                    let scenario = Scenario::load(Path::new(&m.scenario))
                        .map_err(|e| TrainError::Settings(format!("map {}: {e}", m.id)))?;
                    let (_, _, layout) = crate::map::load(&scenario, resolution)?;
                    let i = layouts.len();
                    layouts.push(layout);
                    let episodes = family.load(root, m, split)?;
                    preset = Manifest::read(&root.join(&m.dir))?.preset;
                    match group {
                        MapGroup::Train => {
                            trained.push(i);
                            train.push((i, episodes));
                        }
                        _ => validation.push((i, episodes)),
                    }
                }
            }
            let names = |g: MapGroup| {
                family
                    .in_group(g)
                    .map(|m| m.id.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let describe = format!(
                "family, preset {preset}: trained on {}; validated on {}",
                names(MapGroup::Train),
                names(MapGroup::Validation)
            );
            return Ok(Self {
                layouts,
                train,
                validation,
                trained,
                describe,
            });
        }
        let scenario = job.scenario.ok_or_else(|| {
            TrainError::Settings(format!(
                "{} is a single-map data set: name its scenario",
                root.display()
            ))
        })?;
        let manifest = Manifest::read(root)?;
        let (_, _, layout) = crate::map::load(scenario, resolution)?;
        Ok(Self {
            layouts: vec![layout],
            train: vec![(0, manifest.load_split(root, Split::Train)?)],
            validation: vec![(0, manifest.load_split(root, Split::Validation)?)],
            trained: vec![0],
            describe: format!(
                "scenario {}, preset {}, SUMO {}",
                manifest.scenario, manifest.preset, manifest.sumo_version
            ),
        })
    }
}

/// The plain device under an autodiff one (validation runs without the tape).
fn valid_device(device: &Device) -> Device {
    device.clone().inner()
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::module::{ModuleVisitor, Param, ParamId};
    use std::collections::BTreeMap;

    /// Every parameter's gradient, by id, as host values.
    fn gradients(model: &Maip, grads: &GradientsParams) -> BTreeMap<ParamId, Vec<f32>> {
        struct Collect<'g> {
            grads: &'g GradientsParams,
            out: BTreeMap<ParamId, Vec<f32>>,
        }
        impl ModuleVisitor for Collect<'_> {
            fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
                if let Some(g) = self.grads.get::<D>(param.id) {
                    self.out
                        .insert(param.id, g.into_data().try_to_vec::<f32>().unwrap());
                }
            }
        }
        let mut c = Collect {
            grads,
            out: BTreeMap::new(),
        };
        model.visit(&mut c);
        c.out
    }

    /// The bar of the training path: on one batch of recorded windows (the shipped
    /// intersection's example episode, the full 1 m grid), the loss and every parameter's
    /// gradient through the active cells of CNN1, CNN2 and CNN3 equal burn's dense autodiff
    /// within 1e-4 (relative to each tensor's largest gradient).
    #[test]
    fn the_active_path_has_the_dense_loss_and_gradients() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let scenario = Scenario::load(&root.join("scenarios/intersection")).unwrap();
        let (_, _, layout) = crate::map::load(&scenario, 1.0).unwrap();
        let episode = crate::dataset::format::read_episode(
            &root.join("scenarios/intersection/examples/seed-7001"),
        )
        .unwrap();
        let config =
            TrainConfig::new(ModelConfig::new().with_horizon(15)).with_censor_standing(true);
        let spec = WindowSpec::new(config.model.history, config.model.horizon).unwrap();
        let set = WindowSet::new(vec![episode], spec, 7, Some(48));
        assert!(set.len() >= 32, "{} windows", set.len());
        let builders = vec![
            FeatureBuilder::new(&layout, config.model.history, Normalizer::identity()).unwrap(),
        ];
        let steps = config.model.net_steps();
        let run = |convs| Run {
            config: &config,
            convs,
            shapes: stack_shapes(&config.model, config.model.history),
            builders: builders.clone(),
            scales: vec![TargetScale::IDENTITY; steps],
            steps,
        };
        let device = Device::flex().autodiff();
        let model = config.model.init_seeded(&device, 11);
        let chunk: Vec<usize> = (0..set.len()).collect();
        let pass = |convs| {
            let r = run(convs);
            let x1s = r.x1s(&device);
            let prepared = r.prepare(&set, &chunk, 0).unwrap();
            let n = prepared.batch.inputs.len();
            let mut rng = epoch_rng(1, 1, 1);
            let eps = normal(&mut rng, n, model.latent(), &device);
            let l = r.loss(&model, &x1s, prepared, eps, &device);
            let value = scalar(l.total.clone());
            let grads = GradientsParams::from_grads(l.total.backward(), &model);
            (value, gradients(&model, &grads))
        };
        // The batch has something to convolve: others in the masks, and every footprint.
        let prepared = run(ConvPath::Active).prepare(&set, &chunk, 0).unwrap();
        assert!(prepared.batch.inputs.x2.nonzeros() > 0);
        let [x2, x3] = prepared.plans.unwrap();
        for plan in [&x2, &x3] {
            let (active, all) = (plan.active_cells(), plan.all_cells());
            assert!(
                active[0] > 0 && active[0] < all[0] / 2,
                "{active:?} of {all:?}"
            );
        }
        let (dense_loss, dense) = pass(ConvPath::Dense);
        let (active_loss, active) = pass(ConvPath::Active);
        let e = ((active_loss - dense_loss) / dense_loss).abs();
        assert!(e <= 1e-4, "loss {active_loss} against {dense_loss}");
        assert_eq!(
            dense.keys().collect::<Vec<_>>(),
            active.keys().collect::<Vec<_>>()
        );
        assert!(
            dense.len() > 20,
            "{} parameters with gradients",
            dense.len()
        );
        let mut with_gradient = 0;
        for (id, d) in &dense {
            let a = &active[id];
            let scale = d.iter().fold(0f32, |m, v| m.max(v.abs()));
            with_gradient += usize::from(scale > 0.0);
            let worst = a.iter().zip(d).fold(0f32, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                worst <= 1e-4 * scale,
                "parameter {id}: gradients differ by {worst} (largest {scale})"
            );
        }
        // A unit dead for the whole batch has none; all but a few must have one.
        assert!(
            with_gradient + 2 >= dense.len(),
            "{with_gradient} of {}",
            dense.len()
        );
    }
}
