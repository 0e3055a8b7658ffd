//! The layers every route passes ([`super::router`] stacks them): CORS, the API key check, JSON
//! error bodies for the router's and the layers' own errors, 413 from a declared length, 408
//! for a body that does not arrive in time.

use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::task::{Context, Poll};
use std::time::Duration;

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderName, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use tower_http::cors::{AllowOrigin, CorsLayer};

use maip_api::v1 as pb;

use super::{BodyLimits, TIMEOUT_HEADER, bearer};
use crate::serve::access::{ApiKeys, Need};
use crate::serve::error::{ServeError, quote};

/// The CORS layer for `origins` (checked by [`crate::serve::Settings::check`]): the methods and
/// headers the API uses, and the answer headers a page may read (request id, retry hint,
/// timings). No credentials mode: keys travel in `authorization`, which is allowed.
pub(super) fn cors(origins: &[String]) -> Option<CorsLayer> {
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

/// The API key check, for the routes that need one ([`crate::serve::access::need`]).
pub(super) async fn require_key(
    State(keys): State<std::sync::Arc<ApiKeys>>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    if keys.required()
        && crate::serve::access::need(req.method(), req.uri().path()) == Need::Key
        && let Err(e) = keys.check(bearer(req.headers()))
    {
        return e.into_response();
    }
    next.run(req).await
}

/// Every error answer as JSON (`ErrorBody`): the handlers' already are; this gives the
/// router's 404 and 405 (its `Allow` header kept), the decompression layer's 415 and the
/// health probes' 503 the same shape, so a client reads one kind of error body.
pub(super) async fn json_errors(
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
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
        StatusCode::NOT_FOUND => format!("no route {}", quote(&path)),
        StatusCode::METHOD_NOT_ALLOWED => {
            format!("{method} is not a method of {}", quote(&path))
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
pub(super) async fn declared_length(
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

/// Every request body must have arrived whole `timeout` after its head: past it the handler's
/// read fails, the answer is 408 and an HTTP/1 connection is closed after it (a body that
/// stops arriving would otherwise hold its connection, and its slot under the cap, for as long
/// as the client likes). The deadline is one for the whole body, not per chunk, so a body
/// trickled a byte at a time meets it too.
pub(super) async fn body_deadline(
    State(timeout): State<Duration>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let expired = Arc::new(AtomicBool::new(false));
    let (parts, body) = req.into_parts();
    let version = parts.version;
    let body = Deadlined {
        inner: body,
        sleep: Box::pin(tokio::time::sleep(timeout)),
        expired: expired.clone(),
    };
    let req = axum::extract::Request::from_parts(parts, axum::body::Body::new(body));
    let answer = next.run(req).await;
    if !expired.load(Ordering::Acquire) {
        return answer;
    }
    let mut refused = (
        StatusCode::REQUEST_TIMEOUT,
        Json(pb::ErrorBody {
            code: "DEADLINE_EXCEEDED".into(),
            message: format!(
                "the request body did not arrive within {} ms (--body-timeout-ms)",
                timeout.as_millis()
            ),
            retry_after_ms: None,
        }),
    )
        .into_response();
    if version <= axum::http::Version::HTTP_11 {
        refused.headers_mut().insert(
            axum::http::header::CONNECTION,
            HeaderValue::from_static("close"),
        );
    }
    refused
}

/// A request body that fails once its deadline passes (and says so in `expired`).
struct Deadlined {
    inner: axum::body::Body,
    sleep: Pin<Box<tokio::time::Sleep>>,
    expired: Arc<AtomicBool>,
}

impl axum::body::HttpBody for Deadlined {
    type Data = axum::body::Bytes;
    type Error = axum::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<hyper::body::Frame<Self::Data>, Self::Error>>> {
        if self.expired.load(Ordering::Acquire) {
            return Poll::Ready(None);
        }
        if let Poll::Ready(frame) = Pin::new(&mut self.inner).poll_frame(cx) {
            return Poll::Ready(frame);
        }
        if self.sleep.as_mut().poll(cx).is_ready() {
            self.expired.store(true, Ordering::Release);
            return Poll::Ready(Some(Err(axum::Error::new(BodyTimedOut))));
        }
        Poll::Pending
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> hyper::body::SizeHint {
        self.inner.size_hint()
    }
}

/// The error a body read gets past [`body_deadline`]'s deadline.
#[derive(Debug, thiserror::Error)]
#[error("the request body did not arrive in time")]
struct BodyTimedOut;
