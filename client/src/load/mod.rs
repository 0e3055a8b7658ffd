//! `maip-load`: drives a server with recorded scenes and measures what clients see.
//!
//! Two ways of offering load. **Open loop** sends at a constant rate whatever the server
//! does, and times each request from the moment it *should* have been sent, so a stall
//! shows as the latency of every request it delayed (no coordinated omission). **Closed
//! loop** keeps a fixed number of requests in flight, each sent when the previous answered:
//! the throughput the server sustains. Transports: gRPC unary, gRPC `PredictStream` (each
//! stream sends an episode's consecutive frames, like a vehicle at 5 Hz), and HTTP/JSON.
//! Every run is bounded by a duration and optionally a request count.

pub mod chart;
mod report;
mod run;
mod stats;
mod sweep;

pub use report::{Report, RunConfig};
pub use run::run;
pub use stats::{Percentiles, Stats};
pub use sweep::{SweepResult, sweep};

use std::time::Duration;

use maip_api::v1 as api;

#[derive(
    Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum Transport {
    /// gRPC `Predict`, one call per scene.
    Grpc,
    /// gRPC `PredictStream`: streams of consecutive frames.
    GrpcStream,
    /// HTTP/JSON `POST /v1/predict`.
    Http,
}

impl Transport {
    pub fn name(self) -> &'static str {
        match self {
            Self::Grpc => "grpc",
            Self::GrpcStream => "grpc-stream",
            Self::Http => "http",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case", tag = "mode")]
pub enum Mode {
    /// Requests (or frames) per second, spread evenly.
    Open { rate: f64 },
    /// Requests (or streams) in flight.
    Closed { concurrency: usize },
}

/// One run.
#[derive(Debug, Clone)]
pub struct LoadConfig {
    /// `host:port` of the gRPC or HTTP port, as the transport needs.
    pub addr: String,
    pub transport: Transport,
    pub mode: Mode,
    /// Measured time, after the warm-up.
    pub duration: Duration,
    /// Sent but not measured, first.
    pub warmup: Duration,
    /// Stop after this many measured requests (and the duration, whichever comes first).
    pub max_requests: Option<u64>,
    /// Each request's deadline, sent to the server.
    pub timeout: Duration,
    /// Open loop: most requests in flight; past it sends wait (and their latency, timed from
    /// the intended send, shows it).
    pub max_in_flight: usize,
    /// Streams for `grpc-stream` in open loop (the rate is shared among them).
    pub streams: usize,
    /// Connections the unary calls are spread over, round robin (gRPC multiplexes every call
    /// of one onto one HTTP/2 connection, where a short answer waits behind long ones).
    pub connections: usize,
    /// Closed loop: a refused client waits the server's retry hint before its next request,
    /// as [`crate::Retry`]'s callers do. Off, it sends again at once: a retry storm, whose
    /// refusals take the cores from the requests admitted.
    pub retry_hints: bool,
}

/// What to send: unary scenes, or for streams the frames of recorded episodes in order.
#[derive(Debug, Clone)]
pub struct Workload {
    pub scenes: Vec<api::PredictRequest>,
    /// Consecutive frames of each episode (for `grpc-stream`).
    pub episodes: Vec<Vec<api::Frame>>,
    pub map_id: String,
    pub options: api::PredictOptions,
}
