//! Prediction (`POST /v1/predict`) and the model it runs (`GET /v1/model`).

use std::time::{Duration, Instant};

use axum::Json;
use axum::body::Bytes;
use axum::extract::State;
use axum::extract::rejection::BytesRejection;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};

use maip_api::v1 as pb;

use super::{TIMEOUT_HEADER, content_type, is_json, rejection};
use crate::serve::engine::Engine;
use crate::serve::error::ServeError;
use crate::serve::telemetry;

/// The request's deadline from [`TIMEOUT_HEADER`], counted from its arrival.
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

/// The body as a request: JSON by its content type, its arrays counted before it is parsed
/// (`maip_api::prescan`: an empty `{}` is 3 bytes and ~100 parsed), then parsed (axum's
/// messages name the path of what does not fit the schema).
fn parse(headers: &HeaderMap, body: &Bytes) -> Result<pb::PredictRequest, ServeError> {
    if !is_json(&content_type(headers)) {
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
    security((), ("api_key" = [])),
    request_body = pb::PredictRequest,
    params(("x-request-timeout-ms" = Option<u64>, Header, description = "Deadline in ms; past it the answer is 504")),
    responses(
        (status = 200, description = "K sampled trajectories per vehicle", body = pb::PredictResponse),
        (status = 400, description = "Malformed JSON", body = pb::ErrorBody),
        (status = 401, description = "The server has API keys and the request none of them", body = pb::ErrorBody),
        (status = 404, description = "Unknown map", body = pb::ErrorBody),
        (status = 413, description = "Body over the limit", body = pb::ErrorBody),
        (status = 422, description = "A field breaks a rule; the message names it", body = pb::ErrorBody),
        (status = 429, description = "Over the concurrency limit, the queue's capacity, or an expected wait over the queue-time budget or the deadline; retry after the body's `retryAfterMs` (or `Retry-After`, in whole seconds)", body = pb::ErrorBody,
            headers(("Retry-After" = u64, description = "Seconds to wait before retrying: the backlog's expected drain time, at least 1"))),
        (status = 504, description = "The deadline passed", body = pb::ErrorBody),
    )
)]
pub(super) async fn predict(
    State(engine): State<Engine>,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Response {
    let received = Instant::now();
    let counted = telemetry::Counted::new("http", "Predict", received);
    let result = async {
        let body = body.map_err(|r| rejection(r.status(), r.body_text()))?;
        let deadline = deadline(&headers, received)?;
        // The queue-time budget before the body is parsed and validated: under overload most
        // requests are refused, and a refusal then costs no parsing (the engine checks again
        // after). The body is read first all the same: an HTTP/1 connection whose request
        // body is left unread cannot carry the client's next request.
        engine.check_wait(deadline)?;
        // Written as JSON where it is built (the answer pool), off the async threads.
        engine
            .predict_as(parse(&headers, &body)?, deadline, |a| {
                serde_json::to_vec(&a)
            })
            .await?
            .transpose()
            .map_err(|e| ServeError::Internal(format!("writing the answer: {e}")))
    }
    .await;
    counted.predicted(result.as_ref());
    match result {
        Ok(r) => {
            let t = r.timings;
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
            h.insert(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            );
            (h, r.answer).into_response()
        }
        Err(e) => e.into_response(),
    }
}

/// The model this server runs.
#[utoipa::path(get, path = "/v1/model", security((), ("api_key" = [])), responses((status = 200, description = "The model", body = pb::GetModelInfoResponse)))]
pub(super) async fn model(State(engine): State<Engine>) -> Json<pb::GetModelInfoResponse> {
    Json(engine.model_info())
}
