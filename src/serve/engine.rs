//! The transport-agnostic engine: admission, validation, rasterising, the model worker's
//! queue, deadlines, and the answer. HTTP and gRPC handlers are thin calls into it.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use burn::tensor::Device;
use rand::SeedableRng;
use rand::rngs::StdRng;
use tokio::sync::{Semaphore, oneshot, watch};

use maip_api::v1 as pb;

use super::admin::Admin;
use super::backlog::{Backlog, Budget, QueueBudget};
use super::error::{ServeError, quote};
use super::maps::store::MapStore;
use super::maps::{MapEntry, MapRegistry};
use super::validate::{self, Limits, MapRules};
use super::worker::{self, BatchConfig, Direct, Job, StaticCache};
use crate::features::{FeatureBuilder, FeatureError, InputFrame, Normalizer};
use crate::infer::{Convolutions, Convolver, Prepared};
use crate::model::Artifact;

/// The engine's knobs (the server's settings pass them on).
#[derive(Debug, Clone)]
pub struct EngineConfig {
    pub limits: Limits,
    /// Requests admitted at once (validating, rasterising, queued or running); more get
    /// RESOURCE_EXHAUSTED / 429 at once.
    pub max_concurrent_requests: usize,
    /// Jobs waiting for the model worker; more get RESOURCE_EXHAUSTED / 429.
    pub queue_capacity: usize,
    /// A request whose expected wait (the vehicles admitted ahead of it at the measured drain
    /// rate) exceeds its budget is refused at once with RESOURCE_EXHAUSTED / 429 (`super::backlog`:
    /// the long budget for bursts, the short one for a standing queue); `None`: no budget.
    pub queue_budget: Option<QueueBudget>,
    /// Niceness added to the rasterising and model threads (`super::priority`).
    pub compute_nice: u8,
    pub batch: BatchConfig,
    pub convolutions: Convolutions,
    /// Name of the backend, for `GetModelInfo`.
    pub backend: String,
    /// Maps whose static features the worker keeps (least recently used evicted).
    pub max_cached_maps: std::num::NonZeroUsize,
    /// The token admin calls need; `None`: administration is off.
    pub admin_token: Option<String>,
    /// Where registered maps are kept; `None`: in memory only.
    pub map_store: Option<std::path::PathBuf>,
    /// A registered net's size limit, uncompressed.
    pub max_net_bytes: usize,
}

struct Inner {
    maps: Arc<MapRegistry>,
    admin: Arc<Admin>,
    info: pb::GetModelInfoResponse,
    limits: Limits,
    /// What each request's feature builder takes from the model.
    inputs: InputSettings,
    /// Where requests are rasterised: one thread per core, so requests beyond that wait their
    /// turn instead of time-slicing with each other and with the model worker.
    rasterisers: rayon::ThreadPool,
    /// Where answers are built and encoded, at the rasterisers' priority: off the async
    /// threads, which under overload must answer refusals at once (a dense answer is ~430 KB
    /// of protobuf), and beside the rasterisers rather than queued behind them.
    answers: rayon::ThreadPool,
    /// Where CNN2's and CNN3's convolutions run: on the host as each request is rasterised,
    /// or in the worker's forward pass.
    convolver: Convolver,
    /// The whole pass on the rasterising thread, where the host computes the network
    /// ([`Direct`]); else the worker runs it.
    direct: Option<Arc<Direct>>,
    permits: Arc<Semaphore>,
    max_concurrent: usize,
    backlog: Arc<Backlog>,
    queue: std::sync::mpsc::SyncSender<Job>,
    ready: watch::Sender<bool>,
    /// True once shutdown has begun (readiness is also false while starting).
    stopping: watch::Sender<bool>,
    /// Seeds for requests that bring none.
    seeds: AtomicU64,
}

/// Cheap to clone: every transport holds one.
#[derive(Clone)]
pub struct Engine {
    inner: Arc<Inner>,
}

/// splitmix64: spreads consecutive counters into unrelated seeds.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A pool of `threads` threads named `{name}-{i}`, `nice` below the rest of the process. A
/// panic in one answers its request with an error (its reply is dropped), is logged as `what`
/// panicking, and leaves the pool running.
fn niced_pool(
    threads: usize,
    name: &'static str,
    nice: u8,
    what: &'static str,
) -> std::io::Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(move |i| format!("{name}-{i}"))
        .start_handler(move |_| super::priority::lower_this_thread(nice))
        .panic_handler(move |_| tracing::error!("{what} panicked"))
        .build()
        .map_err(std::io::Error::other)
}

