//! The model worker: one thread owns the network and the batch loop. Requests arrive as
//! rasterised [`Job`]s on a bounded channel; the worker takes what is queued (up to
//! `max_batch_vehicles`, waiting at most `max_queue_delay` for more), runs every vehicle of the
//! same map and K through one forward pass, and answers each job on its oneshot channel.
//! Jobs whose caller has gone are skipped; jobs past their deadline are answered as such.
//!
//! Where the host computes the whole network ([`Direct`]) requests skip the worker: each runs
//! its forward pass on the thread that prepared it.

use std::panic::AssertUnwindSafe;
use std::sync::mpsc::{Receiver, SyncSender};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use burn::tensor::Device;
use rand::rngs::StdRng;
use tokio::sync::oneshot;

use super::error::ServeError;
use super::maps::MapEntry;
use crate::features::FeatureBuilder;
use crate::infer::{Convolver, FromRng, PerPart, Prediction, Prepared, Sampler};
use crate::model::{Artifact, StaticFeatures};

/// One request's vehicles, ready for the network.
pub struct Job {
    pub map: Arc<MapEntry>,
    /// With host convolutions CNN2 and CNN3 have already run (on the rasterising thread).
    pub inputs: Prepared,
    /// K.
    pub samples: usize,
    /// This request's own noise, so a seeded request is reproducible however it is batched.
    pub rng: StdRng,
    pub deadline: Option<Instant>,
    /// How long rasterising (and the host convolutions) took, reported in the answer.
    pub features: Duration,
    pub enqueued: Instant,
    pub reply: oneshot::Sender<Result<Output, ServeError>>,
    /// The request's span: the parent of its `forward` span.
    pub span: tracing::Span,
    /// Its `queue` span, open from the queue until the worker takes the job.
    pub queued: tracing::Span,
}

/// What the worker answers a job with.
#[derive(Debug)]
pub struct Output {
    /// `[B, K, T_p]` for this job's vehicles only.
    pub prediction: Prediction,
    pub queue: Duration,
    pub inference: Duration,
    /// The job's rasterising time, passed through.
    pub features: Duration,
    /// Vehicles in the forward pass this job shared.
    pub batch_vehicles: usize,
    /// Whether the pass ran on the model worker (else on the preparing thread: [`Direct`]).
    pub on_worker: bool,
}

#[derive(Debug, Clone, Copy)]
pub struct BatchConfig {
    pub max_batch_vehicles: usize,
    /// How long to wait for more work once a job is in hand (0: take only what is queued).
    pub max_queue_delay: Duration,
}

/// The network on its device. The dynamic branches' convolutions are part of the pass for
/// jobs prepared with rasters, done already for jobs prepared on the host ([`Prepared`]).
struct Forward {
    artifact: Arc<Artifact>,
    device: Device,
    /// The engine's, which prepared every job.
    convolver: Convolver,
}

/// Each map's static branch (CNN1 → FC1), computed once per map version and kept for the
/// `capacity` most recently used: a server with many registered maps holds a bounded number,
/// and rebuilds an evicted one when a request for it comes (a miss: one CNN1 pass).
pub struct StaticCache {
    /// By map version (the X1 fingerprint): the features depend on X1 alone, so a replaced
    /// map that rasterises the same keeps them, and one that does not cannot be served stale.
    features: lru::LruCache<String, StaticFeatures>,
}

/// The cache's size and its bytes, as gauges.
fn cache_gauges(cache: &lru::LruCache<String, StaticFeatures>) {
    let bytes: usize = cache.iter().map(|(_, f)| f.bytes()).sum();
    metrics::gauge!("maip_static_cache_maps").set(cache.len() as f64);
    metrics::gauge!("maip_static_cache_bytes").set(bytes as f64);
}

impl StaticCache {
    /// Shared by the worker and the preparing threads ([`Direct`]).
    pub fn shared(capacity: std::num::NonZeroUsize) -> Arc<Mutex<Self>> {
        Arc::new(Mutex::new(Self {
            features: lru::LruCache::new(capacity),
        }))
    }

    fn get(&mut self, artifact: &Artifact, map: &MapEntry, device: &Device) -> &StaticFeatures {
        if self.features.contains(&map.version) {
            metrics::counter!("maip_static_cache_hits_total", "map" => map.id.clone()).increment(1);
        } else {
            metrics::counter!("maip_static_cache_misses_total", "map" => map.id.clone())
                .increment(1);
            self.build(artifact, map, device);
        }
        self.features
            .get(&map.version)
            .expect("present: found or just built")
    }

    /// Computes `map`'s features and caches them, evicting the least recently used if full.
    fn build(&mut self, artifact: &Artifact, map: &MapEntry, device: &Device) {
        let started = Instant::now();
        let features = static_features(artifact, map, device);
        metrics::histogram!("maip_static_build_duration_seconds")
            .record(started.elapsed().as_secs_f64());
        if let Some((old, _)) = self.features.push(map.version.clone(), features)
            && old != map.version
        {
            metrics::counter!("maip_static_cache_evictions_total").increment(1);
        }
        cache_gauges(&self.features);
    }
}

