//! `/viewer`: a page that draws a served map and plays a scene through `/v1/predict`, frame by
//! frame, with every vehicle's K futures. Plain HTML, CSS and one JavaScript module, built
//! into the binary (`include_str!`): no bundler, no CDN, nothing fetched but this server's own
//! API. The page's code is in `viewer/`; what it does is in docs/service.md.

use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::get;

const INDEX: &str = include_str!("viewer/index.html");
const SCRIPT: &str = include_str!("viewer/viewer.js");
const STYLE: &str = include_str!("viewer/viewer.css");

/// What the page may load: its own files and API, images it makes itself (a saved PNG).
const CSP: &str = "default-src 'none'; script-src 'self'; style-src 'self'; connect-src 'self'; \
    img-src 'self' data: blob:; form-action 'none'; frame-ancestors 'none'; base-uri 'none'";

fn asset(body: &'static str, content_type: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(content_type)),
            // The files change with the binary: revalidate rather than keep a stale page.
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
            (
                header::CONTENT_SECURITY_POLICY,
                HeaderValue::from_static(CSP),
            ),
            (
                header::X_CONTENT_TYPE_OPTIONS,
                HeaderValue::from_static("nosniff"),
            ),
        ],
        body,
    )
        .into_response()
}

/// The page and its two files. Open routes (the page holds no data; the API it calls needs a
/// key where the server has keys, which the page asks for).
pub fn routes<S: Clone + Send + Sync + 'static>() -> axum::Router<S> {
    axum::Router::new()
        .route("/viewer", get(|| async { Redirect::permanent("/viewer/") }))
        .route(
            "/viewer/",
            get(|| async { asset(INDEX, "text/html; charset=utf-8") }),
        )
        .route(
            "/viewer/viewer.js",
            get(|| async { asset(SCRIPT, "text/javascript; charset=utf-8") }),
        )
        .route(
            "/viewer/viewer.css",
            get(|| async { asset(STYLE, "text/css; charset=utf-8") }),
        )
}
