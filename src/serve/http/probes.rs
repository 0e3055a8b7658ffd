//! Probes and metrics: `/health` and KServe's `/v2/health/{live,ready}` (readiness is false
//! until the model and every map's static features are loaded, and again while draining), and
//! Prometheus' `/metrics`.

use axum::extract::State;
use axum::http::StatusCode;
use axum::response::IntoResponse;

use crate::serve::engine::Engine;
use crate::serve::telemetry;

/// 200 when ready, else 503.
fn readiness(engine: &Engine) -> StatusCode {
    if engine.is_ready() {
        StatusCode::OK
    } else {
        StatusCode::SERVICE_UNAVAILABLE
    }
}

/// 200 once the model is loaded and every map's static features are cached; 503 before, and
/// again once shutdown begins.
#[utoipa::path(get, path = "/health", responses((status = 200, description = "Ready"), (status = 503, description = "Starting or shutting down")))]
pub(super) async fn health(State(engine): State<Engine>) -> StatusCode {
    readiness(&engine)
}

/// 200 while the process serves HTTP (KServe's liveness).
#[utoipa::path(get, path = "/v2/health/live", responses((status = 200, description = "Alive")))]
pub(super) async fn live() -> StatusCode {
    StatusCode::OK
}

/// KServe's readiness: as `/health`.
#[utoipa::path(get, path = "/v2/health/ready", responses((status = 200, description = "Ready"), (status = 503, description = "Starting or shutting down")))]
pub(super) async fn ready(State(engine): State<Engine>) -> StatusCode {
    readiness(&engine)
}

pub(super) async fn metrics(State(engine): State<Engine>) -> impl IntoResponse {
    // Read at each scrape: admitted requests (HTTP and gRPC) not yet answered.
    metrics::gauge!("maip_requests_in_flight").set(engine.in_flight() as f64);
    // The overload estimate: vehicles admitted ahead of a new request, and its expected wait.
    let backlog = engine.backlog();
    metrics::gauge!("maip_backlog_vehicles").set(backlog.vehicles() as f64);
    metrics::gauge!("maip_expected_wait_seconds").set(backlog.expected_wait().as_secs_f64());
    crate::serve::process::record();
    (
        [(
            axum::http::header::CONTENT_TYPE,
            "text/plain; version=0.0.4",
        )],
        telemetry::prometheus().render(),
    )
}
