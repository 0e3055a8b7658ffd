//! The HTTP/JSON transport: the same API types as JSON, errors read from the server's error
//! body (`{"code": "INVALID_ARGUMENT", "message": …}`).

use std::time::Duration;

use maip_api::v1 as api;
use serde::de::DeserializeOwned;

use crate::Options;
use crate::error::{Error, code_from_http, source_chain};

/// The header the server reads a deadline from, ms.
pub const TIMEOUT_HEADER: &str = "x-request-timeout-ms";

/// A client of one server's HTTP port. Cheap to clone (a shared connection pool).
#[derive(Debug, Clone)]
pub struct HttpClient {
    base: String,
    http: reqwest::Client,
    options: std::sync::Arc<Options>,
}

impl HttpClient {
    /// For `base` (`host:port` or `http://host:port`) with the default [`Options`]; connects
    /// on first use.
    pub fn new(base: &str) -> Result<Self, Error> {
        Self::with_options(base, &Options::default())
    }

    /// For `base` with `options`: `https://host:port` verifies the server against the
    /// system's roots and `options.ca_pem`; `host:port` and `http://` are plain.
    pub fn with_options(base: &str, options: &Options) -> Result<Self, Error> {
        let base = if base.contains("://") {
            base.trim_end_matches('/').to_owned()
        } else {
            format!("http://{base}")
        };
        let connect_err = |message: String| Error::Connect {
            addr: base.clone(),
            message,
        };
        let https = base.starts_with("https://");
        if !https && !base.starts_with("http://") {
            return Err(connect_err(
                "the base is host:port, http:// or https://".into(),
            ));
        }
        let tls = tls_config(https, options.ca_pem.as_deref()).map_err(connect_err)?;
        let http = reqwest::Client::builder()
            .tcp_nodelay(true)
            .connect_timeout(Duration::from_secs(5))
            .tls_backend_preconfigured(tls)
            .build()
            .map_err(|e| connect_err(source_chain(&e)))?;
        Ok(Self {
            base,
            http,
            options: std::sync::Arc::new(options.clone()),
        })
    }

    /// `r` with the key and the deadline (`timeout`, else the options'): the header the server
    /// reads, and the same limit on this side.
    fn keyed(
        &self,
        mut r: reqwest::RequestBuilder,
        timeout: Option<Duration>,
    ) -> reqwest::RequestBuilder {
        if let Some(key) = &self.options.api_key {
            r = r.bearer_auth(key);
        }
        if let Some(t) = timeout.or(self.options.timeout) {
            r = r
                .header(TIMEOUT_HEADER, t.as_millis().max(1).to_string())
                // The server answers 504 at the deadline; a little longer for that answer.
                .timeout(t + Duration::from_millis(500));
        }
        r
    }

    pub fn base(&self) -> &str {
        &self.base
    }

    /// One scene; `timeout` travels as `x-request-timeout-ms` (the server answers 504 past it).
    pub async fn predict(
        &self,
        req: &api::PredictRequest,
        timeout: Option<Duration>,
    ) -> Result<api::PredictResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = self.http.post(self.url("/v1/predict")).json(req);
                read(self.keyed(r, timeout).send().await).await
            })
            .await
    }

    /// `GET path` with the key, retried.
    async fn get<T: DeserializeOwned>(&self, url: String) -> Result<T, Error> {
        self.options
            .retry
            .run(|| async { read(self.keyed(self.http.get(&url), None).send().await).await })
            .await
    }

    pub async fn list_maps(&self) -> Result<api::ListMapsResponse, Error> {
        self.get(self.url("/v1/maps")).await
    }

    pub async fn model_info(&self) -> Result<api::GetModelInfoResponse, Error> {
        self.get(self.url("/v1/model")).await
    }

    /// `GET /v1/maps/{id}`.
    pub async fn map(&self, id: &str) -> Result<api::MapInfo, Error> {
        self.get(self.map_url(id)).await
    }

    /// `PUT /v1/maps/{id}` (the registration as JSON), with the server's admin token.
    pub async fn register_map(
        &self,
        req: &api::RegisterMapRequest,
        token: &str,
    ) -> Result<api::RegisterMapResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = self
                    .http
                    .put(self.map_url(&req.map_id))
                    .bearer_auth(token)
                    .json(req);
                read(r.send().await).await
            })
            .await
    }

    /// `DELETE /v1/maps/{id}`, with the server's admin token.
    pub async fn delete_map(&self, id: &str, token: &str) -> Result<api::DeleteMapResponse, Error> {
        self.options
            .retry
            .run(|| async {
                read(
                    self.http
                        .delete(self.map_url(id))
                        .bearer_auth(token)
                        .send()
                        .await,
                )
                .await
            })
            .await
    }

    fn map_url(&self, id: &str) -> String {
        // Map ids are [A-Za-z0-9._-]: nothing to escape in a path segment; the server refuses
        // others by name.
        self.url(&format!("/v1/maps/{id}"))
    }

    /// `GET /v2/health/ready`: true once the model is loaded and every map cached, false
    /// while starting or draining.
    pub async fn ready(&self) -> Result<bool, Error> {
        self.status_ok("/v2/health/ready").await
    }

    /// `GET /v2/health/live`: true while the process serves at all.
    pub async fn live(&self) -> Result<bool, Error> {
        self.status_ok("/v2/health/live").await
    }

    async fn status_ok(&self, path: &str) -> Result<bool, Error> {
        let r = self
            .http
            .get(self.url(path))
            .send()
            .await
            .map_err(transport)?;
        Ok(r.status().is_success())
    }

    fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }
}

