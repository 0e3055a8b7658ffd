//! The client's one error type: a server's answer keeps its status code and message, so a
//! caller (and the load harness's error table) sees exactly what the server said.

use tonic::Code;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The server answered with an error. `http_status` is set for the HTTP transport.
    #[error("{}: {message}", code_name(*code))]
    Status {
        code: Code,
        http_status: Option<u16>,
        message: String,
        /// The server's retry hint with an overload: `grpc-retry-pushback-ms`, or over HTTP
        /// the error body's `retryAfterMs` (a stream frame's error too), else `Retry-After`.
        retry_after: Option<std::time::Duration>,
    },
    /// No connection could be made.
    #[error("connecting to {addr}: {message}")]
    Connect { addr: String, message: String },
    /// The connection failed mid-call.
    #[error("transport: {0}")]
    Transport(String),
    /// The answer was not what the API defines.
    #[error("unreadable answer: {0}")]
    Decode(String),
    /// The caller's own deadline passed (the harness's per-request timeout).
    #[error("no answer within {0:?}")]
    Timeout(std::time::Duration),
}

impl Error {
    /// The gRPC code of a server's answer.
    pub fn code(&self) -> Option<Code> {
        match self {
            Self::Status { code, .. } => Some(*code),
            _ => None,
        }
    }

    /// The server's retry hint, where it refused for now and gave one.
    pub fn retry_after(&self) -> Option<std::time::Duration> {
        match self {
            Self::Status { retry_after, .. } => *retry_after,
            _ => None,
        }
    }

    /// A short label for counting errors: the gRPC code name (with the HTTP status where
    /// there is one), or the kind of client-side failure.
    pub fn label(&self) -> String {
        match self {
            Self::Status {
                code,
                http_status: Some(h),
                ..
            } => format!("{} (HTTP {h})", code_name(*code)),
            Self::Status { code, .. } => code_name(*code).to_owned(),
            Self::Connect { .. } => "CONNECT".into(),
            Self::Transport(_) => "TRANSPORT".into(),
            Self::Decode(_) => "DECODE".into(),
            Self::Timeout(_) => "CLIENT_TIMEOUT".into(),
        }
    }
}

impl From<tonic::Status> for Error {
    fn from(s: tonic::Status) -> Self {
        // tonic reports a broken connection as UNAVAILABLE or UNKNOWN with a transport source;
        // keep the server's own statuses as they are.
        let retry_after = s
            .metadata()
            .get("grpc-retry-pushback-ms")
            .and_then(|v| v.to_str().ok()?.parse().ok())
            .map(std::time::Duration::from_millis);
        Self::Status {
            code: s.code(),
            http_status: None,
            message: s.message().to_owned(),
            retry_after,
        }
    }
}

/// The canonical name of a gRPC code, as the HTTP error body's `code` carries it.
pub fn code_name(c: Code) -> &'static str {
    match c {
        Code::Ok => "OK",
        Code::Cancelled => "CANCELLED",
        Code::Unknown => "UNKNOWN",
        Code::InvalidArgument => "INVALID_ARGUMENT",
        Code::DeadlineExceeded => "DEADLINE_EXCEEDED",
        Code::NotFound => "NOT_FOUND",
        Code::AlreadyExists => "ALREADY_EXISTS",
        Code::PermissionDenied => "PERMISSION_DENIED",
        Code::ResourceExhausted => "RESOURCE_EXHAUSTED",
        Code::FailedPrecondition => "FAILED_PRECONDITION",
        Code::Aborted => "ABORTED",
        Code::OutOfRange => "OUT_OF_RANGE",
        Code::Unimplemented => "UNIMPLEMENTED",
        Code::Internal => "INTERNAL",
        Code::Unavailable => "UNAVAILABLE",
        Code::DataLoss => "DATA_LOSS",
        Code::Unauthenticated => "UNAUTHENTICATED",
    }
}

/// The code an HTTP error body names, or the one its HTTP status stands for.
pub(crate) fn code_from_http(name: Option<&str>, status: u16) -> Code {
    const ALL: [Code; 17] = [
        Code::Ok,
        Code::Cancelled,
        Code::Unknown,
        Code::InvalidArgument,
        Code::DeadlineExceeded,
        Code::NotFound,
        Code::AlreadyExists,
        Code::PermissionDenied,
        Code::ResourceExhausted,
        Code::FailedPrecondition,
        Code::Aborted,
        Code::OutOfRange,
        Code::Unimplemented,
        Code::Internal,
        Code::Unavailable,
        Code::DataLoss,
        Code::Unauthenticated,
    ];
    if let Some(c) = name.and_then(|n| ALL.into_iter().find(|&c| code_name(c) == n)) {
        return c;
    }
    match status {
        400 | 422 => Code::InvalidArgument,
        401 => Code::Unauthenticated,
        403 => Code::PermissionDenied,
        404 => Code::NotFound,
        409 => Code::FailedPrecondition,
        413 | 429 => Code::ResourceExhausted,
        503 => Code::Unavailable,
        504 => Code::DeadlineExceeded,
        _ => Code::Unknown,
    }
}

/// An error with its causes, `: `-joined (tonic's and reqwest's transport errors say
/// little at the top: "error sending request").
pub(crate) fn source_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cur = c.source();
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn http_errors_keep_the_code_the_body_names() {
        assert_eq!(
            code_from_http(Some("INVALID_ARGUMENT"), 422),
            Code::InvalidArgument
        );
        assert_eq!(code_from_http(Some("OUT_OF_RANGE"), 422), Code::OutOfRange);
        // A body that is not ours (a proxy's): the status decides.
        assert_eq!(code_from_http(None, 429), Code::ResourceExhausted);
        assert_eq!(code_from_http(Some("nonsense"), 502), Code::Unknown);
    }

    #[test]
    fn labels_name_code_and_http_status() {
        let e = Error::Status {
            code: Code::NotFound,
            http_status: Some(404),
            message: "no map".into(),
            retry_after: None,
        };
        assert_eq!(e.label(), "NOT_FOUND (HTTP 404)");
        assert_eq!(e.to_string(), "NOT_FOUND: no map");
    }
}