/// A map's static features, computed afresh.
pub fn static_features(artifact: &Artifact, map: &MapEntry, device: &Device) -> StaticFeatures {
    let fb = FeatureBuilder::new(
        &map.layout,
        artifact.meta.model.history,
        artifact.meta.normalizer.clone(),
    )
    .expect("the artifact's normaliser was checked on load");
    artifact.model.static_features(fb.x1_tensor(device))
}

/// Starts the worker thread. It caches the static features of `maps` first (as many as the
/// cache holds), then calls `on_ready`; it ends when every sender is gone. Jobs come prepared
/// by `convolver`. The thread runs `nice` below the others (`super::priority`).
#[allow(clippy::too_many_arguments)]
pub fn spawn(
    artifact: Arc<Artifact>,
    device: Device,
    maps: Vec<Arc<MapEntry>>,
    config: BatchConfig,
    convolver: Convolver,
    queue_capacity: usize,
    cache: Arc<Mutex<StaticCache>>,
    nice: u8,
    on_ready: impl FnOnce() + Send + 'static,
) -> std::io::Result<(SyncSender<Job>, std::thread::JoinHandle<()>)> {
    let (tx, rx) = std::sync::mpsc::sync_channel::<Job>(queue_capacity);
    let handle = std::thread::Builder::new()
        .name("maip-model".into())
        .spawn(move || {
            // Before any thread of its own (the ops pool, burn's): they inherit it.
            super::priority::lower_this_thread(nice);
            {
                let mut cache = lock(&cache);
                let capacity = cache.features.cap().get();
                for m in maps.iter().take(capacity) {
                    cache.build(&artifact, m, &device);
                    tracing::info!(map = %m.id, version = %m.version, "static features cached");
                }
                cache_gauges(&cache.features);
            }
            // With CNN2 and CNN3 done on the host the pass is small ops only; burn's dense
            // convolutions are work worth both cores: they keep rayon's pool.
            let pool = convolver.on_host().then(ops_pool).flatten();
            let net = Forward {
                artifact,
                device,
                convolver,
            };
            on_ready();
            let work = move || run(&net, &cache, &rx, config);
            match pool {
                Some(pool) => pool.install(work),
                None => work(),
            }
            tracing::info!("model worker stopped");
        })?;
    Ok((tx, handle))
}

/// A pool of one thread for the network's ops. burn's CPU backends split even tiny ops over
/// rayon's global pool, whose idle threads spin in sched_yield between them: on two cores
/// they took the cycles the forward pass and the rasterising threads need (most of a
/// 6-vehicle request's time in a profile). Inside this pool those ops run inline, with nothing
/// spinning.
fn ops_pool() -> Option<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .thread_name(|_| "maip-model-ops".into())
        .build()
        .inspect_err(|e| tracing::warn!(error = %e, "no pool of its own for the network"))
        .ok()
}

/// The cache, whatever a thread that panicked while holding it left (entries are inserted
/// whole).
fn lock(cache: &Mutex<StaticCache>) -> std::sync::MutexGuard<'_, StaticCache> {
    cache.lock().unwrap_or_else(|e| e.into_inner())
}

fn run(net: &Forward, cache: &Mutex<StaticCache>, rx: &Receiver<Job>, c: BatchConfig) {
    let mut held: Option<Job> = None;
    loop {
        let first = match held.take() {
            Some(j) => j,
            None => match rx.recv() {
                Ok(j) => j,
                Err(_) => return,
            },
        };
        let mut vehicles = first.inputs.len();
        let mut jobs = vec![first];
        let until = Instant::now() + c.max_queue_delay;
        while vehicles < c.max_batch_vehicles {
            let next = if c.max_queue_delay.is_zero() {
                rx.try_recv().ok()
            } else {
                rx.recv_timeout(until.saturating_duration_since(Instant::now()))
                    .ok()
            };
            let Some(j) = next else { break };
            if vehicles + j.inputs.len() > c.max_batch_vehicles {
                // Full: it leads the next batch.
                held = Some(j);
                break;
            }
            vehicles += j.inputs.len();
            jobs.push(j);
        }
        metrics::gauge!("maip_queue_depth").decrement(jobs.len() as f64);
        serve(net, cache, jobs);
    }
}

fn serve(net: &Forward, cache: &Mutex<StaticCache>, jobs: Vec<Job>) {
    let now = Instant::now();
    let mut live = Vec::with_capacity(jobs.len());
    for mut j in jobs {
        // Out of the queue: its span ends here.
        drop(std::mem::replace(&mut j.queued, tracing::Span::none()));
        if j.reply.is_closed() {
            metrics::counter!("maip_skipped_total", "reason" => "caller_gone").increment(1);
        } else if j.deadline.is_some_and(|d| d <= now) {
            metrics::counter!("maip_skipped_total", "reason" => "deadline").increment(1);
            let _ = j.reply.send(Err(ServeError::DeadlineExceeded));
        } else {
            live.push(j);
        }
    }
    // One forward pass per (map, K).
    let mut groups: Vec<Vec<Job>> = Vec::new();
    for j in live {
        match groups
            .iter_mut()
            .find(|g| g[0].map.version == j.map.version && g[0].samples == j.samples)
        {
            Some(g) => g.push(j),
            None => groups.push(vec![j]),
        }
    }
    for group in groups {
        run_group(net, cache, group);
    }
}

