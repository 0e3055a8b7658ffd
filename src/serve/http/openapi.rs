//! The OpenAPI document, generated from the handlers' `#[utoipa::path]` attributes and the
//! proto's messages (maip-api's schemas): served at `/openapi.json`, checked in as
//! `docs/openapi.json`.

use axum::response::IntoResponse;
use utoipa::OpenApi;

use super::{maps, oip, predict, probes};

#[derive(OpenApi)]
#[openapi(
    info(
        title = "maip",
        description = "Multi-agent interactive trajectory prediction (MAIP) at urban intersections: K sampled futures per vehicle."
    ),
    paths(predict::predict, maps::maps, maps::map, maps::map_geometry, maps::examples,
        maps::example, maps::register_map, maps::delete_map, predict::model,
        probes::health, probes::live, probes::ready,
        oip::server_metadata, oip::model_metadata, oip::model_ready),
    // Each path's tag is its handler's module; these say what the groups are.
    tags(
        (name = "predict", description = "K sampled futures per vehicle, and the model that makes them"),
        (name = "maps", description = "The served maps, their geometry, the shipped example scenes, and map administration"),
        (name = "probes", description = "Readiness and liveness"),
        (name = "oip", description = "KServe's open inference protocol v2: metadata and readiness"),
    ),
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

/// `GET /openapi.json`.
pub(super) async fn openapi() -> impl IntoResponse {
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