/// Rasterises the vehicles of one request and prepares them for the forward pass (on the
/// host path CNN2 and CNN3 run here: [`Convolver::prepare`]). Called on the rasterising pool: a request of at least two
/// [`MIN_CHUNK`]s is split over its threads (each chunk draws the frames' shared X2 once more)
/// and joined in order, so a lone dense request's features take a fraction of the time, and
/// the model worker — one thread, shared by every request — is left only the part of the
/// network that batching shares.
fn build_in_parallel(
    fb: &FeatureBuilder<'_>,
    convolver: &Convolver,
    frames: &[crate::scene::Frame],
    ids: &[&str],
    threads: usize,
) -> Result<Prepared, FeatureError> {
    use rayon::prelude::*;
    let build = |ids: &[&str]| fb.build(frames, ids).map(|b| convolver.prepare(b));
    let chunks = threads.min(ids.len() / MIN_CHUNK).max(1);
    if chunks == 1 {
        return build(ids);
    }
    let per = ids.len().div_ceil(chunks);
    let parts: Vec<_> = ids.par_chunks(per).map(build).collect();
    let mut parts = parts.into_iter();
    let mut inputs = parts.next().expect("at least one chunk")?;
    for p in parts {
        inputs.extend(p?);
    }
    Ok(inputs)
}

/// The fewest vehicles worth a thread of their own.
const MIN_CHUNK: usize = 6;

fn feature_error(e: FeatureError) -> ServeError {
    match e {
        FeatureError::UnknownVehicle(id) => ServeError::invalid(
            "options.vehicleIds",
            format!("vehicle {} is not in the current frame", quote(&id)),
        ),
        FeatureError::DuplicateVehicle(id) => ServeError::invalid(
            "options.vehicleIds",
            format!("vehicle {} is listed twice", quote(&id)),
        ),
        FeatureError::NoFrames => ServeError::invalid("frames", "a scene needs at least one frame"),
        other => ServeError::Internal(other.to_string()),
    }
}

/// A validated request on its way to the model worker: rasterised on the pool, then queued
/// (or, [`Direct`], run and answered there).
struct PendingJob<T> {
    map: Arc<MapEntry>,
    frames: Arc<Vec<crate::scene::Frame>>,
    targets: Vec<String>,
    samples: usize,
    seed: u64,
    deadline: Option<Instant>,
    reply: Reply<T>,
    /// The request's span, for the stages that run on other threads.
    span: tracing::Span,
}

/// Where a request's result goes.
enum Reply<T> {
    /// The network's output, to be answered by the caller (the worker's path).
    Output(oneshot::Sender<Result<worker::Output, ServeError>>),
    /// The whole pass and the answer on the rasterising thread.
    Answer {
        direct: Arc<Direct>,
        plan: AnswerPlan<T>,
        tx: oneshot::Sender<Result<Answered<T>, ServeError>>,
    },
}

impl<T> Reply<T> {
    fn is_closed(&self) -> bool {
        match self {
            Self::Output(tx) => tx.is_closed(),
            Self::Answer { tx, .. } => tx.is_closed(),
        }
    }

    /// Answers with `e`.
    fn fail(self, e: ServeError) {
        match self {
            Self::Output(tx) => drop(tx.send(Err(e))),
            Self::Answer { tx, .. } => drop(tx.send(Err(e))),
        }
    }
}

/// What a request's feature builder takes from the model: T_h, X4's normaliser, the frame.
#[derive(Debug, Clone)]
struct InputSettings {
    history: usize,
    norm: Normalizer,
    frame: InputFrame,
}

impl InputSettings {
    fn builder<'l>(
        self,
        layout: &'l crate::map::Layout,
    ) -> Result<FeatureBuilder<'l>, FeatureError> {
        Ok(FeatureBuilder::new(layout, self.history, self.norm)?.with_frame(self.frame))
    }
}

