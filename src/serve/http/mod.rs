//! The HTTP/JSON transport (axum), thin over the engine: each handler parses, calls the
//! [`Engine`], and answers.
//!
//! - `predict`: `POST /v1/predict`, `GET /v1/model`;
//! - `maps`: `GET /v1/maps[/{id}[/geometry]]`, `GET /v1/examples[/{id}]`, and map
//!   administration (`PUT`, `DELETE /v1/maps/{id}`);
//! - `probes`: `/health`, `/v2/health/{live,ready}`, `/metrics`;
//! - `oip`: KServe's open inference protocol v2 (`/v2`, `/v2/models/{name}[/versions/{v}][/ready]`);
//! - `openapi`: the OpenAPI document (`/openapi.json`, `docs/openapi.json`);
//! - `layers`: what every route gets.
//!
//! The layers, outermost first: a request id (`x-request-id`, made if absent) on the request,
//! its span and its answer; CORS where origins are configured; gzip or zstd answers for a
//! client that accepts them; a JSON error body on every error, the router's own 404 / 405 and
//! the layers' 413 / 415 included; 413 from a declared length; gzip and zstd request bodies
//! (the limits count the bytes after inflating); the API key check ([`super::access`]).

mod layers;
mod maps;
mod oip;
mod openapi;
mod predict;
mod probes;

use axum::Json;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderMap, HeaderName, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post, put};
use tower_http::compression::CompressionLayer;
use tower_http::decompression::RequestDecompressionLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::TraceLayer;

use super::access::ApiKeys;
use super::engine::Engine;
use super::error::ServeError;

pub use openapi::{ApiDoc, openapi_json};

/// The header that sets a request's deadline, in milliseconds from its arrival.
pub const TIMEOUT_HEADER: &str = "x-request-timeout-ms";

impl IntoResponse for ServeError {
    fn into_response(self) -> Response {
        let mut response = (self.http_status(), Json(self.body())).into_response();
        if matches!(self, ServeError::Unauthenticated(_)) {
            response.headers_mut().insert(
                axum::http::header::WWW_AUTHENTICATE,
                HeaderValue::from_static("Bearer realm=\"maip\""),
            );
        }
        if let Some(after) = self.retry_after() {
            response.headers_mut().insert(
                axum::http::header::RETRY_AFTER,
                super::error::retry_after_seconds(after).into(),
            );
        }
        response
    }
}

/// The body limits: a prediction's, and a map registration's (a net, base64 in JSON).
#[derive(Debug, Clone, Copy)]
pub struct BodyLimits {
    pub predict: usize,
    pub register: usize,
}

impl BodyLimits {
    /// `max_net_bytes` as base64 (4/3) with room for the rest of the JSON.
    pub fn new(max_body_bytes: usize, max_net_bytes: usize) -> Self {
        Self {
            predict: max_body_bytes,
            register: (max_net_bytes / 3 * 4).saturating_add(64 << 10),
        }
    }

    fn of(&self, method: &axum::http::Method, path: &str) -> usize {
        if method == axum::http::Method::PUT && path.starts_with("/v1/maps/") {
            self.register
        } else {
            self.predict
        }
    }
}

/// What the HTTP port is configured with beyond the engine.
#[derive(Debug, Clone)]
pub struct HttpOptions {
    pub limits: BodyLimits,
    /// How long a request body may take to arrive after its head.
    pub body_timeout: std::time::Duration,
    pub keys: ApiKeys,
    /// CORS origins (`*`: any); empty: no CORS.
    pub cors_allow_origins: Vec<String>,
}

/// Every route, and the layers the module's doc lists.
pub fn router(engine: Engine, options: HttpOptions) -> axum::Router {
    let x_request_id = HeaderName::from_static("x-request-id");
    let limits = options.limits;
    let routes = axum::Router::new()
        .route("/v1/predict", post(predict::predict))
        .route("/v1/maps", get(maps::maps))
        .route(
            "/v1/maps/{id}",
            put(maps::register_map)
                .get(maps::map)
                .delete(maps::delete_map)
                .with_state((engine.clone(), limits.register)),
        )
        .route("/v1/maps/{id}/geometry", get(maps::map_geometry))
        .route("/v1/examples", get(maps::examples))
        .route("/v1/examples/{id}", get(maps::example))
        .route("/v1/model", get(predict::model))
        .route("/health", get(probes::health))
        .route("/v2", get(oip::server_metadata))
        .route("/v2/health/live", get(probes::live))
        .route("/v2/health/ready", get(probes::ready))
        .route("/v2/models/{name}", get(oip::model_metadata))
        .route("/v2/models/{name}/ready", get(oip::model_ready))
        .route(
            "/v2/models/{name}/versions/{version}",
            get(oip::model_version_metadata),
        )
        .route(
            "/v2/models/{name}/versions/{version}/ready",
            get(oip::model_version_ready),
        )
        .route("/metrics", get(probes::metrics))
        .route("/openapi.json", get(openapi::openapi))
        .merge(super::viewer::routes())
        .layer(axum::middleware::from_fn_with_state(
            std::sync::Arc::new(options.keys),
            layers::require_key,
        ))
        .layer(DefaultBodyLimit::max(limits.predict))
        .layer(RequestDecompressionLayer::new())
        .layer(axum::middleware::from_fn_with_state(
            limits,
            layers::declared_length,
        ))
        .layer(axum::middleware::from_fn_with_state(
            options.body_timeout,
            layers::body_deadline,
        ))
        .layer(axum::middleware::from_fn(layers::json_errors))
        .layer(CompressionLayer::new());
    let routes = match layers::cors(&options.cors_allow_origins) {
        Some(cors) => routes.layer(cors),
        None => routes,
    };
    routes
        .layer(PropagateRequestIdLayer::new(x_request_id.clone()))
        .layer(TraceLayer::new_for_http().make_span_with(|req: &axum::http::Request<_>| {
            let id = req
                .headers()
                .get("x-request-id")
                .and_then(|v| v.to_str().ok())
                .unwrap_or("-");
            let span = tracing::info_span!("http", method = %req.method(), path = %req.uri().path(), request_id = %id);
            super::otel::adopt_remote_parent(req.headers(), &span);
            span
        }))
        .layer(SetRequestIdLayer::new(x_request_id, MakeRequestUuid))
        .with_state(engine)
}

/// A body extractor's rejection as our error: 413 stays 413 (the limit's own message says
/// nothing a client can act on), anything else is a malformed body, axum's text kept (it names
/// the path of what does not fit the schema).
fn rejection(status: StatusCode, text: String) -> ServeError {
    if status == StatusCode::PAYLOAD_TOO_LARGE {
        ServeError::TooLarge("the request body is over the server's limit".into())
    } else {
        ServeError::Malformed(text)
    }
}

/// The media type of `Content-Type`, lowercased, without its parameters ("" when absent).
fn content_type(headers: &HeaderMap) -> String {
    headers
        .get(axum::http::header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .map(|m| m.trim().to_ascii_lowercase())
        .unwrap_or_default()
}

/// `application/json`, or a `+json` type.
fn is_json(media_type: &str) -> bool {
    media_type == "application/json" || media_type.ends_with("+json")
}

/// The `authorization` header's bytes, for the key and admin-token checks.
fn bearer(headers: &HeaderMap) -> Option<&[u8]> {
    headers
        .get(axum::http::header::AUTHORIZATION)
        .map(|v| v.as_bytes())
}
