//! The prediction service.

pub mod access;
pub mod admin;
pub mod backlog;
pub mod engine;
pub mod error;
pub mod maps;
pub mod priority;
pub mod response;
pub mod validate;
pub mod worker;

pub use engine::{Engine, EngineConfig};
pub use error::ServeError;
pub mod grpc;
pub mod http;
pub mod listen;
pub mod otel;
pub mod process;
pub mod server;
pub mod settings;
pub mod telemetry;
pub mod tls;
pub mod viewer;

pub use settings::{Backend, Convolutions, Settings};