impl<T> PendingJob<T> {
    /// Runs on the rasterising pool: builds the request's inputs and queues them for the
    /// worker, or runs the pass and builds the answer here ([`Reply::Answer`]), or answers
    /// why not.
    fn rasterise_and_queue(
        self,
        inputs: InputSettings,
        convolver: &Convolver,
        threads: usize,
        queue: &std::sync::mpsc::SyncSender<Job>,
        backlog: &Backlog,
    ) {
        if self.reply.is_closed() {
            return; // the caller has gone
        }
        if self.deadline.is_some_and(|d| d <= Instant::now()) {
            self.reply.fail(ServeError::DeadlineExceeded);
            return;
        }
        let started = Instant::now();
        let features_span =
            tracing::info_span!(parent: &self.span, "features", vehicles = self.targets.len())
                .entered();
        let built = inputs.builder(&self.map.layout).and_then(|fb| {
            let ids: Vec<&str> = self.targets.iter().map(String::as_str).collect();
            build_in_parallel(&fb, convolver, &self.frames, &ids, threads)
        });
        let inputs = match built {
            Ok(inputs) => inputs,
            Err(e) => {
                self.reply.fail(feature_error(e));
                return;
            }
        };
        let features = started.elapsed();
        drop(features_span);
        metrics::histogram!("maip_features_duration_seconds").record(features.as_secs_f64());
        let tx = match self.reply {
            Reply::Output(tx) => tx,
            Reply::Answer { direct, plan, tx } => {
                let vehicles = inputs.len();
                let out = tracing::info_span!(parent: &self.span, "forward", map = %self.map.id, batch_vehicles = vehicles, samples = self.samples)
                    .in_scope(|| direct.run(&self.map, inputs, self.samples, self.seed, features));
                // One stage: the pool's threads drain requests at their whole time per vehicle.
                backlog.rasterised(started.elapsed(), vehicles);
                let answer = tracing::info_span!(parent: &self.span, "answer", vehicles)
                    .in_scope(|| out.and_then(|out| plan.build(out)));
                let _ = tx.send(answer);
                return;
            }
        };
        backlog.rasterised(features, inputs.len());
        let job = Job {
            map: self.map,
            inputs,
            samples: self.samples,
            rng: StdRng::seed_from_u64(self.seed),
            deadline: self.deadline,
            features,
            enqueued: Instant::now(),
            reply: tx,
            queued: tracing::info_span!(parent: &self.span, "queue"),
            span: self.span,
        };
        match queue.try_send(job) {
            Ok(()) => metrics::gauge!("maip_queue_depth").increment(1.0),
            Err(std::sync::mpsc::TrySendError::Full(job)) => {
                metrics::counter!("maip_rejected_total", "reason" => "queue").increment(1);
                let _ = job.reply.send(Err(ServeError::overloaded(
                    "the model queue is full; retry later",
                    backlog.retry_slot(backlog.expected_wait()),
                )));
            }
            Err(std::sync::mpsc::TrySendError::Disconnected(job)) => {
                let _ = job.reply.send(Err(ServeError::Unavailable(
                    "the model worker has stopped".into(),
                )));
            }
        }
    }
}

