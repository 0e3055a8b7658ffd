//! Prometheus metrics (all prefixed `maip_`, histograms with bounded buckets, every series
//! with its HELP text, every counter of a known label set present at 0 from start-up) and the
//! one place requests are counted and logged (one INFO line per answered request).

use std::sync::OnceLock;
use std::time::Duration;

use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};

use maip_api::v1 as pb;

use super::engine::Answered;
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
        let handle = PrometheusBuilder::new()
            .set_buckets_for_metric(Matcher::Suffix("_seconds".into()), &SECONDS)
            .and_then(|b| {
                b.set_buckets_for_metric(Matcher::Full("maip_batch_vehicles".into()), &VEHICLES)
            })
            .expect("bucket lists are non-empty")
            .install_recorder()
            .expect("no other metrics recorder is installed");
        describe();
        handle
    })
}

/// The commit the binary was built from (build.rs), "unknown" where it could not tell.
pub const COMMIT: &str = env!("MAIP_COMMIT");

/// `maip_build_info{version, commit, model, model_version} 1`, once the model is loaded.
pub fn build_info(model: &str, model_version: &str) {
    metrics::gauge!(
        "maip_build_info",
        "version" => env!("CARGO_PKG_VERSION"),
        "commit" => COMMIT,
        "model" => model.to_owned(),
        "model_version" => model_version.to_owned()
    )
    .set(1.0);
}

/// The RPCs each transport counts in `maip_requests_total`.
const RPCS: [(&str, &[&str]); 2] = [
    ("http", &["Predict", "RegisterMap", "DeleteMap"]),
    (
        "grpc",
        &["Predict", "PredictStream", "RegisterMap", "DeleteMap"],
    ),
];

