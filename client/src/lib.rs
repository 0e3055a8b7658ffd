//! Client for the MAIP prediction service.
//!
//! The service and its protobuf API do not exist yet (they land with the service issue); this
//! crate will hold the typed gRPC and HTTP/JSON clients and the `maip-load` harness. Until then
//! it only names the service's default addresses, so that the workspace layout is in place.

/// Default address of the gRPC endpoint.
pub const DEFAULT_GRPC_ADDR: &str = "127.0.0.1:50051";
/// Default address of the HTTP/JSON endpoint.
pub const DEFAULT_HTTP_ADDR: &str = "127.0.0.1:8080";
