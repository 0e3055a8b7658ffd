//! Retries with exponential backoff for the calls a server refuses for now (429 /
//! RESOURCE_EXHAUSTED, 503 / UNAVAILABLE) or that found no connection: every call of this API
//! is safe to repeat (a prediction is a function of its request; registering and deleting a
//! map are idempotent). The wait is the server's hint (`grpc-retry-pushback-ms`, the HTTP
//! error body's `retryAfterMs`, else `Retry-After`) when it gives one, else `base · 2ⁿ` with
//! full jitter, at most `max`.

use std::future::Future;
use std::time::Duration;

use tonic::Code;

use crate::error::Error;

/// How many times to try, and how long to wait between tries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Retry {
    /// Tries in all (1: no retry).
    pub attempts: u32,
    pub base: Duration,
    pub max: Duration,
}

impl Default for Retry {
    /// Three tries, 50 ms doubling, at most 2 s apart.
    fn default() -> Self {
        Self {
            attempts: 3,
            base: Duration::from_millis(50),
            max: Duration::from_secs(2),
        }
    }
}

impl Retry {
    /// One try: what the load harness uses, as it counts refusals.
    pub const NONE: Self = Self {
        attempts: 1,
        base: Duration::ZERO,
        max: Duration::ZERO,
    };

    /// Whether `e` is worth another try.
    pub fn retryable(e: &Error) -> bool {
        match e {
            Error::Status { code, .. } => {
                matches!(code, Code::ResourceExhausted | Code::Unavailable) && !is_too_large(e)
            }
            Error::Connect { .. } => true,
            _ => false,
        }
    }

    /// The wait before try `n + 1` (n ≥ 1) after `e`.
    pub fn delay(&self, n: u32, e: &Error) -> Duration {
        if let Error::Status {
            retry_after: Some(hint),
            ..
        } = e
        {
            return *hint;
        }
        let exp = self
            .base
            .saturating_mul(1u32.checked_shl(n.saturating_sub(1)).unwrap_or(u32::MAX))
            .min(self.max);
        // Full jitter: uniform in [0, exp], so that refused clients do not come back together.
        exp.mul_f64(jitter())
    }

    /// Runs `call` until it succeeds, fails for good, or the tries are spent.
    pub async fn run<T, F, Fut>(&self, mut call: F) -> Result<T, Error>
    where
        F: FnMut() -> Fut,
        Fut: Future<Output = Result<T, Error>>,
    {
        let mut n = 1;
        loop {
            match call().await {
                Err(e) if n < self.attempts.max(1) && Self::retryable(&e) => {
                    let wait = self.delay(n, &e);
                    tracing::debug!(attempt = n, wait_ms = wait.as_millis() as u64, error = %e, "retrying");
                    tokio::time::sleep(wait).await;
                    n += 1;
                }
                other => return other,
            }
        }
    }
}

/// A body over the server's limit (HTTP 413) is RESOURCE_EXHAUSTED too, and never succeeds.
fn is_too_large(e: &Error) -> bool {
    matches!(
        e,
        Error::Status {
            http_status: Some(413),
            ..
        }
    )
}

/// A number in [0, 1) from the clock and a counter: enough to spread retries, no RNG crate.
fn jitter() -> f64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos() as u64);
    // splitmix64 of the two.
    let mut z = nanos ^ COUNTER.fetch_add(0x9e37_79b9_7f4a_7c15, Ordering::Relaxed);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status(code: Code, http: Option<u16>, hint: Option<u64>) -> Error {
        Error::Status {
            code,
            http_status: http,
            message: String::new(),
            retry_after: hint.map(Duration::from_millis),
        }
    }

    #[test]
    fn only_refusals_for_now_are_retried() {
        assert!(Retry::retryable(&status(
            Code::ResourceExhausted,
            Some(429),
            None
        )));
        assert!(Retry::retryable(&status(Code::Unavailable, None, None)));
        assert!(!Retry::retryable(&status(
            Code::ResourceExhausted,
            Some(413),
            None
        )));
        assert!(!Retry::retryable(&status(
            Code::InvalidArgument,
            None,
            None
        )));
        assert!(!Retry::retryable(&status(
            Code::DeadlineExceeded,
            None,
            None
        )));
    }

    #[test]
    fn the_server_hint_wins_else_jittered_doubling_within_max() {
        let r = Retry::default();
        let e = status(Code::ResourceExhausted, None, Some(700));
        assert_eq!(r.delay(1, &e), Duration::from_millis(700));
        let e = status(Code::Unavailable, None, None);
        for n in 1..10 {
            let d = r.delay(n, &e);
            let cap = (r.base * 2u32.pow(n - 1)).min(r.max);
            assert!(d <= cap, "try {n}: {d:?} over {cap:?}");
        }
    }

    #[tokio::test]
    async fn run_stops_at_success_or_after_the_tries() {
        let r = Retry {
            attempts: 3,
            base: Duration::from_millis(1),
            max: Duration::from_millis(2),
        };
        let mut calls = 0;
        let out: Result<u32, Error> = r
            .run(|| {
                calls += 1;
                let c = calls;
                async move {
                    if c < 3 {
                        Err(status(Code::Unavailable, None, None))
                    } else {
                        Ok(c)
                    }
                }
            })
            .await;
        assert_eq!(out.unwrap(), 3);
        let mut calls = 0;
        let out: Result<u32, Error> = r
            .run(|| {
                calls += 1;
                async { Err(status(Code::ResourceExhausted, Some(429), Some(1))) }
            })
            .await;
        assert!(out.is_err());
        assert_eq!(calls, 3);
        let mut calls = 0;
        let _ = r
            .run(|| {
                calls += 1;
                async { Err::<u32, _>(status(Code::InvalidArgument, Some(422), None)) }
            })
            .await;
        assert_eq!(calls, 1, "a client error is not retried");
    }
}
