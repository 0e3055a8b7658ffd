//! Prometheus metrics (all prefixed `maip_`, histograms with bounded buckets) and the one
//! place requests are counted.

use std::sync::OnceLock;
use std::time::Duration;

use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};

use super::error::ServeError;

/// Latency buckets, s: 1 ms … 2.5 s.
const SECONDS: [f64; 14] = [
    0.001, 0.002, 0.005, 0.0075, 0.01, 0.015, 0.025, 0.05, 0.075, 0.1, 0.25, 0.5, 1.0, 2.5,
];
/// Vehicles per forward pass.
const VEHICLES: [f64; 10] = [1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0];

/// The process's Prometheus recorder, installed on first use (a process has one).
pub fn prometheus() -> &'static PrometheusHandle {
    static HANDLE: OnceLock<PrometheusHandle> = OnceLock::new();
    HANDLE.get_or_init(|| {
        PrometheusBuilder::new()
            .set_buckets_for_metric(Matcher::Suffix("_seconds".into()), &SECONDS)
            .and_then(|b| {
                b.set_buckets_for_metric(Matcher::Full("maip_batch_vehicles".into()), &VEHICLES)
            })
            .expect("bucket lists are non-empty")
            .install_recorder()
            .expect("no other metrics recorder is installed")
    })
}

/// A unary request being answered: counted once, by [`Counted::answered`] — or, if the
/// client goes first (it cancelled, or its deadline passed on its side, and the handler is
/// dropped), as `CANCELLED` when dropped.
pub struct Counted {
    transport: &'static str,
    rpc: &'static str,
    received: std::time::Instant,
    done: bool,
}

impl Counted {
    pub fn new(transport: &'static str, rpc: &'static str, received: std::time::Instant) -> Self {
        Self {
            transport,
            rpc,
            received,
            done: false,
        }
    }

    pub fn answered(mut self, error: Option<&ServeError>) {
        self.done = true;
        record(self.transport, self.rpc, error, self.received.elapsed());
    }
}

impl Drop for Counted {
    fn drop(&mut self) {
        if !self.done {
            metrics::counter!("maip_requests_total", "transport" => self.transport,
                "rpc" => self.rpc, "code" => "CANCELLED")
            .increment(1);
            tracing::debug!(
                transport = self.transport,
                rpc = self.rpc,
                "the client went first"
            );
        }
    }
}

/// Counts one answered request by transport, RPC and status code, and its latency.
pub fn record(
    transport: &'static str,
    rpc: &'static str,
    error: Option<&ServeError>,
    took: Duration,
) {
    let code = error.map_or("OK", ServeError::code_name);
    metrics::counter!("maip_requests_total", "transport" => transport, "rpc" => rpc, "code" => code)
        .increment(1);
    metrics::histogram!("maip_request_duration_seconds", "transport" => transport, "rpc" => rpc)
        .record(took.as_secs_f64());
    if let Some(e) = error {
        match e {
            ServeError::Internal(_) => {
                tracing::error!(transport, rpc, error = %e, "request failed")
            }
            _ => tracing::debug!(transport, rpc, error = %e, "request refused"),
        }
    }
}