/// rustls's configuration for this transport's connections: ring as its crypto, trusting the
/// system's roots and `ca_pem` where the base is `https://`, nothing where it is plain.
///
/// Ours, not reqwest's: reqwest's own rustls setup takes the process's default crypto provider,
/// and builds a TLS configuration for every client, plain or not; without its AWS-LC provider
/// (a C build) it panics where the process installed none. Handing it this configuration needs
/// no process-wide state, so an application that embeds this client keeps its own choice.
fn tls_config(https: bool, ca_pem: Option<&str>) -> Result<rustls::ClientConfig, String> {
    use rustls::pki_types::CertificateDer;
    use rustls::pki_types::pem::PemObject;

    let mut roots = rustls::RootCertStore::empty();
    if https {
        // Unreadable system certificates are skipped, not fatal: the options' CA may be all a
        // private deployment needs.
        roots.add_parsable_certificates(rustls_native_certs::load_native_certs().certs);
        if let Some(pem) = ca_pem {
            let certs = CertificateDer::pem_slice_iter(pem.as_bytes())
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| format!("the CA certificate: {e}"))?;
            if certs.is_empty() {
                return Err("the CA certificate: no CERTIFICATE block in its PEM".into());
            }
            for cert in certs {
                roots
                    .add(cert)
                    .map_err(|e| format!("the CA certificate: {e}"))?;
            }
        }
    }
    let mut config = rustls::ClientConfig::builder_with_provider(std::sync::Arc::new(ring()))
        .with_safe_default_protocol_versions()
        .map_err(|e| e.to_string())?
        .with_root_certificates(roots)
        .with_no_client_auth();
    // This client speaks HTTP/1.1 only (no reqwest `http2`); say so in the handshake.
    config.alpn_protocols = vec![b"http/1.1".to_vec()];
    Ok(config)
}

/// ring, as the server and the gRPC client use it (no C build). rustls 0.23.48 deprecates its
/// provider for lacking post-quantum key exchange: these connections get X25519 / P-256.
#[allow(deprecated)]
fn ring() -> rustls::crypto::CryptoProvider {
    rustls::crypto::ring::default_provider()
}

fn transport(e: reqwest::Error) -> Error {
    // The causes say what went wrong ("invalid peer certificate: UnknownIssuer"); reqwest's
    // own message only "error sending request for url".
    if e.is_connect() {
        Error::Connect {
            addr: e.url().map(|u| u.to_string()).unwrap_or_default(),
            message: source_chain(&e),
        }
    } else {
        Error::Transport(source_chain(&e))
    }
}

async fn read<T: DeserializeOwned>(
    r: Result<reqwest::Response, reqwest::Error>,
) -> Result<T, Error> {
    let r = r.map_err(transport)?;
    let status = r.status();
    let retry_after = r
        .headers()
        .get(reqwest::header::RETRY_AFTER)
        .and_then(|v| v.to_str().ok()?.trim().parse::<u64>().ok())
        .map(Duration::from_secs);
    let body = r.bytes().await.map_err(transport)?;
    if status.is_success() {
        return serde_json::from_slice(&body).map_err(|e| Error::Decode(e.to_string()));
    }
    let parsed: Option<api::ErrorBody> = serde_json::from_slice(&body).ok();
    // The body's hint is the server's own, in ms; `Retry-After` is it rounded up to seconds
    // (or a proxy's, when the body is not ours).
    let retry_after = parsed
        .as_ref()
        .and_then(|b| b.retry_after_ms)
        .map(|ms| Duration::from_millis(ms.into()))
        .or(retry_after);
    let code = code_from_http(parsed.as_ref().map(|b| b.code.as_str()), status.as_u16());
    Err(Error::Status {
        code,
        http_status: Some(status.as_u16()),
        message: parsed.map_or_else(
            || String::from_utf8_lossy(&body).into_owned(),
            |b| b.message,
        ),
        retry_after,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An HTTP answer as reqwest hands it to [`read`].
    fn answer(status: u16, retry_after: Option<&str>, body: &str) -> reqwest::Response {
        let mut b = http::Response::builder().status(status);
        if let Some(s) = retry_after {
            b = b.header("retry-after", s);
        }
        b.body(body.to_owned()).unwrap().into()
    }

    async fn hint(r: reqwest::Response) -> Option<Duration> {
        read::<api::ErrorBody>(Ok(r))
            .await
            .unwrap_err()
            .retry_after()
    }

    /// The body's millisecond hint wins over `Retry-After`'s rounded-up seconds; without it
    /// (an older server, a proxy's 429) the header is the hint.
    #[tokio::test]
    async fn the_retry_hint_is_the_bodys_milliseconds_else_the_header() {
        let ours = r#"{"code":"RESOURCE_EXHAUSTED","message":"busy","retryAfterMs":7}"#;
        let older = r#"{"code":"RESOURCE_EXHAUSTED","message":"busy"}"#;
        assert_eq!(
            hint(answer(429, Some("1"), ours)).await,
            Some(Duration::from_millis(7))
        );
        assert_eq!(
            hint(answer(429, Some("2"), older)).await,
            Some(Duration::from_secs(2))
        );
        assert_eq!(
            hint(answer(429, Some("3"), "Too Many Requests")).await,
            Some(Duration::from_secs(3))
        );
        assert_eq!(hint(answer(422, None, older)).await, None);
    }
}