fn run_group(net: &Forward, cache: &Mutex<StaticCache>, mut group: Vec<Job>) {
    let started = Instant::now();
    let (map, k) = (group[0].map.clone(), group[0].samples);
    let sizes: Vec<usize> = group.iter().map(|j| j.inputs.len()).collect();
    let total: usize = sizes.iter().sum();
    // One pass serves every request of the group: each gets a `forward` span for it, open
    // for the pass's length (a span has one parent, and the pass has several requests).
    let _forward: Vec<tracing::Span> = group
        .iter()
        .map(|j| {
            tracing::info_span!(parent: &j.span, "forward", map = %map.id, batch_vehicles = total, samples = k)
        })
        .collect();
    let mut inputs = std::mem::take(&mut group[0].inputs);
    for j in &mut group[1..] {
        inputs.extend(std::mem::take(&mut j.inputs));
    }
    let result = {
        let st = lock(cache).get(&net.artifact, &map, &net.device).clone();
        let mut noise = PerPart {
            parts: group
                .iter_mut()
                .map(|j| &mut j.rng)
                .zip(sizes.iter().copied())
                .collect(),
        };
        // A panic inside the network must not take the worker (and every later request) down.
        std::panic::catch_unwind(AssertUnwindSafe(|| {
            Sampler::new(&net.artifact, net.convolver.clone()).sample_prepared(
                &st,
                inputs,
                k,
                &mut noise,
                &net.device,
            )
        }))
    };
    let inference = started.elapsed();
    metrics::histogram!("maip_inference_duration_seconds").record(inference.as_secs_f64());
    metrics::histogram!("maip_batch_vehicles").record(total as f64);
    let prediction = match result {
        Ok(p) => p,
        Err(_) => {
            tracing::error!(vehicles = total, "the forward pass panicked");
            for j in group {
                let _ = j
                    .reply
                    .send(Err(ServeError::Internal("the forward pass failed".into())));
            }
            return;
        }
    };
    for (j, prediction) in group.into_iter().zip(prediction.split(&sizes)) {
        let out = Output {
            prediction,
            queue: started.saturating_duration_since(j.enqueued),
            inference,
            features: j.features,
            batch_vehicles: total,
            on_worker: true,
        };
        let _ = j.reply.send(Ok(out));
    }
}

/// The whole forward pass on the thread that prepared the request, for a network the host
/// computes from end to end ([`Direct::new`]): every layer is then a host loop whose cost per
/// vehicle is the same alone or batched, so a shared pass saves nothing, while the trip
/// through the worker's queue and back costs two thread hand-offs, and one worker would
/// serialise what the preparing threads run in parallel. The worker batches the rest (burn's
/// convolutions, the recursive variant).
pub struct Direct {
    artifact: Arc<Artifact>,
    device: Device,
    convolver: Convolver,
    cache: Arc<Mutex<StaticCache>>,
}

impl Direct {
    /// `None` unless `convolver` is the host's and the host decodes `artifact`'s network in one
    /// pass.
    pub fn new(
        artifact: Arc<Artifact>,
        device: Device,
        convolver: Convolver,
        cache: Arc<Mutex<StaticCache>>,
    ) -> Option<Self> {
        (convolver.on_host() && artifact.decodes_on_host()).then_some(Self {
            artifact,
            device,
            convolver,
            cache,
        })
    }

    /// One request's pass: its vehicles `inputs` (prepared by this convolver), K samples from
    /// its own seed — the draws it would get batched — `features` its rasterising time.
    pub fn run(
        &self,
        map: &MapEntry,
        inputs: Prepared,
        samples: usize,
        seed: u64,
        features: Duration,
    ) -> Result<Output, ServeError> {
        let started = Instant::now();
        let vehicles = inputs.len();
        let st = lock(&self.cache)
            .get(&self.artifact, map, &self.device)
            .clone();
        let mut rng = <StdRng as rand::SeedableRng>::seed_from_u64(seed);
        let result = std::panic::catch_unwind(AssertUnwindSafe(|| {
            Sampler::new(&self.artifact, self.convolver.clone()).sample_prepared(
                &st,
                inputs,
                samples,
                &mut FromRng::new(&mut rng),
                &self.device,
            )
        }));
        let inference = started.elapsed();
        metrics::histogram!("maip_inference_duration_seconds").record(inference.as_secs_f64());
        metrics::histogram!("maip_batch_vehicles").record(vehicles as f64);
        let prediction = result.map_err(|_| {
            tracing::error!(vehicles, "the forward pass panicked");
            ServeError::Internal("the forward pass failed".into())
        })?;
        Ok(Output {
            prediction,
            queue: Duration::ZERO,
            inference,
            features,
            batch_vehicles: vehicles,
            on_worker: false,
        })
    }
}
