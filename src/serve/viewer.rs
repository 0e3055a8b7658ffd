//! `/viewer`: a page that draws a served map and plays a scene through `/v1/predict`, frame by
//! frame, with every vehicle's K futures. Plain HTML, CSS and one JavaScript module, built
//! into the binary (`include_str!`): no bundler, no CDN, nothing fetched but this server's own
//! API. The page's code is in `viewer/`; what it does is in docs/service.md.

use axum::extract::RawQuery;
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

/// `/viewer` is the page's directory: its files are relative to `/viewer/`. The query goes
/// along (`?map=…`, `?example=…` pick what the page opens with).
async fn to_the_page(RawQuery(query): RawQuery) -> Redirect {
    match query {
        Some(q) if !q.is_empty() => Redirect::permanent(&format!("/viewer/?{q}")),
        _ => Redirect::permanent("/viewer/"),
    }
}

/// The page and its two files. Open routes (the page holds no data; the API it calls needs a
/// key where the server has keys, which the page asks for).
pub fn routes<S: Clone + Send + Sync + 'static>() -> axum::Router<S> {
    axum::Router::new()
        .route("/viewer", get(to_the_page))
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

#[cfg(test)]
mod tests {
    use axum::body::Body;
    use axum::http::{Request, StatusCode};
    use tower::ServiceExt;

    async fn location(uri: &str) -> (StatusCode, String) {
        let res = super::routes::<()>()
            .oneshot(Request::get(uri).body(Body::empty()).unwrap())
            .await
            .unwrap();
        let at = res.headers()[axum::http::header::LOCATION]
            .to_str()
            .unwrap();
        (res.status(), at.to_owned())
    }

    /// A link to the viewer with what it should open (`/viewer?map=five-arm`) keeps it through
    /// the redirect to the page's directory; it was dropped.
    #[tokio::test]
    async fn the_redirect_to_the_page_keeps_the_query() {
        let moved = StatusCode::PERMANENT_REDIRECT;
        assert_eq!(location("/viewer").await, (moved, "/viewer/".into()));
        assert_eq!(
            location("/viewer?map=five-arm&example=x").await,
            (moved, "/viewer/?map=five-arm&example=x".into())
        );
        assert_eq!(location("/viewer?").await, (moved, "/viewer/".into()));
    }
}
