//! KServe's open inference protocol v2, its metadata and readiness calls (the tensor `/infer`
//! call is not served: `/v1/predict` is): `/v2`, `/v2/models/{name}[/versions/{v}][/ready]`.
//! Errors in OIP's own body, `{"error": …}`.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};

use maip_api::v1 as pb;

use crate::serve::engine::Engine;
use crate::serve::error::quote;

/// KServe open inference protocol v2: the server's metadata.
#[utoipa::path(get, path = "/v2", responses((status = 200, description = "Server metadata (OIP v2: name, version, extensions)")))]
pub(super) async fn server_metadata() -> Json<serde_json::Value> {
    Json(serde_json::json!({
        "name": "maip",
        "version": env!("CARGO_PKG_VERSION"),
        "extensions": [],
    }))
}

/// OIP v2's error body.
fn error(status: StatusCode, message: String) -> Response {
    (status, Json(serde_json::json!({ "error": message }))).into_response()
}

/// The served model by OIP name, optionally at a version: the name is the network's
/// (`GET /v1/model`'s `name`), the version the artifact's.
fn served_model(
    engine: &Engine,
    name: &str,
    version: Option<&str>,
) -> Result<pb::GetModelInfoResponse, Response> {
    let info = engine.model_info();
    if name != info.name {
        return Err(error(
            StatusCode::NOT_FOUND,
            format!(
                "no model {}: this server serves {:?}",
                quote(name),
                info.name
            ),
        ));
    }
    if let Some(v) = version
        && v != info.version
    {
        return Err(error(
            StatusCode::NOT_FOUND,
            format!(
                "no version {} of {:?}: this server serves {:?}",
                quote(v),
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
fn metadata(engine: &Engine, info: &pb::GetModelInfoResponse) -> serde_json::Value {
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
pub(super) async fn model_metadata(
    State(engine): State<Engine>,
    Path(name): Path<String>,
) -> Response {
    match served_model(&engine, &name, None) {
        Ok(info) => Json(metadata(&engine, &info)).into_response(),
        Err(r) => r,
    }
}

pub(super) async fn model_version_metadata(
    State(engine): State<Engine>,
    Path((name, version)): Path<(String, String)>,
) -> Response {
    match served_model(&engine, &name, Some(&version)) {
        Ok(info) => Json(metadata(&engine, &info)).into_response(),
        Err(r) => r,
    }
}

fn readiness(engine: &Engine, name: &str, version: Option<&str>) -> Response {
    match served_model(engine, name, version) {
        Ok(_) if engine.is_ready() => StatusCode::OK.into_response(),
        Ok(_) => error(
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
pub(super) async fn model_ready(
    State(engine): State<Engine>,
    Path(name): Path<String>,
) -> Response {
    readiness(&engine, &name, None)
}

pub(super) async fn model_version_ready(
    State(engine): State<Engine>,
    Path((name, version)): Path<(String, String)>,
) -> Response {
    readiness(&engine, &name, Some(&version))
}
