//! A run's report: its configuration, counts, throughput and percentiles, as JSON and as
//! Markdown.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::{Deserialize, Serialize};

use super::stats::{Percentiles, Stats};
use super::{LoadConfig, Mode, Transport, Workload};

/// What was run, as the report states it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunConfig {
    pub addr: String,
    pub transport: Transport,
    #[serde(flatten)]
    pub mode: Mode,
    pub duration_s: f64,
    pub warmup_s: f64,
    pub max_requests: Option<u64>,
    pub timeout_ms: u64,
    /// Connections the unary calls were spread over.
    pub connections: usize,
    /// Closed loop: refused clients waited the server's retry hint (false in reports from
    /// before the harness did).
    #[serde(default)]
    pub retry_hints: bool,
    /// Vehicles per scene, mean over the scenes sent (unary transports).
    pub vehicles_per_scene: f64,
    pub samples: u32,
    pub scenes: usize,
}

impl RunConfig {
    pub fn of(cfg: &LoadConfig, w: &Workload) -> Self {
        let vehicles =
            |s: &crate::api::PredictRequest| s.frames.last().map_or(0, |f| f.vehicles.len()) as f64;
        let (n, sum) = if cfg.transport == Transport::GrpcStream {
            let frames = w.episodes.iter().flatten();
            (
                w.episodes.iter().map(Vec::len).sum::<usize>(),
                frames.map(|f| f.vehicles.len() as f64).sum::<f64>(),
            )
        } else {
            (w.scenes.len(), w.scenes.iter().map(vehicles).sum())
        };
        Self {
            addr: cfg.addr.clone(),
            transport: cfg.transport,
            mode: cfg.mode,
            duration_s: cfg.duration.as_secs_f64(),
            warmup_s: cfg.warmup.as_secs_f64(),
            max_requests: cfg.max_requests,
            timeout_ms: cfg.timeout.as_millis() as u64,
            connections: cfg.connections,
            retry_hints: cfg.retry_hints,
            vehicles_per_scene: sum / n.max(1) as f64,
            samples: w.options.samples,
            scenes: n,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    pub config: RunConfig,
    /// From the start of measuring to the last measured answer, s.
    pub measured_s: f64,
    pub ok: u64,
    pub errors: BTreeMap<String, u64>,
    /// Each error label's first message.
    pub error_messages: BTreeMap<String, String>,
    /// Answered requests per second.
    pub throughput_rps: f64,
    /// Vehicles predicted per second.
    pub vehicles_per_s: f64,
    /// As the client saw it.
    pub latency_ms: Percentiles,
    /// The server's `timings.totalMs` (validation to answer, without the transport).
    pub server_ms: Percentiles,
    /// As the client saw the answers that were errors (refusals: how fast overload is told).
    pub error_latency_ms: Percentiles,
}

impl Report {
    pub fn new(config: RunConfig, stats: Stats, measured_s: f64) -> Self {
        Self {
            config,
            measured_s,
            ok: stats.ok,
            throughput_rps: stats.ok as f64 / measured_s,
            vehicles_per_s: stats.vehicles as f64 / measured_s,
            latency_ms: Percentiles::of(&stats.latency),
            server_ms: Percentiles::of(&stats.server),
            error_latency_ms: Percentiles::of(&stats.error_latency),
            errors: stats.errors,
            error_messages: stats.first_messages,
        }
    }

    pub fn error_count(&self) -> u64 {
        self.errors.values().sum()
    }

    /// The load as one phrase: "open loop, 50 req/s" or "closed loop, 4 in flight".
    pub fn load(&self) -> String {
        match self.config.mode {
            Mode::Open { rate } => format!("open loop, {rate} /s"),
            Mode::Closed { concurrency } if self.config.retry_hints => {
                format!("closed loop, {concurrency} in flight")
            }
            Mode::Closed { concurrency } => {
                format!("closed loop, {concurrency} in flight, refused ones resent at once")
            }
        }
    }

    /// The table header of [`Report::markdown_row`].
    pub fn markdown_header() -> &'static str {
        "| transport | load | vehicles/scene | ok | errors | req/s | vehicles/s | p50 ms | p90 ms | p99 ms | p99.9 ms | max ms | server p50 / p99 ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
    }

    pub fn markdown_row(&self) -> String {
        let l = &self.latency_ms;
        format!(
            "| {} | {} | {:.1} | {} | {} | {:.1} | {:.0} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} / {:.2} |\n",
            self.config.transport.name(),
            self.load(),
            self.config.vehicles_per_scene,
            self.ok,
            self.error_count(),
            self.throughput_rps,
            self.vehicles_per_s,
            l.p50,
            l.p90,
            l.p99,
            l.p999,
            l.max,
            self.server_ms.p50,
            self.server_ms.p99
        )
    }

    /// The whole report as Markdown.
    pub fn markdown(&self) -> String {
        let c = &self.config;
        let mut s = format!(
            "# maip-load: {} against {}\n\n{}, {:.0} s measured after {:.0} s warm-up, K = {}, deadline {} ms, {} scenes ({:.1} vehicles each)\n\n",
            c.transport.name(),
            c.addr,
            self.load(),
            c.duration_s,
            c.warmup_s,
            c.samples,
            c.timeout_ms,
            c.scenes,
            c.vehicles_per_scene
        );
        s.push_str(Self::markdown_header());
        s.push_str(&self.markdown_row());
        if !self.errors.is_empty() {
            s.push_str("\n| error | count | first message |\n|---|---|---|\n");
            for (label, n) in &self.errors {
                let m = self.error_messages.get(label).map_or("", String::as_str);
                let _ = writeln!(s, "| {label} | {n} | {} |", m.replace('|', "\\|"));
            }
            let e = &self.error_latency_ms;
            let _ = writeln!(
                s,
                "\nErrors answered in p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms.",
                e.p50, e.p99, e.max
            );
        }
        s
    }
}
