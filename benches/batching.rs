//! What batching adds to throughput, measured so that the machine's drift cancels out.
//!
//! `serve`'s criterion group measures batching on for seconds, then off for seconds; on a
//! shared machine whose speed wanders by tens of percent within a minute, the ratio of the two
//! moves as much as the effect. Here two engines run side by side (the idle one's worker
//! sleeps) and `clients` closed-loop clients (each sends its next request, 6 vehicles by
//! default, K = 20, when its last is answered) drive them in alternating short windows: on,
//! off, off, on, … Each pair of adjacent windows gives one ratio; the report is the median
//! throughput of each mode, the median and quartiles of the ratios, and from the answers' own
//! timings the mean vehicles per pass and where a request's server time went.
//!
//! `MAIP_BENCH_CLIENTS` (8), `MAIP_BENCH_VEHICLES` (6 a request), `MAIP_BENCH_PAIRS` (40),
//! `MAIP_BENCH_WINDOW_MS` (400); the engine settings are those of `maip serve` (batching on:
//! `max_batch_vehicles` 128; off: 1). Not a criterion benchmark: it takes no filter, and
//! `cargo bench` runs it whole (~40 s).
//!
//! Only the model worker batches, and on the default path (host convolutions, a network the
//! host decodes in one pass) requests do not reach it: each runs its own pass on its
//! rasterising thread (`serve::worker::Direct`), so the two engines are the same and the ratio
//! measures nothing but noise. `MAIP_BENCH_CONVOLUTIONS=dense` measures the worker's batching.
// A benchmark that reports its ratios on stdout beside criterion's own output.
#![allow(clippy::print_stdout)]

mod common;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use common::engine::{engine, label, request};
use maip::serve::Engine;
use maip_api::v1 as pb;

fn setting(name: &str, default: u64) -> u64 {
    std::env::var(name).map_or(default, |v| {
        v.parse()
            .unwrap_or_else(|_| panic!("{name}: a whole number"))
    })
}

/// What the answers of one window said about themselves, summed.
#[derive(Default, Clone, Copy)]
struct Timings {
    requests: f64,
    /// Vehicles in the pass each request shared.
    batch_vehicles: f64,
    features_ms: f64,
    queue_ms: f64,
    inference_ms: f64,
    total_ms: f64,
}

impl Timings {
    fn add(&mut self, t: &pb::Timings) {
        self.merge(Timings {
            requests: 1.0,
            batch_vehicles: t.batch_vehicles as f64,
            features_ms: t.features_ms,
            queue_ms: t.queue_ms,
            inference_ms: t.inference_ms,
            total_ms: t.total_ms,
        });
    }

    fn merge(&mut self, o: Timings) {
        self.requests += o.requests;
        self.batch_vehicles += o.batch_vehicles;
        self.features_ms += o.features_ms;
        self.queue_ms += o.queue_ms;
        self.inference_ms += o.inference_ms;
        self.total_ms += o.total_ms;
    }

    /// Per-request means: what a request shared and where its server time went.
    fn report(&self) -> String {
        let n = self.requests.max(1.0);
        let (f, q, i, t) = (
            self.features_ms / n,
            self.queue_ms / n,
            self.inference_ms / n,
            self.total_ms / n,
        );
        format!(
            "{:.1} vehicles per pass; per request {t:.2} ms in the server: rasterising {f:.2}, \
             queued {q:.2}, the pass {i:.2}, the rest (waiting to be rasterised, the answer) {:.2}",
            self.batch_vehicles / n,
            t - f - q - i
        )
    }
}

/// Vehicles predicted per second by `clients` closed-loop clients over one window, and the
/// answers' timings.
fn window(
    rt: &tokio::runtime::Runtime,
    e: &Engine,
    req: &pb::PredictRequest,
    clients: u64,
    length: Duration,
) -> (f64, Timings) {
    let vehicles = Arc::new(AtomicU64::new(0));
    rt.block_on(async {
        let started = Instant::now();
        let until = started + length;
        let tasks: Vec<_> = (0..clients)
            .map(|_| {
                let (e, r, vehicles) = (e.clone(), req.clone(), vehicles.clone());
                tokio::spawn(async move {
                    let mut timings = Timings::default();
                    while Instant::now() < until {
                        // Refused (a backlog of dense scenes can outgrow the queue-time
                        // budget): wait the hint, as a client does; only answers count.
                        let out = match e.predict(r.clone(), None).await {
                            Ok(out) => out,
                            Err(err) => {
                                let after = err.retry_after().expect("only overload refusals");
                                tokio::time::sleep(after).await;
                                continue;
                            }
                        };
                        vehicles.fetch_add(out.vehicles.len() as u64, Ordering::Relaxed);
                        timings.add(&out.timings.unwrap_or_default());
                    }
                    timings
                })
            })
            .collect();
        let mut timings = Timings::default();
        for t in tasks {
            timings.merge(t.await.expect("the client ran"));
        }
        let rate = vehicles.load(Ordering::Relaxed) as f64 / started.elapsed().as_secs_f64();
        (rate, timings)
    })
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let at = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (at.floor() as usize, at.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo as f64)
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

fn main() {
    common::one_thread_per_matmul();
    let clients = setting("MAIP_BENCH_CLIENTS", 8);
    let vehicles = setting("MAIP_BENCH_VEHICLES", 6) as usize;
    let pairs = setting("MAIP_BENCH_PAIRS", 40) as usize;
    let length = Duration::from_millis(setting("MAIP_BENCH_WINDOW_MS", 400));
    let rt = tokio::runtime::Runtime::new().expect("a runtime");
    let (on, off) = (engine(&rt, 128), engine(&rt, 1));
    let req = request(vehicles);
    // Warm-up: caches, the allocator's pages, the pools' threads.
    window(&rt, &on, &req, clients, length);
    window(&rt, &off, &req, clients, length);
    let (mut ons, mut offs, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    let (mut on_timings, mut off_timings) = (Timings::default(), Timings::default());
    for p in 0..pairs {
        // Alternate which mode goes first, so neither always follows the other.
        let (a, b) = if p % 2 == 0 { (&on, &off) } else { (&off, &on) };
        let (ta, tb) = (
            window(&rt, a, &req, clients, length),
            window(&rt, b, &req, clients, length),
        );
        let ((t_on, w_on), (t_off, w_off)) = if p % 2 == 0 { (ta, tb) } else { (tb, ta) };
        ons.push(t_on);
        offs.push(t_off);
        ratios.push(t_on / t_off);
        on_timings.merge(w_on);
        off_timings.merge(w_off);
    }
    let (ons, offs, ratios) = (sorted(ons), sorted(offs), sorted(ratios));
    println!(
        "engine/{}/{clients} clients × {vehicles} vehicles, {pairs} pairs of {} ms windows",
        label(),
        length.as_millis()
    );
    println!(
        "  batching on:  {:>8.0} vehicles/s (median)",
        quantile(&ons, 0.5)
    );
    println!(
        "  batching off: {:>8.0} vehicles/s (median)",
        quantile(&offs, 0.5)
    );
    println!("  on:  {}", on_timings.report());
    println!("  off: {}", off_timings.report());
    println!(
        "  on / off:     {:.3}× median, {:.3}–{:.3}× interquartile",
        quantile(&ratios, 0.5),
        quantile(&ratios, 0.25),
        quantile(&ratios, 0.75)
    );
}