impl Engine {
    /// Starts the model worker on `device`, after restoring the map store's maps beside
    /// `maps`; the engine is ready once the static features of the maps (as many as the cache
    /// holds) are cached (watch [`Engine::readiness`]).
    pub fn start(
        artifact: Artifact,
        device: Device,
        maps: MapRegistry,
        config: EngineConfig,
    ) -> std::io::Result<Self> {
        let meta = &artifact.meta;
        let store = config
            .map_store
            .as_deref()
            .map(MapStore::open)
            .transpose()
            .map_err(std::io::Error::other)?;
        let admin = Admin::new(
            config.admin_token.clone(),
            store,
            meta.clone(),
            config.max_net_bytes,
        );
        let restored = admin.sync(&maps).map_err(std::io::Error::other)?;
        if restored.added > 0 {
            tracing::info!(
                maps = restored.added,
                "registered maps restored from the store"
            );
        }
        let info = pb::GetModelInfoResponse {
            name: meta.model.kind.name().to_owned(),
            version: meta.version.clone(),
            history_frames: meta.model.history as u32,
            horizon_frames: meta.model.horizon as u32,
            dt: meta.dt,
            maps: Vec::new(),
            default_samples: config.limits.default_samples,
            max_samples: config.limits.max_samples,
            backend: config.backend.clone(),
            host_simd: crate::model::simd::Simd::selected().name().to_owned(),
        };
        let inputs = InputSettings {
            history: meta.model.history,
            norm: meta.normalizer.clone(),
            frame: meta.model.frame(),
        };
        let limits = Limits {
            history: meta.model.history,
            ..config.limits
        };
        let (ready, _) = watch::channel(false);
        let on_ready = {
            let ready = ready.clone();
            move || {
                ready.send_replace(true);
                metrics::gauge!("maip_ready").set(1.0);
            }
        };
        // Built here, once, before the worker starts: readiness includes them.
        let convolver = Convolver::new(&artifact, config.convolutions);
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let rasterisers = niced_pool(threads, "maip-features", config.compute_nice, "rasterising")?;
        // At the compute threads' niceness, not less: at nice 5 the refusals' p99 under 3×
        // overload was 4.7 / 5.1 ms, at 0 5.7 / 5.8 (docs/service.md, "Overload").
        let answers = niced_pool(
            threads,
            "maip-answer",
            config.compute_nice,
            "building an answer",
        )?;
        let artifact = Arc::new(artifact);
        let cache = StaticCache::shared(config.max_cached_maps);
        let direct = Direct::new(
            artifact.clone(),
            device.clone(),
            convolver.clone(),
            cache.clone(),
        )
        .map(Arc::new);
        tracing::info!(
            forward_pass = if direct.is_some() {
                "on the rasterising threads"
            } else {
                "batched on the model worker"
            },
            "where requests run the network"
        );
        let (queue, _worker) = worker::spawn(
            artifact,
            device,
            maps.entries(),
            config.batch,
            convolver.clone(),
            config.queue_capacity,
            cache,
            config.compute_nice,
            on_ready,
        )?;
        let start = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as u64);
        Ok(Self {
            inner: Arc::new(Inner {
                maps: Arc::new(maps),
                admin: Arc::new(admin),
                info,
                limits,
                inputs,
                rasterisers,
                answers,
                convolver,
                direct,
                permits: Arc::new(Semaphore::new(config.max_concurrent_requests)),
                max_concurrent: config.max_concurrent_requests,
                backlog: Backlog::new(threads, config.queue_budget),
                queue,
                ready,
                stopping: watch::channel(false).0,
                seeds: AtomicU64::new(mix(start)),
            }),
        })
    }

    pub fn model_info(&self) -> pb::GetModelInfoResponse {
        pb::GetModelInfoResponse {
            maps: self.inner.maps.ids(),
            ..self.inner.info.clone()
        }
    }

    /// The admin token's check, for the transports.
    pub fn authorize(&self, authorization: Option<&[u8]>) -> Result<(), ServeError> {
        self.inner.admin.authorize(authorization)
    }

    /// Registers or replaces a map (the caller has been authorised).
    pub async fn register_map(
        &self,
        req: pb::RegisterMapRequest,
    ) -> Result<pb::RegisterMapResponse, ServeError> {
        self.inner.admin.register(&self.inner.maps, req).await
    }

    /// Applies what changed in the map store since it was last read (another replica's
    /// registrations, on a shared store).
    pub async fn rescan_store(&self) -> Result<super::admin::Synced, ServeError> {
        self.inner
            .admin
            .rescan(&self.inner.maps)
            .await
            .map_err(|e| ServeError::Unavailable(e.to_string()))
    }

    /// Deletes a registered map (the caller has been authorised).
    pub async fn delete_map(&self, id: &str) -> Result<pb::DeleteMapResponse, ServeError> {
        self.inner.admin.delete(&self.inner.maps, id).await
    }

    pub fn maps(&self) -> pb::ListMapsResponse {
        pb::ListMapsResponse {
            maps: self.inner.maps.infos(),
        }
    }

    /// The geometry of the served map `id`.
    pub fn map_geometry(&self, id: &str) -> Result<pb::MapGeometry, ServeError> {
        let map = self.inner.maps.get(id)?;
        Ok(super::maps::geometry::of(&map.layout, map.info()))
    }

    pub fn examples(&self) -> pb::ListExamplesResponse {
        self.inner.maps.examples()
    }

    pub fn example(&self, id: &str) -> Result<Arc<pb::Example>, ServeError> {
        self.inner.maps.example(id)
    }

    /// The served map `id`, or NOT_FOUND naming the served ones.
    pub fn map(&self, id: &str) -> Result<Arc<MapEntry>, ServeError> {
        self.inner.maps.get(id)
    }

    pub fn limits(&self) -> &Limits {
        &self.inner.limits
    }

    /// True once the model is loaded and every map's static features are cached, false again
    /// once shutdown begins.
    pub fn readiness(&self) -> watch::Receiver<bool> {
        self.inner.ready.subscribe()
    }

    pub fn is_ready(&self) -> bool {
        *self.inner.ready.borrow()
    }

    /// Readiness goes false: load balancers stop sending; admitted requests still finish.
    pub fn begin_shutdown(&self) {
        self.inner.stopping.send_replace(true);
        self.inner.ready.send_replace(false);
        metrics::gauge!("maip_ready").set(0.0);
    }

    /// Resolves once shutdown has begun.
    pub async fn stopping(&self) {
        let mut rx = self.inner.stopping.subscribe();
        let _ = rx.wait_for(|s| *s).await;
    }

    /// Waits until the engine is ready, at most `timeout`.
    pub async fn wait_ready(&self, timeout: Duration) -> bool {
        let mut rx = self.readiness();
        tokio::time::timeout(timeout, rx.wait_for(|r| *r))
            .await
            .is_ok_and(|r| r.is_ok())
    }

    /// What is admitted and not answered, and how fast it drains.
    pub fn backlog(&self) -> &Arc<Backlog> {
        &self.inner.backlog
    }

    /// Requests admitted and not yet answered.
    pub fn in_flight(&self) -> usize {
        self.inner.max_concurrent - self.inner.permits.available_permits()
    }

    /// Refuses a request whose expected wait behind the admitted work — the vehicles ahead at
    /// the measured drain rate — is over its queue-time budget (`super::backlog`) or the time
    /// left to `deadline`. It needs nothing of the request, so the transports call it before
    /// they decode a prediction's message (a refusal then costs no decoding), and
    /// [`Engine::predict`] again before its work.
    pub fn check_wait(&self, deadline: Option<Instant>) -> Result<(), ServeError> {
        let backlog = &self.inner.backlog;
        let wait = backlog.expected_wait();
        let left = deadline.map(|d| d.saturating_duration_since(Instant::now()));
        let (budget, what) = match (backlog.budget(), left) {
            (Some(b), Some(l)) if l < b.limit() => (l, None),
            (Some(b), _) => (b.limit(), Some(b)),
            (None, Some(l)) => (l, None),
            (None, None) => return Ok(()),
        };
        if wait <= budget {
            return Ok(());
        }
        let mut hint = wait - budget;
        let what = match what {
            None => "time left to the deadline",
            Some(b) => {
                // Other refused clients were told to come back before this one.
                hint = backlog.retry_slot(hint);
                // Only the budget's refusals, not a short deadline's, mark an overload.
                backlog.refused();
                match b {
                    Budget::Burst(_) => "queue-time budget",
                    Budget::Standing(_) => "queue-time budget while the server is refusing",
                }
            }
        };
        metrics::counter!("maip_rejected_total", "reason" => "queue_time").increment(1);
        Err(ServeError::overloaded(
            format!(
                "the expected wait, {:.1} ms for the {} vehicles ahead, exceeds the {what} \
                 ({:.1} ms); retry later",
                ms(wait),
                backlog.vehicles(),
                ms(budget)
            ),
            hint,
        ))
    }

    /// K sampled futures for every requested vehicle of the scene. `deadline`: answer
    /// DEADLINE_EXCEEDED rather than later than this.
    pub async fn predict(
        &self,
        req: pb::PredictRequest,
        deadline: Option<Instant>,
    ) -> Result<pb::PredictResponse, ServeError> {
        Ok(self.predict_as(req, deadline, |a| a).await?.answer)
    }

    /// [`Engine::predict`], the answer handed to `encode` on the answer pool (the transports
    /// encode it there, so that their own threads only copy bytes).
    pub async fn predict_as<T: Send + 'static>(
        &self,
        req: pb::PredictRequest,
        deadline: Option<Instant>,
        encode: fn(pb::PredictResponse) -> T,
    ) -> Result<Answered<T>, ServeError> {
        let started = Instant::now();
        let permit = self.permit()?;
        let map = self.inner.maps.get(&req.map_id)?;
        let scene = tracing::info_span!("validate", map = %map.id)
            .in_scope(|| validate::scene(&req, &MapRules::of(&map), &self.inner.limits))?;
        if !scene.outside.is_empty() {
            metrics::counter!("maip_vehicles_outside_map_total")
                .increment(scene.outside.len() as u64);
        }
        if scene.targets.is_empty() {
            // Every vehicle is off the map: nothing for the network.
            return Ok(Answered::of(
                pb::PredictResponse {
                    map_id: req.map_id,
                    model_version: self.inner.info.version.clone(),
                    timestamp: scene.timestamp,
                    vehicles: Vec::new(),
                    timings: Some(pb::Timings {
                        total_ms: ms(started.elapsed()),
                        ..Default::default()
                    }),
                    map_version: map.version.clone(),
                    vehicles_outside_map: scene.outside,
                },
                encode,
            ));
        }
        // Overload by latency, before any work (the transports asked once before decoding;
        // the backlog may have grown since, and now the deadline is known).
        self.check_wait(deadline)?;
        let backlog = &self.inner.backlog;
        let _place = backlog.admit(scene.targets.len());
        let seed = scene
            .seed
            .unwrap_or_else(|| mix(self.inner.seeds.fetch_add(1, Ordering::Relaxed)));
        let plan = AnswerPlan {
            frames: Arc::new(scene.frames),
            targets: scene.targets,
            shape: scene.shape,
            history: self.inner.limits.history,
            map_id: req.map_id,
            map_version: map.version.clone(),
            model_version: self.inner.info.version.clone(),
            timestamp: scene.timestamp,
            outside: scene.outside,
            started,
            encode,
        };
        let waiting = self.submit(map, plan, scene.samples, seed, deadline);
        let answered = self.answered(waiting, deadline).await?;
        backlog.held(started.elapsed());
        drop(permit);
        Ok(answered)
    }

    /// A place among the concurrent requests, or RESOURCE_EXHAUSTED with a retry hint.
    fn permit(&self) -> Result<tokio::sync::OwnedSemaphorePermit, ServeError> {
        self.inner.permits.clone().try_acquire_owned().map_err(|_| {
            metrics::counter!("maip_rejected_total", "reason" => "concurrency").increment(1);
            ServeError::overloaded(
                "the server is at its limit of concurrent requests; retry later",
                self.inner
                    .backlog
                    .retry_slot(self.inner.backlog.place_wait(self.inner.max_concurrent)),
            )
        })
    }

    /// Puts a validated scene (its frames and targets in `plan`) on the rasterising pool:
    /// what the request then waits for.
    fn submit<T: Send + 'static>(
        &self,
        map: Arc<MapEntry>,
        plan: AnswerPlan<T>,
        samples: usize,
        seed: u64,
        deadline: Option<Instant>,
    ) -> Waiting<T> {
        // Rasterising is CPU work: off the async threads, in parallel with the model worker.
        // The rasterising thread hands the job to the worker itself, so a request reaches the
        // queue without a trip back through the async threads (which, busy or parked, held a
        // job ~0.4 ms on average in a `perf sched` trace of the batched closed loop); where the
        // host computes the whole network it runs the pass and builds the answer too
        // ([`Direct`]). Every failure on the way comes back on the same reply channel.
        let (frames, targets) = (plan.frames.clone(), plan.targets.clone());
        let (reply, waiting) = match &self.inner.direct {
            Some(direct) => {
                let (tx, rx) = oneshot::channel();
                let reply = Reply::Answer {
                    direct: direct.clone(),
                    plan,
                    tx,
                };
                (reply, Waiting::Answer(rx))
            }
            None => {
                let (tx, rx) = oneshot::channel();
                (Reply::Output(tx), Waiting::Output(rx, plan))
            }
        };
        let job = PendingJob {
            map,
            frames,
            targets,
            samples,
            seed,
            deadline,
            reply,
            span: tracing::Span::current(),
        };
        let inputs = self.inner.inputs.clone();
        let convolver = self.inner.convolver.clone();
        let threads = self.inner.rasterisers.current_num_threads();
        let queue = self.inner.queue.clone();
        let pool_backlog = self.inner.backlog.clone();
        self.inner.rasterisers.spawn(move || {
            job.rasterise_and_queue(inputs, &convolver, threads, &queue, &pool_backlog)
        });
        waiting
    }

    /// The answer `waiting` leads to, built on the answer pool where the model worker gave
    /// only the output; DEADLINE_EXCEEDED once `deadline` passes.
    async fn answered<T: Send + 'static>(
        &self,
        waiting: Waiting<T>,
        deadline: Option<Instant>,
    ) -> Result<Answered<T>, ServeError> {
        let backlog = &self.inner.backlog;
        // Requests beyond the pool's threads wait for one: the deadline holds there too (and
        // a request given up on is skipped when its turn comes).
        let dropped = || {
            ServeError::Internal("the request was dropped while rasterising or in the model".into())
        };
        let answered = match waiting {
            Waiting::Answer(rx) => within(deadline, rx).await?.map_err(|_| dropped())??,
            Waiting::Output(rx, plan) => {
                let out = within(deadline, rx).await?.map_err(|_| dropped())??;
                backlog.inferred(out.inference, out.batch_vehicles);
                // The answer — positions integrated, statistics over the samples, the message
                // and its encoding, and freeing the message's many buffers — on the answer pool.
                let span = tracing::info_span!("answer", vehicles = plan.targets.len());
                let (tx, rx) = oneshot::channel();
                self.inner.answers.spawn(move || {
                    let _entered = span.entered();
                    let _ = tx.send(plan.build(out));
                });
                // The deadline holds here too: the pool's threads yield to everything else.
                within(deadline, rx).await?.map_err(|_| {
                    ServeError::Internal("the answer was dropped while it was built".into())
                })??
            }
        };
        Ok(answered)
    }
}

