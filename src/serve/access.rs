//! Who may call what, on both ports alike.
//!
//! - **Open**: health (`/health`, `/v2/health/*`, `grpc.health.v1`), `/metrics`, the OpenAPI
//!   document, KServe's server metadata (`/v2`) and reflection — what probes, scrapers and
//!   tools call without credentials.
//! - **A key** (when the server has any, `--api-key`): prediction and the reads — `/v1/predict`,
//!   `/v1/maps`, `GET /v1/maps/{id}`, `/v1/model`, `/v2/models/…`; every `maip.v1.Predictor`
//!   call. The admin token counts as a key.
//! - **The admin token**: `PUT` / `DELETE /v1/maps/{id}`, `maip.v1.MapAdmin` ([`super::admin`]).
//!
//! Keys are kept as SHA-256 digests and a presented key is compared with every one in constant
//! time, so neither a key's bytes nor its length show in the time a refusal takes.

use axum::http::Method;
use sha2::{Digest, Sha256};
use subtle::ConstantTimeEq;

use super::error::ServeError;

/// What a request needs, by its method and path (HTTP).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    Open,
    Key,
    /// Checked by the admin handlers themselves, before the body is read.
    AdminToken,
}

/// The HTTP routes' needs; the gRPC port says the same by service (the predictor is
/// intercepted, health and reflection are not).
pub fn need(method: &Method, path: &str) -> Need {
    let admin =
        (method == Method::PUT || method == Method::DELETE) && path.starts_with("/v1/maps/");
    if admin {
        Need::AdminToken
    } else if path.starts_with("/v1/") || path.starts_with("/v2/models") {
        Need::Key
    } else {
        Need::Open
    }
}

/// The server's API keys (none: prediction is open).
#[derive(Clone, Default)]
pub struct ApiKeys {
    digests: Vec<[u8; 32]>,
}

impl std::fmt::Debug for ApiKeys {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ApiKeys")
            .field("keys", &self.digests.len())
            .finish()
    }
}

fn digest(bytes: &[u8]) -> [u8; 32] {
    Sha256::digest(bytes).into()
}

impl ApiKeys {
    /// The non-empty `keys`, and the admin token (which may do everything a key may). With no
    /// key at all, nothing is checked, whatever the admin token.
    pub fn new<'a>(keys: impl IntoIterator<Item = &'a str>, admin_token: Option<&str>) -> Self {
        let mut digests: Vec<[u8; 32]> = keys
            .into_iter()
            .filter(|k| !k.is_empty())
            .map(|k| digest(k.as_bytes()))
            .collect();
        if !digests.is_empty()
            && let Some(t) = admin_token.filter(|t| !t.is_empty())
        {
            digests.push(digest(t.as_bytes()));
        }
        Self { digests }
    }

    /// Whether prediction needs a key.
    pub fn required(&self) -> bool {
        !self.digests.is_empty()
    }

    /// The `authorization` header's check: `Bearer <key>` with one of the keys.
    pub fn check(&self, authorization: Option<&[u8]>) -> Result<(), ServeError> {
        if !self.required() {
            return Ok(());
        }
        let refused = |message: &str| {
            metrics::counter!("maip_unauthenticated_total").increment(1);
            Err(ServeError::Unauthenticated(message.into()))
        };
        let Some(given) = authorization else {
            return refused("this server needs an API key: authorization: Bearer <key>");
        };
        let Some(given) = given
            .strip_prefix(b"Bearer ")
            .or_else(|| given.strip_prefix(b"bearer "))
        else {
            return refused("the authorization is not a bearer token (Bearer <key>)");
        };
        let given = digest(given);
        // Every digest compared, none skipped: the time does not say which matched.
        let matched = self
            .digests
            .iter()
            .fold(subtle::Choice::from(0), |acc, d| acc | d.ct_eq(&given));
        if bool::from(matched) {
            Ok(())
        } else {
            refused("the API key is not one of this server's")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn routes_need_what_the_module_says() {
        let get = Method::GET;
        for open in [
            "/health",
            "/v2/health/live",
            "/v2/health/ready",
            "/v2",
            "/metrics",
            "/openapi.json",
        ] {
            assert_eq!(need(&get, open), Need::Open, "{open}");
        }
        for keyed in [
            "/v1/predict",
            "/v1/maps",
            "/v1/maps/intersection",
            "/v1/model",
            "/v2/models/maip",
            "/v2/models/maip/ready",
        ] {
            assert_eq!(need(&get, keyed), Need::Key, "{keyed}");
        }
        assert_eq!(need(&Method::PUT, "/v1/maps/x"), Need::AdminToken);
        assert_eq!(need(&Method::DELETE, "/v1/maps/x"), Need::AdminToken);
        assert_eq!(need(&Method::POST, "/v1/predict"), Need::Key);
    }

    #[test]
    fn keys_are_checked_only_when_there_are_some() {
        let open = ApiKeys::new([""], Some("admin"));
        assert!(!open.required());
        assert!(open.check(None).is_ok());

        let keys = ApiKeys::new(["k1", "k2"], Some("admin"));
        assert!(keys.required());
        for ok in ["Bearer k1", "Bearer k2", "bearer k2", "Bearer admin"] {
            assert!(keys.check(Some(ok.as_bytes())).is_ok(), "{ok}");
        }
        for bad in ["Bearer k3", "Bearer ", "k1", "Basic azE6", "Bearer k1 "] {
            let e = keys.check(Some(bad.as_bytes())).unwrap_err();
            assert!(matches!(e, ServeError::Unauthenticated(_)), "{bad}: {e:?}");
        }
        assert!(matches!(
            keys.check(None),
            Err(ServeError::Unauthenticated(_))
        ));
    }
}
