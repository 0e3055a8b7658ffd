//! The HTTP/JSON transport: the same API types as JSON, errors read from the server's error
//! body (`{"code": "INVALID_ARGUMENT", "message": …}`).

use std::time::Duration;

use maip_api::v1 as api;
use serde::de::DeserializeOwned;

use crate::error::{Error, code_from_http};

/// The header the server reads a deadline from, ms.
pub const TIMEOUT_HEADER: &str = "x-request-timeout-ms";

/// A client of one server's HTTP port. Cheap to clone (a shared connection pool).
#[derive(Debug, Clone)]
pub struct HttpClient {
    base: String,
    http: reqwest::Client,
}

impl HttpClient {
    /// For `base` (`host:port` or `http://host:port`); connects on first use.
    pub fn new(base: &str) -> Result<Self, Error> {
        let base = if base.contains("://") {
            base.trim_end_matches('/').to_owned()
        } else {
            format!("http://{base}")
        };
        let http = reqwest::Client::builder()
            .tcp_nodelay(true)
            .connect_timeout(Duration::from_secs(5))
            .build()
            .map_err(|e| Error::Connect {
                addr: base.clone(),
                message: e.to_string(),
            })?;
        Ok(Self { base, http })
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
        let mut r = self.http.post(self.url("/v1/predict")).json(req);
        if let Some(t) = timeout {
            r = r.header(TIMEOUT_HEADER, t.as_millis().max(1).to_string());
        }
        read(r.send().await).await
    }

    pub async fn list_maps(&self) -> Result<api::ListMapsResponse, Error> {
        read(self.http.get(self.url("/v1/maps")).send().await).await
    }

    pub async fn model_info(&self) -> Result<api::GetModelInfoResponse, Error> {
        read(self.http.get(self.url("/v1/model")).send().await).await
    }

    /// `GET /v1/maps/{id}`.
    pub async fn map(&self, id: &str) -> Result<api::MapInfo, Error> {
        read(self.http.get(self.map_url(id)).send().await).await
    }

    /// `PUT /v1/maps/{id}` (the registration as JSON), with the server's admin token.
    pub async fn register_map(
        &self,
        req: &api::RegisterMapRequest,
        token: &str,
    ) -> Result<api::RegisterMapResponse, Error> {
        let r = self
            .http
            .put(self.map_url(&req.map_id))
            .bearer_auth(token)
            .json(req);
        read(r.send().await).await
    }

    /// `DELETE /v1/maps/{id}`, with the server's admin token.
    pub async fn delete_map(&self, id: &str, token: &str) -> Result<api::DeleteMapResponse, Error> {
        read(
            self.http
                .delete(self.map_url(id))
                .bearer_auth(token)
                .send()
                .await,
        )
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

fn transport(e: reqwest::Error) -> Error {
    if e.is_connect() {
        Error::Connect {
            addr: e.url().map(|u| u.to_string()).unwrap_or_default(),
            message: e.to_string(),
        }
    } else {
        Error::Transport(e.to_string())
    }
}

async fn read<T: DeserializeOwned>(
    r: Result<reqwest::Response, reqwest::Error>,
) -> Result<T, Error> {
    let r = r.map_err(transport)?;
    let status = r.status();
    let body = r.bytes().await.map_err(transport)?;
    if status.is_success() {
        return serde_json::from_slice(&body).map_err(|e| Error::Decode(e.to_string()));
    }
    let parsed: Option<api::ErrorBody> = serde_json::from_slice(&body).ok();
    let code = code_from_http(parsed.as_ref().map(|b| b.code.as_str()), status.as_u16());
    Err(Error::Status {
        code,
        http_status: Some(status.as_u16()),
        message: parsed.map_or_else(
            || String::from_utf8_lossy(&body).into_owned(),
            |b| b.message,
        ),
    })
}