/// `rx`'s value, or DEADLINE_EXCEEDED once `deadline` passes.
async fn within<F: std::future::Future>(
    deadline: Option<Instant>,
    rx: F,
) -> Result<F::Output, ServeError> {
    match deadline {
        Some(d) => tokio::time::timeout_at(d.into(), rx)
            .await
            .map_err(|_| ServeError::DeadlineExceeded),
        None => Ok(rx.await),
    }
}

/// What a request waits for: its answer, or (from the model worker) the output to build it
/// from.
enum Waiting<T> {
    Answer(oneshot::Receiver<Result<Answered<T>, ServeError>>),
    Output(
        oneshot::Receiver<Result<worker::Output, ServeError>>,
        AnswerPlan<T>,
    ),
}

/// Everything a request's answer takes besides the network's output.
struct AnswerPlan<T> {
    frames: Arc<Vec<crate::scene::Frame>>,
    targets: Vec<String>,
    shape: super::response::Shape,
    history: usize,
    map_id: String,
    map_version: String,
    model_version: String,
    timestamp: f64,
    outside: Vec<String>,
    started: Instant,
    encode: fn(pb::PredictResponse) -> T,
}

impl<T> AnswerPlan<T> {
    /// The answer from `out`, encoded.
    fn build(self, out: worker::Output) -> Result<Answered<T>, ServeError> {
        metrics::histogram!("maip_queue_duration_seconds").record(out.queue.as_secs_f64());
        let vehicles = super::response::vehicles(
            &self.frames,
            &self.targets,
            &out.prediction,
            self.history,
            self.shape,
        )
        .map_err(|e| ServeError::Internal(e.to_string()))?;
        let timings = pb::Timings {
            queue_ms: ms(out.queue),
            inference_ms: ms(out.inference),
            features_ms: ms(out.features),
            total_ms: ms(self.started.elapsed()),
            batch_vehicles: out.batch_vehicles as u32,
        };
        Ok(Answered::of(
            pb::PredictResponse {
                map_id: self.map_id,
                model_version: self.model_version,
                timestamp: self.timestamp,
                vehicles,
                timings: Some(timings),
                map_version: self.map_version,
                vehicles_outside_map: self.outside,
            },
            self.encode,
        ))
    }
}

/// An answer as a transport encoded it, with what the log and the transports' headers say of it.
#[derive(Debug, Clone)]
pub struct Answered<T> {
    pub answer: T,
    pub map_id: String,
    pub vehicles: usize,
    pub timings: pb::Timings,
}

impl<T, E> Answered<Result<T, E>> {
    /// An encoding that may have failed, as the failure or the answer.
    pub fn transpose(self) -> Result<Answered<T>, E> {
        Ok(Answered {
            answer: self.answer?,
            map_id: self.map_id,
            vehicles: self.vehicles,
            timings: self.timings,
        })
    }
}

impl<T> Answered<T> {
    fn of(answer: pb::PredictResponse, encode: fn(pb::PredictResponse) -> T) -> Self {
        let (map_id, vehicles) = (answer.map_id.clone(), answer.vehicles.len());
        let timings = answer.timings.unwrap_or_default();
        Self {
            answer: encode(answer),
            map_id,
            vehicles,
            timings,
        }
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
