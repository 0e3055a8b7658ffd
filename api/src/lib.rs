//! The MAIP prediction service's wire layer, generated from the repository's `proto/maip/v1/predictor.proto`
//! (units and conventions are in its comments): the protobuf messages and the gRPC client and
//! server stubs (prost, tonic), their proto3 JSON mapping (pbjson: lowerCamelCase names, the
//! proto names accepted too, enums by name, 64-bit integers as strings, unknown fields
//! refused), and with the `openapi` feature their OpenAPI schemas (utoipa). The server and
//! the clients share it, so that they cannot disagree on the schema; it depends on neither.

pub mod codec;
pub mod encoded;
pub mod futures;
mod json;
pub mod prescan;

/// `maip.v1`: the messages, `predictor_client` and `predictor_server`.
pub mod v1 {
    #![allow(clippy::all, missing_docs)]
    tonic::include_proto!("maip.v1");
    // The server stubs (build.rs: their second pass).
    include!(concat!(env!("OUT_DIR"), "/server/maip.v1.rs"));
    include!(concat!(env!("OUT_DIR"), "/maip.v1.serde.rs"));

    /// The file-descriptor set of `maip.v1`, for gRPC reflection.
    pub const FILE_DESCRIPTOR_SET: &[u8] =
        tonic::include_file_descriptor_set!("maip_v1_descriptor");
}

#[cfg(test)]
mod tests;
