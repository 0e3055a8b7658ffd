//! The HTTP/JSON transport (axum): `POST /v1/predict`, `GET /v1/maps`, `GET /v1/model`,
//! map administration (`PUT`, `GET`, `DELETE /v1/maps/{id}`), health (`/health`), KServe's
//! open inference protocol v2 (`/v2`, `/v2/health/{live,ready}`, `/v2/models/{name}[/ready]`),
//! `/metrics` and the OpenAPI document. Thin: each handler parses, calls the engine, and
//! answers.
//!
//! What every route gets, outermost first: a request id (`x-request-id`, made if absent) on
//! the request, its span and its answer; CORS where origins are configured; gzip or zstd
//! answers for a client that accepts them; a JSON error body on every error, the router's own
//! 404 / 405 and the layers' 413 / 415 included; 413 from a declared length; gzip and zstd
//! request bodies (the limits count the bytes after inflating); the API key check
//! ([`super::access`]).

use std::time::{Duration, Instant};

use axum::Json;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::{DefaultBodyLimit, Path, Query, State};
use axum::http::{HeaderMap, HeaderName, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post, put};
use tower_http::compression::CompressionLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::decompression::RequestDecompressionLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::TraceLayer;
use utoipa::OpenApi;

use maip_api::v1 as pb;

use super::access::{ApiKeys, Need};
use super::engine::Engine;
use super::error::ServeError;
use super::telemetry;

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

#[derive(OpenApi)]
#[openapi(
    info(
        title = "maip",
        description = "Multi-agent interactive trajectory prediction (MAIP) at urban intersections: K sampled futures per vehicle."
    ),
    paths(predict, maps, map, map_geometry, examples, example, register_map, delete_map, model,
        health, live, ready,
        server_metadata, model_metadata, model_ready),
    modifiers(&AdminToken)
)]
pub struct ApiDoc;

/// The admin calls' bearer token, as a security scheme.
struct AdminToken;

impl utoipa::Modify for AdminToken {
    fn modify(&self, openapi: &mut utoipa::openapi::OpenApi) {
        use utoipa::openapi::security::{HttpAuthScheme, HttpBuilder, SecurityScheme};
        openapi
            .components
            .get_or_insert_with(Default::default)
            .add_security_scheme(
                "api_key",
                SecurityScheme::Http(
                    HttpBuilder::new()
                        .scheme(HttpAuthScheme::Bearer)
                        .description(Some(
                            "One of the server's --api-key / MAIP_API_KEY (only where it has \
                             any; the admin token is one too)",
                        ))
                        .build(),
                ),
            );
        openapi
            .components
            .get_or_insert_with(Default::default)
            .add_security_scheme(
                "admin_token",
                SecurityScheme::Http(
                    HttpBuilder::new()
                        .scheme(HttpAuthScheme::Bearer)
                        .description(Some("The server's --admin-token / MAIP_ADMIN_TOKEN"))
                        .build(),
                ),
            );
    }
}

/// The OpenAPI document, as `GET /openapi.json` serves it (and `docs/openapi.json` holds it).
pub fn openapi_json() -> String {
    ApiDoc::openapi()
        .to_pretty_json()
        .expect("the document serialises")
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
    pub keys: ApiKeys,
    /// CORS origins (`*`: any); empty: no CORS.
    pub cors_allow_origins: Vec<String>,
}

