//! The MAIP network (paper §III-A/B, §IV-B) and its comparison variants, in burn.
//!
//! burn only: no transport code here. The backend is picked at run time by the `Device`
//! (NdArray or flex on the CPU, wgpu on a GPU); weights are backend-independent burnpack files.
//!
//! - [`config`]: every size, the paper's values as defaults; [`ModelKind`] picks the variant.
//! - [`network`]: CNN1..3 + LSTM → X_out (eq. 4), the CVAE encoder and decoder.
//! - [`loss`]: eq. 5 with the reparameterisation trick.
//! - [`sample`]: inference, decoder only, z ~ N(0, I), K futures per vehicle.
//! - [`artifact`]: the shipped model directory (config + weights + feature statistics).

pub mod artifact;
pub mod config;
pub mod loss;
pub mod network;
pub mod sample;
pub mod sparse;
pub mod trajectory;

pub use artifact::{Artifact, ArtifactError, ArtifactMeta, MapInfo, TrainingSummary};
pub use config::{ModelConfig, ModelKind};
pub use network::{Maip, Posterior, StaticFeatures};
pub use sample::{Prediction, Prepared, Sampler};
#[cfg(test)]
mod tests;
