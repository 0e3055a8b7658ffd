//! The three ways of driving a server: open-loop unary, closed-loop unary, streams.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use tokio::sync::Semaphore;
use tokio::task::JoinSet;
use tokio::time::{Instant, sleep_until};

use super::report::{Report, RunConfig};
use super::stats::Stats;
use super::{LoadConfig, Mode, Transport, Workload};
use crate::grpc::{FrameSender, PredictionReceiver};
use crate::{Client, Error, GrpcClient, Target, api};

/// The run's clock: sending starts at `t0`, measuring at `from`, sending stops at `end`.
#[derive(Debug, Clone, Copy)]
struct Clock {
    t0: Instant,
    from: Instant,
    end: Instant,
}

/// Shared by every task of a run.
struct Shared {
    stats: Mutex<Stats>,
    /// Measured requests sent, against `max_requests`.
    measured: AtomicU64,
    /// The latest completion of a measured request, µs after `from`.
    last_done_us: AtomicU64,
    max_requests: Option<u64>,
    clock: Clock,
    timeout: Duration,
}

impl Shared {
    /// Whether a request intended for `at` is measured, and may still be sent at all.
    fn admit(&self, at: Instant) -> Option<bool> {
        if at >= self.clock.end {
            return None;
        }
        if at < self.clock.from {
            return Some(false);
        }
        let n = self.measured.fetch_add(1, Ordering::Relaxed);
        if self.max_requests.is_some_and(|m| n >= m) {
            return None;
        }
        Some(true)
    }

    fn record(&self, started: Instant, r: &Result<api::PredictResponse, Error>) {
        let done = Instant::now();
        self.last_done_us.fetch_max(
            done.saturating_duration_since(self.clock.from).as_micros() as u64,
            Ordering::Relaxed,
        );
        let mut s = self.stats.lock().expect("stats lock");
        match r {
            Ok(p) => {
                let server_ms = p.timings.as_ref().map_or(0.0, |t| t.total_ms);
                s.ok(done - started, server_ms, p.vehicles.len())
            }
            Err(e) => s.error_after(e, done - started),
        }
    }

    /// The call, bounded on the client side too (the server's deadline plus a second), so a
    /// server that never answers cannot hang the harness.
    async fn bounded<F>(&self, call: F) -> Result<api::PredictResponse, Error>
    where
        F: Future<Output = Result<api::PredictResponse, Error>>,
    {
        let limit = self.timeout + Duration::from_secs(1);
        tokio::time::timeout(limit, call)
            .await
            .unwrap_or(Err(Error::Timeout(limit)))
    }
}

/// Runs one configuration against the server and reports it.
pub async fn run(cfg: &LoadConfig, w: &Workload) -> Result<Report, Error> {
    if w.scenes.is_empty() && cfg.transport != Transport::GrpcStream {
        return Err(Error::Decode("no scenes to send".into()));
    }
    if w.episodes.iter().all(|e| e.is_empty()) && cfg.transport == Transport::GrpcStream {
        return Err(Error::Decode("no episode frames to stream".into()));
    }
    let target = match cfg.transport {
        Transport::Http => Target::Http(cfg.addr.clone()),
        _ => Target::Grpc(cfg.addr.clone()),
    };
    // No retries: the harness counts what the server refuses.
    let options = crate::Options {
        retry: crate::Retry::NONE,
        ..Default::default()
    };
    let client = Client::connect_with(&target, &options).await?;
    let mut clients = vec![client.clone()];
    for _ in 1..cfg.connections.max(1) {
        clients.push(Client::connect_with(&target, &options).await?);
    }
    // A first call on each outside the clock: connection set-up is not the server's latency.
    if let Some(s) = w.scenes.first() {
        for c in &clients {
            let _ = c.predict(s, Some(cfg.timeout)).await;
        }
    }
    let clients = Arc::new(clients);
    let t0 = Instant::now() + Duration::from_millis(20);
    let clock = Clock {
        t0,
        from: t0 + cfg.warmup,
        end: t0 + cfg.warmup + cfg.duration,
    };
    let shared = Arc::new(Shared {
        stats: Mutex::new(Stats::default()),
        measured: AtomicU64::new(0),
        last_done_us: AtomicU64::new(0),
        max_requests: cfg.max_requests,
        clock,
        timeout: cfg.timeout,
    });
    let scenes = Arc::new(w.scenes.clone());
    match (cfg.transport, cfg.mode) {
        (Transport::GrpcStream, mode) => {
            let Client::Grpc(g) = client else {
                unreachable!("streams are gRPC")
            };
            streams(g, cfg, w, mode, &shared).await;
        }
        (_, Mode::Open { rate }) => open_loop(clients, rate, cfg, scenes, &shared).await,
        (_, Mode::Closed { concurrency }) => {
            closed_loop(clients, concurrency, cfg.retry_hints, scenes, &shared).await
        }
    }
    let stats = shared.stats.lock().expect("stats lock").clone();
    let measured_s = (shared.last_done_us.load(Ordering::Relaxed) as f64 / 1e6).max(1e-3);
    Ok(Report::new(RunConfig::of(cfg, w), stats, measured_s))
}