/// Every route, and the layers the module's doc lists.
pub fn router(engine: Engine, options: HttpOptions) -> axum::Router {
    let x_request_id = HeaderName::from_static("x-request-id");
    let limits = options.limits;
    let routes = axum::Router::new()
        .route("/v1/predict", post(predict))
        .route("/v1/maps", get(maps))
        .route(
            "/v1/maps/{id}",
            put(register_map)
                .get(map)
                .delete(delete_map)
                .with_state((engine.clone(), limits.register)),
        )
        .route("/v1/maps/{id}/geometry", get(map_geometry))
        .route("/v1/examples", get(examples))
        .route("/v1/examples/{id}", get(example))
        .route("/v1/model", get(model))
        .route("/health", get(health))
        .route("/v2", get(server_metadata))
        .route("/v2/health/live", get(live))
        .route("/v2/health/ready", get(ready))
        .route("/v2/models/{name}", get(model_metadata))
        .route("/v2/models/{name}/ready", get(model_ready))
        .route(
            "/v2/models/{name}/versions/{version}",
            get(model_version_metadata),
        )
        .route(
            "/v2/models/{name}/versions/{version}/ready",
            get(model_version_ready),
        )
        .route("/metrics", get(metrics))
        .route("/openapi.json", get(openapi))
        .merge(super::viewer::routes())
        .layer(axum::middleware::from_fn_with_state(
            std::sync::Arc::new(options.keys),
            require_key,
        ))
        .layer(DefaultBodyLimit::max(limits.predict))
        .layer(RequestDecompressionLayer::new())
        .layer(axum::middleware::from_fn_with_state(
            limits,
            declared_length,
        ))
        .layer(axum::middleware::from_fn(json_errors))
        .layer(CompressionLayer::new());
    let routes = match cors(&options.cors_allow_origins) {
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

/// The CORS layer for `origins` (checked by [`super::Settings::check`]): the methods and
/// headers the API uses, and the answer headers a page may read (request id, retry hint,
/// timings). No credentials mode: keys travel in `authorization`, which is allowed.
fn cors(origins: &[String]) -> Option<CorsLayer> {
    use axum::http::{Method, header};
    if origins.is_empty() {
        return None;
    }
    let allow = if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(origins.iter().filter_map(|o| HeaderValue::from_str(o).ok()))
    };
    Some(
        CorsLayer::new()
            .allow_origin(allow)
            .allow_methods([Method::GET, Method::POST, Method::PUT, Method::DELETE])
            .allow_headers([
                header::CONTENT_TYPE,
                header::CONTENT_ENCODING,
                header::AUTHORIZATION,
                HeaderName::from_static("x-request-id"),
                HeaderName::from_static(TIMEOUT_HEADER),
            ])
            .expose_headers([
                HeaderName::from_static("x-request-id"),
                header::RETRY_AFTER,
                HeaderName::from_static("x-queue-time"),
                HeaderName::from_static("x-inference-time"),
                HeaderName::from_static("x-features-time"),
                HeaderName::from_static("x-total-time"),
            ])
            .max_age(Duration::from_secs(3600)),
    )
}

/// The API key check, for the routes that need one ([`super::access::need`]).
async fn require_key(
    State(keys): State<std::sync::Arc<ApiKeys>>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    if keys.required()
        && super::access::need(req.method(), req.uri().path()) == Need::Key
        && let Err(e) = keys.check(bearer(req.headers()))
    {
        return e.into_response();
    }
    next.run(req).await
}

/// Every error answer as JSON (`ErrorBody`): the handlers' already are; this gives the
/// router's 404 and 405 (its `Allow` header kept), the decompression layer's 415 and the
/// health probes' 503 the same shape, so a client reads one kind of error body.
async fn json_errors(req: axum::extract::Request, next: axum::middleware::Next) -> Response {
    let method = req.method().clone();
    let path = req.uri().path().to_owned();
    let response = next.run(req).await;
    let status = response.status();
    if !(status.is_client_error() || status.is_server_error()) {
        return response;
    }
    let json = response
        .headers()
        .get(axum::http::header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.starts_with("application/json"));
    if json {
        return response;
    }
    let code = match status.as_u16() {
        401 => "UNAUTHENTICATED",
        403 => "PERMISSION_DENIED",
        404 => "NOT_FOUND",
        405 => "UNIMPLEMENTED",
        408 | 504 => "DEADLINE_EXCEEDED",
        413 | 429 => "RESOURCE_EXHAUSTED",
        503 => "UNAVAILABLE",
        400..=499 => "INVALID_ARGUMENT",
        _ => "INTERNAL",
    };
    let reason = status.canonical_reason().unwrap_or("error");
    let message = match status {
        StatusCode::NOT_FOUND => format!("no route {}", super::error::quote(&path)),
        StatusCode::METHOD_NOT_ALLOWED => {
            format!("{method} is not a method of {}", super::error::quote(&path))
        }
        StatusCode::UNSUPPORTED_MEDIA_TYPE => {
            "unsupported Content-Encoding (gzip, zstd or none)".to_owned()
        }
        _ => reason.to_owned(),
    };
    let (mut parts, _) = response.into_parts();
    parts.headers.remove(axum::http::header::CONTENT_LENGTH);
    parts.headers.remove(axum::http::header::CONTENT_TYPE);
    (
        parts,
        Json(pb::ErrorBody {
            code: code.into(),
            message,
            retry_after_ms: None,
        }),
    )
        .into_response()
}

/// 413 from the declared Content-Length, before any of the body is read. (axum's limit counts
/// the bytes as they come: a client that declares 100 MB and sends 1 KB would hold the request
/// open until it gave up.)
async fn declared_length(
    State(limits): State<BodyLimits>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let max = limits.of(req.method(), req.uri().path());
    let declared = req
        .headers()
        .get(axum::http::header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    match declared {
        Some(n) if n > max as u64 => ServeError::TooLarge(format!(
            "the body declares {n} bytes; at most {max} (--max-body-bytes, --max-net-bytes)"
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
async fn predict(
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

/// The maps this server serves.
#[utoipa::path(get, path = "/v1/maps", security((), ("api_key" = [])), responses((status = 200, description = "The served maps", body = pb::ListMapsResponse)))]
async fn maps(State(engine): State<Engine>) -> Json<pb::ListMapsResponse> {
    Json(engine.maps())
}

/// One served map.
#[utoipa::path(get, path = "/v1/maps/{id}", params(("id" = String, Path, description = "Map id")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "The map", body = pb::MapInfo), (status = 404, description = "Not served", body = pb::ErrorBody)))]
async fn map(
    State((engine, _)): State<(Engine, usize)>,
    Path(id): Path<String>,
) -> Result<Json<pb::MapInfo>, ServeError> {
    Ok(Json(engine.map(&id)?.info()))
}

/// A served map's geometry, to draw it: its lanes (centre lines, widths, roles, the movements
/// they allow, stop lines), crosswalks, signal heads with their groups, sidewalks, walking
/// areas and junction outlines, in the map's frame.
#[utoipa::path(get, path = "/v1/maps/{id}/geometry", params(("id" = String, Path, description = "Map id")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "The map's geometry", body = pb::MapGeometry), (status = 404, description = "Not served", body = pb::ErrorBody)))]
async fn map_geometry(
    State(engine): State<Engine>,
    Path(id): Path<String>,
) -> Result<Json<pb::MapGeometry>, ServeError> {
    Ok(Json(engine.map_geometry(&id)?))
}

/// The example scenes the server ships: recorded episodes at its maps.
#[utoipa::path(get, path = "/v1/examples", security((), ("api_key" = [])),
    responses((status = 200, description = "The examples", body = pb::ListExamplesResponse)))]
async fn examples(State(engine): State<Engine>) -> Json<pb::ListExamplesResponse> {
    Json(engine.examples())
}

/// One example scene, every frame as clients send them (any T_h consecutive frames make a
/// prediction request; the frames after them are what happened).
#[utoipa::path(get, path = "/v1/examples/{id}", params(("id" = String, Path, description = "Example id")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "The example", body = pb::Example), (status = 404, description = "No such example", body = pb::ErrorBody)))]
async fn example(
    State(engine): State<Engine>,
    Path(id): Path<String>,
) -> Result<Json<pb::Example>, ServeError> {
    let example = engine.example(&id)?;
    Ok(Json(pb::Example::clone(&example)))
}

/// A raw net's registration, in the query (the JSON body carries the same fields).
#[derive(Debug, serde::Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct RegisterQuery {
    junction: Option<String>,
    area_half_size_m: Option<f64>,
}

fn content_type(headers: &HeaderMap) -> String {
    headers
        .get(axum::http::header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .map(|m| m.trim().to_ascii_lowercase())
        .unwrap_or_default()
}

/// The registration a `PUT /v1/maps/{id}` carries: JSON (RegisterMapRequest's mapping, `net`
/// base64), or the net itself (XML or gzip) with `junction` and `areaHalfSizeM` in the query.
fn registration(
    id: String,
    headers: &HeaderMap,
    query: RegisterQuery,
    body: Bytes,
) -> Result<pb::RegisterMapRequest, ServeError> {
    let ct = content_type(headers);
    let json = ct == "application/json" || ct.ends_with("+json");
    let raw = matches!(
        ct.as_str(),
        "application/xml"
            | "text/xml"
            | "application/gzip"
            | "application/x-gzip"
            | "application/octet-stream"
    );
    if json {
        if query.junction.is_some() || query.area_half_size_m.is_some() {
            return Err(ServeError::Malformed(
                "with a JSON body, the registration's fields go in the body, not the query".into(),
            ));
        }
        let mut req = Json::<pb::RegisterMapRequest>::from_bytes(&body)
            .map(|Json(r)| r)
            .map_err(|r| rejection(r.status(), r.body_text()))?;
        if !req.map_id.is_empty() && req.map_id != id {
            return Err(ServeError::invalid(
                "mapId",
                format!(
                    "{} differs from the path's {}",
                    super::error::quote(&req.map_id),
                    super::error::quote(&id)
                ),
            ));
        }
        req.map_id = id;
        Ok(req)
    } else if raw {
        Ok(pb::RegisterMapRequest {
            map_id: id,
            net: body.to_vec(),
            junction: query.junction.unwrap_or_default(),
            area_half_size_m: query.area_half_size_m.unwrap_or(0.0),
            signal_groups: Vec::new(),
        })
    } else {
        Err(ServeError::Malformed(
            "a map registration is `Content-Type: application/json` (RegisterMapRequest), or \
             the net itself as application/xml or application/gzip"
                .into(),
        ))
    }
}

/// Registers a map, or replaces a registered one (needs the admin token).
#[utoipa::path(put, path = "/v1/maps/{id}",
    params(
        ("id" = String, Path, description = "Map id: 1..64 of [A-Za-z0-9._-]"),
        ("junction" = Option<String>, Query, description = "With a raw net body: the junction the map is centred on"),
        ("areaHalfSizeM" = Option<f64>, Query, description = "With a raw net body: half the area's side, m (default: the model's grid)"),
    ),
    request_body(content = pb::RegisterMapRequest, description = "JSON; or the net itself as application/xml / application/gzip with the query's fields"),
    security(("admin_token" = [])),
    responses(
        (status = 201, description = "Registered", body = pb::RegisterMapResponse),
        (status = 200, description = "A registered map replaced", body = pb::RegisterMapResponse),
        (status = 400, description = "Malformed body", body = pb::ErrorBody),
        (status = 401, description = "No admin token", body = pb::ErrorBody),
        (status = 403, description = "Another token, or administration off", body = pb::ErrorBody),
        (status = 409, description = "The id is a shipped map's", body = pb::ErrorBody),
        (status = 413, description = "Body over the limit", body = pb::ErrorBody),
        (status = 422, description = "The map does not build; the message says why", body = pb::ErrorBody),
    ))]
async fn register_map(
    State((engine, limit)): State<(Engine, usize)>,
    Path(id): Path<String>,
    headers: HeaderMap,
    query: Result<Query<RegisterQuery>, axum::extract::rejection::QueryRejection>,
    body: axum::body::Body,
) -> Response {
    let counted = telemetry::Counted::new("http", "RegisterMap", Instant::now());
    let result = async {
        // Authorised before a byte of the body is read.
        engine.authorize(bearer(&headers))?;
        let query = query.map_err(|e| ServeError::Malformed(e.body_text()))?.0;
        let body = axum::body::to_bytes(body, limit).await.map_err(|_| {
            ServeError::TooLarge(format!("the body is over the limit of {limit} bytes"))
        })?;
        let req = registration(id, &headers, query, body)?;
        engine.register_map(req).await
    }
    .await;
    counted.answered(result.as_ref().err());
    match result {
        Ok(r) => {
            let status = if r.replaced {
                StatusCode::OK
            } else {
                StatusCode::CREATED
            };
            let location = r
                .map
                .as_ref()
                .and_then(|m| HeaderValue::from_str(&format!("/v1/maps/{}", m.id)).ok());
            let mut response = (status, Json(r)).into_response();
            if let Some(l) = location {
                response
                    .headers_mut()
                    .insert(axum::http::header::LOCATION, l);
            }
            response
        }
        Err(e) => e.into_response(),
    }
}

/// Stops serving a registered map and removes it from the store (needs the admin token).
#[utoipa::path(delete, path = "/v1/maps/{id}", params(("id" = String, Path, description = "Map id")),
    security(("admin_token" = [])),
    responses(
        (status = 200, description = "Deleted: the version that was served", body = pb::DeleteMapResponse),
        (status = 401, description = "No admin token", body = pb::ErrorBody),
        (status = 403, description = "Another token, or administration off", body = pb::ErrorBody),
        (status = 404, description = "Not served", body = pb::ErrorBody),
        (status = 409, description = "A shipped map", body = pb::ErrorBody),
    ))]
async fn delete_map(
    State((engine, _)): State<(Engine, usize)>,
    Path(id): Path<String>,
    headers: HeaderMap,
) -> Response {
    let counted = telemetry::Counted::new("http", "DeleteMap", Instant::now());
    let result = async {
        engine.authorize(bearer(&headers))?;
        engine.delete_map(&id).await
    }
    .await;
    counted.answered(result.as_ref().err());
    match result {
        Ok(r) => Json(r).into_response(),
        Err(e) => e.into_response(),
    }
}

fn bearer(headers: &HeaderMap) -> Option<&[u8]> {
    headers
        .get(axum::http::header::AUTHORIZATION)
        .map(|v| v.as_bytes())
}

/// The model this server runs.
#[utoipa::path(get, path = "/v1/model", security((), ("api_key" = [])), responses((status = 200, description = "The model", body = pb::GetModelInfoResponse)))]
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

/// KServe open inference protocol v2: the server's metadata.
#[utoipa::path(get, path = "/v2", responses((status = 200, description = "Server metadata (OIP v2: name, version, extensions)")))]
async fn server_metadata() -> Json<serde_json::Value> {
    Json(serde_json::json!({
        "name": "maip",
        "version": env!("CARGO_PKG_VERSION"),
        "extensions": [],
    }))
}

/// OIP v2's error body.
fn oip_error(status: StatusCode, message: String) -> Response {
    (status, Json(serde_json::json!({ "error": message }))).into_response()
}

/// The served model by OIP name, optionally at a version: the name is the network's
/// (`GET /v1/model`'s `name`), the version the artifact's.
fn oip_model(
    engine: &Engine,
    name: &str,
    version: Option<&str>,
) -> Result<pb::GetModelInfoResponse, Response> {
    let info = engine.model_info();
    if name != info.name {
        return Err(oip_error(
            StatusCode::NOT_FOUND,
            format!(
                "no model {}: this server serves {:?}",
                super::error::quote(name),
                info.name
            ),
        ));
    }
    if let Some(v) = version
        && v != info.version
    {
        return Err(oip_error(
            StatusCode::NOT_FOUND,
            format!(
                "no version {} of {:?}: this server serves {:?}",
                super::error::quote(v),
                info.name,
                info.version
            ),
        ));
    }
    Ok(info)
}

/// OIP's model metadata: the request and answer as tensors — a scene of T_h frames in, and per
/// vehicle K sampled futures of T_p points (t, speed, yaw, x, y) out; -1 where a request
/// decides the size. (The tensor `/infer` call is not served: `/v1/predict` is.)
fn oip_metadata(engine: &Engine, info: &pb::GetModelInfoResponse) -> serde_json::Value {
    serde_json::json!({
        "name": info.name,
        "versions": [info.version],
        "platform": format!("burn_{}", info.backend),
        "inputs": [
            {"name": "frames", "datatype": "BYTES", "shape": [info.history_frames]},
            {"name": "map_id", "datatype": "BYTES", "shape": [1]},
        ],
        "outputs": [
            {"name": "trajectories", "datatype": "FP64",
             "shape": [-1, -1, info.horizon_frames, 5]},
        ],
        "parameters": {
            "maps": engine.maps().maps.into_iter().map(|m| m.id).collect::<Vec<_>>(),
            "dt": info.dt,
            "default_samples": info.default_samples,
            "max_samples": info.max_samples,
        },
    })
}

/// OIP v2 model metadata.
#[utoipa::path(get, path = "/v2/models/{name}", params(("name" = String, Path, description = "The model's name (GET /v1/model's name)")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "Model metadata (OIP v2)"), (status = 404, description = "Another model (OIP error body)")))]
async fn model_metadata(State(engine): State<Engine>, Path(name): Path<String>) -> Response {
    match oip_model(&engine, &name, None) {
        Ok(info) => Json(oip_metadata(&engine, &info)).into_response(),
        Err(r) => r,
    }
}

async fn model_version_metadata(
    State(engine): State<Engine>,
    Path((name, version)): Path<(String, String)>,
) -> Response {
    match oip_model(&engine, &name, Some(&version)) {
        Ok(info) => Json(oip_metadata(&engine, &info)).into_response(),
        Err(r) => r,
    }
}

fn oip_ready(engine: &Engine, name: &str, version: Option<&str>) -> Response {
    match oip_model(engine, name, version) {
        Ok(_) if engine.is_ready() => StatusCode::OK.into_response(),
        Ok(_) => oip_error(
            StatusCode::SERVICE_UNAVAILABLE,
            "the model is not ready (starting, or shutting down)".into(),
        ),
        Err(r) => r,
    }
}

/// OIP v2 model readiness: 200 ready, 503 starting or shutting down, 404 another model.
#[utoipa::path(get, path = "/v2/models/{name}/ready", params(("name" = String, Path, description = "The model's name")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "Ready"), (status = 503, description = "Starting or shutting down"), (status = 404, description = "Another model")))]
async fn model_ready(State(engine): State<Engine>, Path(name): Path<String>) -> Response {
    oip_ready(&engine, &name, None)
}

async fn model_version_ready(
    State(engine): State<Engine>,
    Path((name, version)): Path<(String, String)>,
) -> Response {
    oip_ready(&engine, &name, Some(&version))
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
            "/v1/maps/{id}",
            "/v1/model",
            "/health",
            "/v2/health/live",
            "/v2/health/ready",
            "/v2",
            "/v2/models/{name}",
            "/v2/models/{name}/ready",
        ] {
            assert!(doc["paths"][path].is_object(), "{path} missing");
        }
        assert!(doc["components"]["schemas"]["PredictRequest"].is_object());
        assert!(doc["components"]["schemas"]["RegisterMapRequest"].is_object());
        assert!(doc["components"]["securitySchemes"]["admin_token"].is_object());
        assert!(doc["components"]["securitySchemes"]["api_key"].is_object());
        for method in ["put", "get", "delete"] {
            assert!(
                doc["paths"]["/v1/maps/{id}"][method].is_object(),
                "{method}"
            );
        }
    }
}
