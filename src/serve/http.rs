//! The HTTP/JSON transport (axum): `POST /v1/predict`, `GET /v1/maps`, `GET /v1/model`,
//! health (`/health`, KServe's `/v2/health/live` and `/v2/health/ready`), `/metrics` and the
//! OpenAPI document. Thin: each handler parses, calls the engine, and answers.

use std::time::{Duration, Instant};

use axum::Json;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::{HeaderMap, HeaderName, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::TraceLayer;
use utoipa::OpenApi;

use maip_api::v1 as pb;

use super::engine::Engine;
use super::error::ServeError;
use super::telemetry;

/// The header that sets a request's deadline, in milliseconds from its arrival.
pub const TIMEOUT_HEADER: &str = "x-request-timeout-ms";

impl IntoResponse for ServeError {
    fn into_response(self) -> Response {
        let mut response = (self.http_status(), Json(self.body())).into_response();
        if let Some(after) = self.retry_after() {
            response.headers_mut().insert(
                axum::http::header::RETRY_AFTER,
                super::error::retry_after_seconds(after).into(),
            );
        }
        response
    }
}

#[derive(OpenApi)]
#[openapi(
    info(
        title = "maip",
        description = "Multi-agent interactive trajectory prediction (MAIP) at urban intersections: K sampled futures per vehicle."
    ),
    paths(predict, maps, model, health, live, ready)
)]
pub struct ApiDoc;

/// The OpenAPI document, as `GET /openapi.json` serves it (and `docs/openapi.json` holds it).
pub fn openapi_json() -> String {
    ApiDoc::openapi()
        .to_pretty_json()
        .expect("the document serialises")
}

/// Every route, with a request id (`x-request-id`, made if absent) on every request and span.
pub fn router(engine: Engine, max_body_bytes: usize) -> axum::Router {
    let x_request_id = HeaderName::from_static("x-request-id");
    axum::Router::new()
        .route("/v1/predict", post(predict))
        .route("/v1/maps", get(maps))
        .route("/v1/model", get(model))
        .route("/health", get(health))
        .route("/v2/health/live", get(live))
        .route("/v2/health/ready", get(ready))
        .route("/metrics", get(metrics))
        .route("/openapi.json", get(openapi))
        .layer(DefaultBodyLimit::max(max_body_bytes))
        .layer(axum::middleware::from_fn_with_state(
            max_body_bytes,
            declared_length,
        ))
        .layer(PropagateRequestIdLayer::new(x_request_id.clone()))
        .layer(TraceLayer::new_for_http().make_span_with(|req: &axum::http::Request<_>| {
            let id = req
                .headers()
                .get("x-request-id")
                .and_then(|v| v.to_str().ok())
                .unwrap_or("-");
            tracing::info_span!("http", method = %req.method(), path = %req.uri().path(), request_id = %id)
        }))
        .layer(SetRequestIdLayer::new(x_request_id, MakeRequestUuid))
        .with_state(engine)
}

