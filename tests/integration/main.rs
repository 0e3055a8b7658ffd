//! The integration tests, one module per area, linked into one test binary: every separate
//! file under tests/ would be its own executable linking burn, tonic and the rest (~1 GB each
//! with debug info), which filled CI's disk and spent minutes linking.
//!
//! Run one area with `cargo test --test integration serve::`.

mod common;

mod cli;
mod conventions;
mod corpus;
mod dataset;
mod deploy;
mod examples;
mod family;
mod features;
mod golden;
mod layouts;
mod maps;
mod osm;
mod render;
mod scenario;
mod serve;
mod simulate;
#[cfg(feature = "train")]
mod train;
mod viewer;
