//! Client for the MAIP prediction service: typed gRPC ([`GrpcClient`]) and HTTP/JSON
//! ([`HttpClient`]) clients over the service's own API types, [`Client`] for code that takes
//! either, scenes drawn from recorded episodes ([`scenes`]), and the `maip-load` harness
//! ([`load`]), map registrations from scenario directories or nets ([`maps`]). Binaries:
//! `maip-client` (predict, replay, health, map register / delete / list) and `maip-load`.

pub mod answer;
pub mod error;
pub mod grpc;
pub mod http;
pub mod load;
pub mod maps;
pub mod replay;
pub mod retry;
pub mod scenes;

use std::time::Duration;

pub use error::Error;
pub use grpc::GrpcClient;
pub use http::HttpClient;
pub use maip_api;
/// The wire types, as both transports send and receive them.
pub use maip_api::v1 as api;
pub use retry::Retry;

/// Default address of the gRPC endpoint.
pub const DEFAULT_GRPC_ADDR: &str = "127.0.0.1:50051";
/// Default address of the HTTP/JSON endpoint.
pub const DEFAULT_HTTP_ADDR: &str = "127.0.0.1:8080";

/// How a client calls, on either transport.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Sent as `authorization: Bearer <key>` with every prediction and read (the server's
    /// `--api-key`); admin calls send the admin token instead.
    pub api_key: Option<String>,
    /// PEM of a CA to trust beside the system's roots, for `https://` targets (both transports).
    pub ca_pem: Option<String>,
    /// The deadline of a call that gives none (it travels to the server, which drops the work).
    pub timeout: Option<Duration>,
    /// Retries of refusals for now (429 / RESOURCE_EXHAUSTED, UNAVAILABLE) and failed connects.
    pub retry: Retry,
}

/// Which port and protocol to call.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    Grpc(String),
    Http(String),
}

/// Either transport, behind one set of calls.
#[derive(Debug, Clone)]
pub enum Client {
    Grpc(GrpcClient),
    Http(HttpClient),
}

impl Client {
    /// With the default [`Options`]: no key, three tries.
    pub async fn connect(target: &Target) -> Result<Self, Error> {
        Self::connect_with(target, &Options::default()).await
    }

    pub async fn connect_with(target: &Target, options: &Options) -> Result<Self, Error> {
        Ok(match target {
            Target::Grpc(a) => Self::Grpc(GrpcClient::connect_with(a, options).await?),
            Target::Http(a) => Self::Http(HttpClient::with_options(a, options)?),
        })
    }

    pub async fn predict(
        &self,
        req: &api::PredictRequest,
        timeout: Option<Duration>,
    ) -> Result<api::PredictResponse, Error> {
        match self {
            Self::Grpc(c) => c.predict(req, timeout).await,
            Self::Http(c) => c.predict(req, timeout).await,
        }
    }

    pub async fn list_maps(&self) -> Result<api::ListMapsResponse, Error> {
        match self {
            Self::Grpc(c) => c.list_maps().await,
            Self::Http(c) => c.list_maps().await,
        }
    }

    pub async fn model_info(&self) -> Result<api::GetModelInfoResponse, Error> {
        match self {
            Self::Grpc(c) => c.model_info().await,
            Self::Http(c) => c.model_info().await,
        }
    }

    /// Registers or replaces a map (needs the server's admin token).
    pub async fn register_map(
        &self,
        req: &api::RegisterMapRequest,
        token: &str,
    ) -> Result<api::RegisterMapResponse, Error> {
        match self {
            Self::Grpc(c) => c.register_map(req, token).await,
            Self::Http(c) => c.register_map(req, token).await,
        }
    }

    /// Deletes a registered map (needs the server's admin token).
    pub async fn delete_map(&self, id: &str, token: &str) -> Result<api::DeleteMapResponse, Error> {
        match self {
            Self::Grpc(c) => c.delete_map(id, token).await,
            Self::Http(c) => c.delete_map(id, token).await,
        }
    }

    /// Ready to predict: gRPC health SERVING, or HTTP `/v2/health/ready` 200.
    pub async fn ready(&self) -> Result<bool, Error> {
        match self {
            Self::Grpc(c) => c.serving("").await,
            Self::Http(c) => c.ready().await,
        }
    }
}
