//! The served maps and examples (`GET /v1/maps[/{id}[/geometry]]`, `GET /v1/examples[/{id}]`)
//! and map administration (`PUT`, `DELETE /v1/maps/{id}`, behind the admin token).

use std::time::Instant;

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, Query, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};

use maip_api::v1 as pb;

use super::{bearer, content_type, is_json, rejection};
use crate::serve::engine::Engine;
use crate::serve::error::{ServeError, quote};
use crate::serve::telemetry;

/// The maps this server serves.
#[utoipa::path(get, path = "/v1/maps", security((), ("api_key" = [])), responses((status = 200, description = "The served maps", body = pb::ListMapsResponse)))]
pub(super) async fn maps(State(engine): State<Engine>) -> Json<pb::ListMapsResponse> {
    Json(engine.maps())
}

/// One served map.
#[utoipa::path(get, path = "/v1/maps/{id}", params(("id" = String, Path, description = "Map id")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "The map", body = pb::MapInfo), (status = 404, description = "Not served", body = pb::ErrorBody)))]
pub(super) async fn map(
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
pub(super) async fn map_geometry(
    State(engine): State<Engine>,
    Path(id): Path<String>,
) -> Result<Json<pb::MapGeometry>, ServeError> {
    Ok(Json(engine.map_geometry(&id)?))
}

/// The example scenes the server ships: recorded episodes at its maps.
#[utoipa::path(get, path = "/v1/examples", security((), ("api_key" = [])),
    responses((status = 200, description = "The examples", body = pb::ListExamplesResponse)))]
pub(super) async fn examples(State(engine): State<Engine>) -> Json<pb::ListExamplesResponse> {
    Json(engine.examples())
}

/// One example scene, every frame as clients send them (any T_h consecutive frames make a
/// prediction request; the frames after them are what happened).
#[utoipa::path(get, path = "/v1/examples/{id}", params(("id" = String, Path, description = "Example id")),
    security((), ("api_key" = [])),
    responses((status = 200, description = "The example", body = pb::Example), (status = 404, description = "No such example", body = pb::ErrorBody)))]
pub(super) async fn example(
    State(engine): State<Engine>,
    Path(id): Path<String>,
) -> Result<Json<pb::Example>, ServeError> {
    let example = engine.example(&id)?;
    Ok(Json(pb::Example::clone(&example)))
}

/// A raw net's registration, in the query (the JSON body carries the same fields).
#[derive(Debug, serde::Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub(super) struct RegisterQuery {
    junction: Option<String>,
    area_half_size_m: Option<f64>,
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
    let json = is_json(&ct);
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
                    quote(&req.map_id),
                    quote(&id)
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
pub(super) async fn register_map(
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
pub(super) async fn delete_map(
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