/// HELP text for every series, `maip_build_info`, and the counters of known label sets at 0,
/// so that a dashboard's `rate()` and an alert on absence work from the first scrape.
fn describe() {
    super::process::describe();
    use metrics::{Unit, describe_counter, describe_gauge, describe_histogram};
    describe_counter!(
        "maip_grpc_answers_total",
        "Every answer of the gRPC port by status, those tonic gives before a handler included"
    );
    describe_counter!(
        "maip_requests_total",
        "Answered requests by transport, RPC and status code (CANCELLED: the client went first)"
    );
    describe_histogram!(
        "maip_request_duration_seconds",
        Unit::Seconds,
        "Time from arrival to answer, by transport and RPC"
    );
    describe_histogram!(
        "maip_features_duration_seconds",
        Unit::Seconds,
        "Building a request's feature tensors (rasterising)"
    );
    describe_histogram!(
        "maip_queue_duration_seconds",
        Unit::Seconds,
        "Time a request's job waited for the model worker"
    );
    describe_histogram!(
        "maip_inference_duration_seconds",
        Unit::Seconds,
        "One forward pass (a batch of requests)"
    );
    describe_histogram!("maip_batch_vehicles", "Vehicles per forward pass");
    describe_counter!(
        "maip_rejected_total",
        "Requests refused for overload (429 / RESOURCE_EXHAUSTED), by reason"
    );
    describe_counter!(
        "maip_skipped_total",
        "Admitted jobs the worker dropped, by reason (the caller had gone, its deadline had passed)"
    );
    describe_counter!(
        "maip_grpc_decode_rejected_total",
        "gRPC messages the decoder refused before any handler ran, by reason (counts: over the entity or frame limits; malformed: not protobuf of the type)"
    );
    describe_counter!(
        "maip_unauthenticated_total",
        "Requests refused for a missing or unknown API key"
    );
    describe_counter!(
        "maip_admin_denied_total",
        "Admin calls refused for a wrong admin token"
    );
    describe_gauge!(
        "maip_requests_in_flight",
        "Admitted requests not yet answered (read at each scrape)"
    );
    describe_gauge!("maip_queue_depth", "Jobs waiting for the model worker");
    describe_counter!(
        "maip_tls_reloads_total",
        "Times the TLS certificate was read again after its files changed"
    );
    describe_gauge!(
        "maip_backlog_vehicles",
        "Vehicles admitted ahead of a new request (read at each scrape)"
    );
    describe_gauge!(
        "maip_expected_wait_seconds",
        Unit::Seconds,
        "A new request's expected wait behind the backlog (read at each scrape)"
    );
    describe_gauge!(
        "maip_ready",
        "1 when the model and every map's static features are loaded and the server is not draining"
    );
    describe_gauge!("maip_connections_open", "Open connections, by port");
    describe_counter!(
        "maip_connections_refused_total",
        "Connections closed at once at the connection cap (every open one had been served), by port"
    );
    describe_counter!(
        "maip_connections_evicted_total",
        "Connections that took the slot of an idle, never-served one at the cap, by port"
    );
    describe_counter!(
        "maip_tls_handshake_failures_total",
        "TLS handshakes that failed or did not finish within the header timeout, by port"
    );
    describe_counter!(
        "maip_static_cache_hits_total",
        "Requests whose map's static features were cached, by map"
    );
    describe_counter!(
        "maip_static_cache_misses_total",
        "Requests whose map's static features had to be built, by map"
    );
    describe_counter!(
        "maip_static_cache_evictions_total",
        "Maps' static features evicted from the cache (least recently used)"
    );
    describe_gauge!(
        "maip_static_cache_maps",
        "Maps whose static features are cached"
    );
    describe_gauge!(
        "maip_static_cache_bytes",
        Unit::Bytes,
        "Memory of the cached static features"
    );
    describe_histogram!(
        "maip_static_build_duration_seconds",
        Unit::Seconds,
        "Building one map's static features (CNN1 → FC1)"
    );
    describe_counter!(
        "maip_map_registrations_total",
        "Map registrations, by outcome"
    );
    describe_counter!("maip_map_deletions_total", "Registered maps deleted");
    describe_histogram!(
        "maip_map_registration_duration_seconds",
        Unit::Seconds,
        "Checking, building and storing one registration"
    );
    describe_gauge!(
        "maip_map_store_skipped",
        "Map store entries that do not read or build, or take a shipped map's id"
    );
    describe_counter!(
        "maip_vehicles_outside_map_total",
        "Vehicles left out of an answer for standing outside the map's raster square"
    );
    describe_gauge!(
        "maip_build_info",
        "1, labelled with the server's version and commit and the model it serves"
    );

    for (transport, rpcs) in RPCS {
        for &rpc in rpcs {
            metrics::counter!("maip_requests_total", "transport" => transport, "rpc" => rpc, "code" => "OK").absolute(0);
        }
    }
    for reason in ["concurrency", "queue", "queue_time"] {
        metrics::counter!("maip_rejected_total", "reason" => reason).absolute(0);
    }
    for reason in ["caller_gone", "deadline"] {
        metrics::counter!("maip_skipped_total", "reason" => reason).absolute(0);
    }
    metrics::counter!("maip_grpc_answers_total", "code" => "OK").absolute(0);
    for reason in ["counts", "malformed"] {
        metrics::counter!("maip_grpc_decode_rejected_total", "reason" => reason).absolute(0);
    }
    for port in ["http", "grpc"] {
        metrics::counter!("maip_connections_refused_total", "port" => port).absolute(0);
        metrics::counter!("maip_connections_evicted_total", "port" => port).absolute(0);
        metrics::counter!("maip_tls_handshake_failures_total", "port" => port).absolute(0);
        metrics::gauge!("maip_connections_open", "port" => port).increment(0.0);
    }
    for outcome in ["registered", "refused"] {
        metrics::counter!("maip_map_registrations_total", "outcome" => outcome).absolute(0);
    }
    for name in [
        "maip_unauthenticated_total",
        "maip_admin_denied_total",
        "maip_tls_reloads_total",
        "maip_map_deletions_total",
        "maip_static_cache_evictions_total",
        "maip_vehicles_outside_map_total",
    ] {
        metrics::counter!(name).absolute(0);
    }
    metrics::gauge!("maip_queue_depth").set(0.0);
    maip_api::codec::on_rejection(|why| {
        metrics::counter!("maip_grpc_decode_rejected_total", "reason" => why).increment(1);
    });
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

    /// When the request arrived.
    pub fn received(&self) -> std::time::Instant {
        self.received
    }

    pub fn answered(mut self, error: Option<&ServeError>) {
        self.done = true;
        let took = self.received.elapsed();
        record(self.transport, self.rpc, error, took);
        log(self.transport, self.rpc, error, took, None);
    }

    /// As [`Counted::answered`], for a prediction: its line also names the map, the vehicles
    /// answered and the server's timings.
    pub fn predicted<T>(mut self, result: Result<&Answered<T>, &ServeError>) {
        self.done = true;
        let took = self.received.elapsed();
        record(self.transport, self.rpc, result.err(), took);
        log(
            self.transport,
            self.rpc,
            result.err(),
            took,
            result
                .ok()
                .map(|a| (a.map_id.as_str(), a.vehicles, &a.timings)),
        );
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
}

/// Milliseconds to the microsecond, as a log line shows them.
fn round3(ms: f64) -> f64 {
    (ms * 1e3).round() / 1e3
}

/// The request's one log line: INFO whatever its outcome (ERROR for an internal error), in
/// the transport's span (the request id).
fn log(
    transport: &'static str,
    rpc: &'static str,
    error: Option<&ServeError>,
    took: Duration,
    answer: Option<(&str, usize, &pb::Timings)>,
) {
    let code = error.map_or("OK", ServeError::code_name);
    let ms = round3(took.as_secs_f64() * 1e3);
    match (error, answer) {
        (Some(e @ ServeError::Internal(_)), _) => {
            tracing::error!(transport, rpc, code, ms, error = %e, "request failed")
        }
        (Some(e), _) => tracing::info!(transport, rpc, code, ms, error = %e, "request refused"),
        (None, Some((map, vehicles, t))) => {
            tracing::info!(
                transport,
                rpc,
                code,
                ms,
                map,
                vehicles,
                features_ms = round3(t.features_ms),
                queue_ms = round3(t.queue_ms),
                inference_ms = round3(t.inference_ms),
                "request answered"
            )
        }
        (None, None) => tracing::info!(transport, rpc, code, ms, "request answered"),
    }
}
