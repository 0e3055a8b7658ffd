//! Every way a request can fail, and the one table that maps each to an HTTP status and a
//! gRPC code. Messages are safe to show a client: they name the field or limit, never an
//! internal path.

use std::time::Duration;

use axum::http::StatusCode;
use maip_api::v1 as pb;

/// Characters of a client's id quoted back in an error ([`quote`]).
pub const QUOTED_ID_CHARS: usize = 64;
/// Characters of an error message, at most (a gRPC status travels in a header: a long one
/// turns into RESOURCE_EXHAUSTED on the client, which then retries as if overloaded).
pub const MAX_MESSAGE_CHARS: usize = 512;

/// A client's id as an error quotes it: `{:?}`-escaped (control characters shown, not sent),
/// cut to [`QUOTED_ID_CHARS`] with its length said.
pub fn quote(id: &str) -> String {
    let n = id.chars().count();
    if n <= QUOTED_ID_CHARS {
        format!("{id:?}")
    } else {
        let head: String = id.chars().take(QUOTED_ID_CHARS).collect();
        format!("{head:?}… ({n} characters)")
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ServeError {
    /// The request is well-formed but breaks a rule; the message names the field.
    #[error("{field}: {message}")]
    InvalidArgument { field: String, message: String },
    #[error("{0}")]
    NotFound(String),
    /// Over the concurrency limit, the queue's capacity or its time budget: try again after
    /// `retry_after` (HTTP `Retry-After`, gRPC `grpc-retry-pushback-ms`).
    #[error("{message}")]
    Overloaded {
        message: String,
        retry_after: Duration,
    },
    #[error("the deadline passed before the prediction was ready")]
    DeadlineExceeded,
    /// Body over the size limit (HTTP 413; gRPC refuses it in its decoder).
    #[error("{0}")]
    TooLarge(String),
    /// Not JSON, or JSON of another shape.
    #[error("{0}")]
    Malformed(String),
    /// Shutting down, or not ready yet.
    #[error("{0}")]
    Unavailable(String),
    /// An admin call without credentials (HTTP 401 with `WWW-Authenticate: Bearer`).
    #[error("{0}")]
    Unauthenticated(String),
    /// An admin call with the wrong token, or administration off.
    #[error("{0}")]
    PermissionDenied(String),
    /// The call conflicts with the server's state (replacing a shipped map): HTTP 409.
    #[error("{0}")]
    FailedPrecondition(String),
    #[error("internal error: {0}")]
    Internal(String),
}

impl ServeError {
    pub fn overloaded(message: impl Into<String>, retry_after: Duration) -> Self {
        Self::Overloaded {
            message: message.into(),
            retry_after,
        }
    }

    /// How long an overloaded client should wait before trying again.
    pub fn retry_after(&self) -> Option<Duration> {
        match self {
            Self::Overloaded { retry_after, .. } => Some(*retry_after),
            _ => None,
        }
    }

    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::InvalidArgument {
            field: field.into(),
            message: message.into(),
        }
    }

    pub fn http_status(&self) -> StatusCode {
        match self {
            Self::InvalidArgument { .. } => StatusCode::UNPROCESSABLE_ENTITY,
            Self::NotFound(_) => StatusCode::NOT_FOUND,
            Self::Overloaded { .. } => StatusCode::TOO_MANY_REQUESTS,
            Self::DeadlineExceeded => StatusCode::GATEWAY_TIMEOUT,
            Self::TooLarge(_) => StatusCode::PAYLOAD_TOO_LARGE,
            Self::Malformed(_) => StatusCode::BAD_REQUEST,
            Self::Unavailable(_) => StatusCode::SERVICE_UNAVAILABLE,
            Self::Unauthenticated(_) => StatusCode::UNAUTHORIZED,
            Self::PermissionDenied(_) => StatusCode::FORBIDDEN,
            Self::FailedPrecondition(_) => StatusCode::CONFLICT,
            Self::Internal(_) => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }

    pub fn grpc_code(&self) -> tonic::Code {
        match self {
            Self::InvalidArgument { .. } | Self::Malformed(_) => tonic::Code::InvalidArgument,
            Self::NotFound(_) => tonic::Code::NotFound,
            Self::Overloaded { .. } | Self::TooLarge(_) => tonic::Code::ResourceExhausted,
            Self::DeadlineExceeded => tonic::Code::DeadlineExceeded,
            Self::Unavailable(_) => tonic::Code::Unavailable,
            Self::Unauthenticated(_) => tonic::Code::Unauthenticated,
            Self::PermissionDenied(_) => tonic::Code::PermissionDenied,
            Self::FailedPrecondition(_) => tonic::Code::FailedPrecondition,
            Self::Internal(_) => tonic::Code::Internal,
        }
    }

    /// What a client is told: the message, cut to [`MAX_MESSAGE_CHARS`].
    pub fn message(&self) -> String {
        let m = self.to_string();
        if m.chars().count() <= MAX_MESSAGE_CHARS {
            return m;
        }
        let mut cut: String = m.chars().take(MAX_MESSAGE_CHARS - 1).collect();
        cut.push('…');
        cut
    }

    /// The HTTP error body, and a refused stream frame's error.
    pub fn body(&self) -> pb::ErrorBody {
        pb::ErrorBody {
            code: self.code_name().to_owned(),
            message: self.message(),
            retry_after_ms: self.retry_after().map(retry_after_ms),
        }
    }

    /// The label of the `code` metric and of the HTTP error body: the gRPC status name.
    pub fn code_name(&self) -> &'static str {
        match self.grpc_code() {
            tonic::Code::InvalidArgument => "INVALID_ARGUMENT",
            tonic::Code::NotFound => "NOT_FOUND",
            tonic::Code::ResourceExhausted => "RESOURCE_EXHAUSTED",
            tonic::Code::DeadlineExceeded => "DEADLINE_EXCEEDED",
            tonic::Code::Unavailable => "UNAVAILABLE",
            tonic::Code::Unauthenticated => "UNAUTHENTICATED",
            tonic::Code::PermissionDenied => "PERMISSION_DENIED",
            tonic::Code::FailedPrecondition => "FAILED_PRECONDITION",
            _ => "INTERNAL",
        }
    }
}

impl From<ServeError> for tonic::Status {
    /// With the retry hint of gRPC's retry design (A6), `grpc-retry-pushback-ms`, on an
    /// overload.
    fn from(e: ServeError) -> Self {
        let mut status = tonic::Status::new(e.grpc_code(), e.message());
        if let Some(after) = e.retry_after() {
            status.metadata_mut().insert(
                "grpc-retry-pushback-ms",
                u64::from(retry_after_ms(after)).into(),
            );
        }
        status
    }
}

/// A retry hint in milliseconds (`grpc-retry-pushback-ms`, `ErrorBody.retry_after_ms`), at
/// least 1: 0 would read as "at once".
pub fn retry_after_ms(after: Duration) -> u32 {
    after.as_millis().clamp(1, u32::MAX as u128) as u32
}

/// `Retry-After` in whole seconds (HTTP's unit), at least 1.
pub fn retry_after_seconds(after: Duration) -> u64 {
    after.as_secs_f64().ceil().max(1.0) as u64
}
