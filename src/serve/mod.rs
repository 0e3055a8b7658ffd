//! The prediction service.

/// Generated from `proto/maip/v1/predictor.proto`.
pub mod proto {
    tonic::include_proto!("maip.v1");
    /// For gRPC reflection.
    pub const FILE_DESCRIPTOR_SET: &[u8] =
        tonic::include_file_descriptor_set!("maip_v1_descriptor");
}

pub mod api;
pub mod engine;
pub mod error;
pub mod maps;
pub mod response;
pub mod validate;
pub mod worker;

pub use engine::{Engine, EngineConfig};
pub use error::ServeError;
pub mod grpc;
pub mod http;
pub mod server;
pub mod settings;
pub mod telemetry;

pub use settings::{Backend, Convolutions, Settings};