/// 413 from the declared Content-Length, before any of the body is read. (axum's limit counts
/// the bytes as they come: a client that declares 100 MB and sends 1 KB would hold the request
/// open until it gave up.)
async fn declared_length(
    State(max): State<usize>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let declared = req
        .headers()
        .get(axum::http::header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    match declared {
        Some(n) if n > max as u64 => ServeError::TooLarge(format!(
            "the body declares {n} bytes; at most {max} (--max-body-bytes)"
        ))
        .into_response(),
        _ => next.run(req).await,
    }
}

fn deadline(headers: &HeaderMap, received: Instant) -> Result<Option<Instant>, ServeError> {
    let Some(v) = headers.get(TIMEOUT_HEADER) else {
        return Ok(None);
    };
    let ms: u64 = v
        .to_str()
        .ok()
        .and_then(|s| s.trim().parse().ok())
        .filter(|ms| *ms > 0)
        .ok_or_else(|| {
            ServeError::invalid(
                TIMEOUT_HEADER,
                "must be a positive whole number of milliseconds",
            )
        })?;
    Ok(Some(received + Duration::from_millis(ms)))
}

fn rejection(status: StatusCode, text: String) -> ServeError {
    if status == StatusCode::PAYLOAD_TOO_LARGE {
        ServeError::TooLarge("the request body is over the server's limit".into())
    } else {
        ServeError::Malformed(text)
    }
}

/// The body as a request: JSON by its content type, its arrays counted before it is parsed
/// (`maip_api::prescan`: an empty `{}` is 3 bytes and ~100 parsed), then parsed (axum's
/// messages name the path of what does not fit the schema).
fn parse(headers: &HeaderMap, body: &Bytes) -> Result<pb::PredictRequest, ServeError> {
    let json = headers
        .get(axum::http::header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .is_some_and(|m| {
            let m = m.trim();
            m.eq_ignore_ascii_case("application/json") || m.ends_with("+json")
        });
    if !json {
        return Err(ServeError::Malformed(
            "Expected request with `Content-Type: application/json`".into(),
        ));
    }
    maip_api::prescan::json_request(body).map_err(|e| ServeError::invalid(e.field, e.message))?;
    Json::<pb::PredictRequest>::from_bytes(body)
        .map(|Json(r)| r)
        .map_err(|r| rejection(r.status(), r.body_text()))
}

/// Predict K futures for every vehicle of a scene.
#[utoipa::path(
    post,
    path = "/v1/predict",
    request_body = pb::PredictRequest,
    params(("x-request-timeout-ms" = Option<u64>, Header, description = "Deadline in ms; past it the answer is 504")),
    responses(
        (status = 200, description = "K sampled trajectories per vehicle", body = pb::PredictResponse),
        (status = 400, description = "Malformed JSON", body = pb::ErrorBody),
        (status = 404, description = "Unknown map", body = pb::ErrorBody),
        (status = 413, description = "Body over the limit", body = pb::ErrorBody),
        (status = 422, description = "A field breaks a rule; the message names it", body = pb::ErrorBody),
        (status = 429, description = "Over the concurrency limit, the queue's capacity, or an expected wait over the queue-time budget or the deadline; retry after `Retry-After` seconds", body = pb::ErrorBody,
            headers(("Retry-After" = u64, description = "Seconds to wait before retrying: the backlog's expected drain time, at least 1"))),
        (status = 504, description = "The deadline passed", body = pb::ErrorBody),
    )
)]
async fn predict(
    State(engine): State<Engine>,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Response {
    let received = Instant::now();
    let counted = telemetry::Counted::new("http", "Predict", received);
    let result = async {
        let req = parse(
            &headers,
            &body.map_err(|r| rejection(r.status(), r.body_text()))?,
        )?;
        engine.predict(req, deadline(&headers, received)?).await
    }
    .await;
    counted.answered(result.as_ref().err());
    match result {
        Ok(r) => {
            let t = r.timings.unwrap_or_default();
            let mut h = HeaderMap::new();
            for (name, ms) in [
                ("x-queue-time", t.queue_ms),
                ("x-inference-time", t.inference_ms),
                ("x-features-time", t.features_ms),
                ("x-total-time", t.total_ms),
            ] {
                if let Ok(v) = HeaderValue::from_str(&format!("{ms:.3}")) {
                    h.insert(name, v);
                }
            }
            (h, Json(r)).into_response()
        }
        Err(e) => e.into_response(),
    }
}

/// The maps this server serves.
#[utoipa::path(get, path = "/v1/maps", responses((status = 200, description = "The served maps", body = pb::ListMapsResponse)))]
async fn maps(State(engine): State<Engine>) -> Json<pb::ListMapsResponse> {
    Json(engine.maps())
}

/// The model this server runs.
#[utoipa::path(get, path = "/v1/model", responses((status = 200, description = "The model", body = pb::GetModelInfoResponse)))]
async fn model(State(engine): State<Engine>) -> Json<pb::GetModelInfoResponse> {
    Json(engine.model_info())
}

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
async fn health(State(engine): State<Engine>) -> StatusCode {
    readiness(&engine)
}

/// 200 while the process serves HTTP (KServe's liveness).
#[utoipa::path(get, path = "/v2/health/live", responses((status = 200, description = "Alive")))]
async fn live() -> StatusCode {
    StatusCode::OK
}

/// KServe's readiness: as `/health`.
#[utoipa::path(get, path = "/v2/health/ready", responses((status = 200, description = "Ready"), (status = 503, description = "Starting or shutting down")))]
async fn ready(State(engine): State<Engine>) -> StatusCode {
    readiness(&engine)
}

async fn metrics(State(engine): State<Engine>) -> impl IntoResponse {
    // Read at each scrape: admitted requests (HTTP and gRPC) not yet answered.
    metrics::gauge!("maip_requests_in_flight").set(engine.in_flight() as f64);
    // The overload estimate: vehicles admitted ahead of a new request, and its expected wait.
    let backlog = engine.backlog();
    metrics::gauge!("maip_backlog_vehicles").set(backlog.vehicles() as f64);
    metrics::gauge!("maip_expected_wait_seconds").set(backlog.expected_wait().as_secs_f64());
    (
        [(
            axum::http::header::CONTENT_TYPE,
            "text/plain; version=0.0.4",
        )],
        telemetry::prometheus().render(),
    )
}

async fn openapi() -> impl IntoResponse {
    (
        [(axum::http::header::CONTENT_TYPE, "application/json")],
        openapi_json(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/openapi.json is what the server serves; `MAIP_WRITE_OPENAPI=1 cargo test --lib
    /// openapi` rewrites it after an API change.
    #[test]
    fn the_checked_in_openapi_document_is_current() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/openapi.json");
        let now = openapi_json() + "\n";
        if std::env::var_os("MAIP_WRITE_OPENAPI").is_some() {
            std::fs::write(path, &now).unwrap();
        }
        let checked_in = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            checked_in == now,
            "docs/openapi.json is stale: MAIP_WRITE_OPENAPI=1 cargo test --lib openapi"
        );
        let doc: serde_json::Value = serde_json::from_str(&now).unwrap();
        for path in [
            "/v1/predict",
            "/v1/maps",
            "/v1/model",
            "/health",
            "/v2/health/live",
            "/v2/health/ready",
        ] {
            assert!(doc["paths"][path].is_object(), "{path} missing");
        }
        assert!(doc["components"]["schemas"]["PredictRequest"].is_object());
    }
}
