//! The MAIP network (paper §III-A/B, §IV-B) and its comparison variants, in burn.
//!
//! burn only: no transport code here. The backend is picked at run time by the `Device`
//! (NdArray or flex on the CPU, wgpu on a GPU); weights are backend-independent burnpack files.
//!
//! - [`config`]: every size, the paper's values as defaults; [`ModelKind`] picks the variant.
//! - [`network`]: CNN1..3 + LSTM → X_out (eq. 4), the CVAE encoder and decoder.
//! - [`loss`]: eq. 5 with the reparameterisation trick.
//! - [`sparse`]: CNN2's and CNN3's convolutions from the rasters' non-zero cells, on the host.
//! - [`head`]: the layers after the convolutions (FC, LSTM, decoder) as host loops.
//! - [`active`]: the same convolutions over a batch's active cells as tensor ops, for
//!   training (autodiff through them).
//! - [`artifact`]: the shipped model directory (config + weights + feature statistics).
//! - [`runlog`]: the log a training run writes as it goes (`training.jsonl`).

pub mod active;
pub mod artifact;
pub mod config;
pub mod head;
pub mod loss;
pub mod network;
pub mod runlog;
pub mod simd;
pub mod sparse;

pub use artifact::{Artifact, ArtifactError, ArtifactMeta, MapInfo, TrainingSummary};
pub use config::{ModelConfig, ModelKind};
pub use network::{Maip, Posterior, StaticFeatures};
#[cfg(test)]
mod tests;