async fn open_loop(
    clients: Arc<Vec<Client>>,
    rate: f64,
    cfg: &LoadConfig,
    scenes: Arc<Vec<api::PredictRequest>>,
    shared: &Arc<Shared>,
) {
    let in_flight = Arc::new(Semaphore::new(cfg.max_in_flight.max(1)));
    let mut tasks = JoinSet::new();
    for i in 0u64.. {
        let intended = shared.clock.t0 + Duration::from_secs_f64(i as f64 / rate);
        let Some(measured) = shared.admit(intended) else {
            break;
        };
        sleep_until(intended).await;
        let permit = in_flight
            .clone()
            .acquire_owned()
            .await
            .expect("never closed");
        let client = clients[i as usize % clients.len()].clone();
        let (scenes, shared) = (scenes.clone(), shared.clone());
        tasks.spawn(async move {
            let scene = &scenes[i as usize % scenes.len()];
            let r = shared
                .bounded(client.predict(scene, Some(shared.timeout)))
                .await;
            drop(permit);
            if measured {
                // From the intended send time: waiting for a slot is latency too.
                shared.record(intended, &r);
            }
        });
        while tasks.try_join_next().is_some() {}
    }
    while tasks.join_next().await.is_some() {}
}

async fn closed_loop(
    clients: Arc<Vec<Client>>,
    concurrency: usize,
    hints: bool,
    scenes: Arc<Vec<api::PredictRequest>>,
    shared: &Arc<Shared>,
) {
    let mut tasks = JoinSet::new();
    let next = Arc::new(AtomicU64::new(0));
    sleep_until(shared.clock.t0).await;
    for c in 0..concurrency.max(1) {
        let client = clients[c % clients.len()].clone();
        let (scenes, shared, next) = (scenes.clone(), shared.clone(), next.clone());
        tasks.spawn(async move {
            loop {
                let sent = Instant::now();
                let Some(measured) = shared.admit(sent) else {
                    break;
                };
                let i = next.fetch_add(1, Ordering::Relaxed) as usize;
                let r = shared
                    .bounded(client.predict(&scenes[i % scenes.len()], Some(shared.timeout)))
                    .await;
                if measured {
                    shared.record(sent, &r);
                }
                if let Some(wait) = r.err().and_then(|e| e.retry_after()).filter(|_| hints) {
                    sleep_until((Instant::now() + wait).min(shared.clock.end)).await;
                }
            }
        });
    }
    while tasks.join_next().await.is_some() {}
}

/// `PredictStream`s: each sends consecutive frames of one episode (staggered starts), at its
/// share of the rate (open loop: timed from each frame's intended send) or as soon as the
/// previous frame's answer came (closed loop). At an episode's end the stream closes and a
/// new one starts from the beginning, as a vehicle's would after a restart.
async fn streams(g: GrpcClient, cfg: &LoadConfig, w: &Workload, mode: Mode, shared: &Arc<Shared>) {
    let (n, period) = match mode {
        Mode::Open { rate } => {
            let n = cfg.streams.max(1);
            (n, Some(Duration::from_secs_f64(n as f64 / rate)))
        }
        Mode::Closed { concurrency } => (concurrency.max(1), None),
    };
    let episodes: Vec<Arc<Vec<api::Frame>>> = w
        .episodes
        .iter()
        .filter(|e| !e.is_empty())
        .map(|e| Arc::new(e.clone()))
        .collect();
    let mut tasks = JoinSet::new();
    for s in 0..n {
        let frames = episodes[s % episodes.len()].clone();
        let (g, shared) = (g.clone(), shared.clone());
        let (map_id, options) = (w.map_id.clone(), w.options.clone());
        tasks.spawn(async move {
            let mut at = s * frames.len() / n;
            // Open loop: this stream's k-th frame is due at t0 + stagger + k × period, k
            // counting on across the stream's restarts.
            let mut k = 0u64;
            loop {
                let (tx, rx) = match g.open_stream(&map_id, &options).await {
                    Ok(pair) => pair,
                    Err(e) => {
                        shared.stats.lock().expect("stats lock").error(&e);
                        break;
                    }
                };
                let stop = match period {
                    Some(p) => {
                        let first = shared.clock.t0 + p.mul_f64(s as f64 / n as f64);
                        let due = |k: u64| first + p.mul_f64(k as f64);
                        open_stream(&shared, tx, rx, &frames[at..], due, &mut k).await
                    }
                    None => closed_stream(&shared, tx, rx, &frames[at..]).await,
                };
                if stop {
                    break;
                }
                at = 0;
            }
        });
    }
    while tasks.join_next().await.is_some() {}
}

/// Sends `frames` at their due times while a task reads the answers; true when the run is
/// over (time or count), false when the frames ran out or the stream failed.
async fn open_stream(
    shared: &Arc<Shared>,
    mut tx: FrameSender,
    mut rx: PredictionReceiver,
    frames: &[api::Frame],
    due: impl Fn(u64) -> Instant,
    k: &mut u64,
) -> bool {
    let pending = Arc::new(Mutex::new(VecDeque::<(Instant, bool)>::new()));
    let receiver = {
        let (pending, shared) = (pending.clone(), shared.clone());
        tokio::spawn(async move {
            while let Some(r) = rx.next().await {
                let Some((intended, measured)) = pending.lock().expect("pending lock").pop_front()
                else {
                    break;
                };
                let r = r.map(|(_, p)| p);
                if measured {
                    shared.record(intended, &r);
                }
                if r.is_err() {
                    break;
                }
            }
        })
    };
    let mut stop = false;
    for frame in frames {
        let intended = due(*k);
        let Some(measured) = shared.admit(intended) else {
            stop = true;
            break;
        };
        sleep_until(intended).await;
        *k += 1;
        pending
            .lock()
            .expect("pending lock")
            .push_back((intended, measured));
        if tx.send(frame).await.is_err() {
            break;
        }
    }
    drop(tx);
    let _ = receiver.await;
    stop
}

/// Sends each frame once the previous one's answer came; true when the run is over.
async fn closed_stream(
    shared: &Arc<Shared>,
    mut tx: FrameSender,
    mut rx: PredictionReceiver,
    frames: &[api::Frame],
) -> bool {
    for frame in frames {
        let sent = Instant::now();
        let Some(measured) = shared.admit(sent) else {
            return true;
        };
        if tx.send(frame).await.is_err() {
            return false;
        }
        let r = shared
            .bounded(async {
                match rx.next().await {
                    Some(r) => r.map(|(_, p)| p),
                    None => Err(Error::Transport("the server closed the stream".into())),
                }
            })
            .await;
        if measured {
            shared.record(sent, &r);
        }
        if r.is_err() {
            return false;
        }
    }
    false
}
