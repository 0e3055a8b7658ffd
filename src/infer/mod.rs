//! Inference: from a built [`Batch`](crate::features::Batch) to K sampled futures per vehicle.
//!
//! The layer between the features pipeline and the burn networks of [`crate::model`]; the
//! service's engine, evaluation and `maip render` all sample through it.
//!
//! - [`convolver`]: where CNN2's and CNN3's convolutions run, one value ([`Convolver`]), and
//!   the batch it prepares ([`Prepared`]).
//! - [`noise`]: where the latent z comes from ([`Noise`]), and how a vehicle's K draws
//!   cover the latent space ([`Draws`]).
//! - [`sampler`]: the forward pass and the decoding of its outputs ([`Sampler`]), one frame
//!   at a time for the recursive variant, feeding each prediction back into X4.
//! - [`trajectory`]: positions from predicted speed and yaw.

pub mod convolver;
pub mod noise;
pub mod sampler;
pub mod trajectory;

pub use convolver::{Convolutions, Convolver, Prepared};
pub use noise::{Draws, FromRng, Noise, PerPart};
pub use sampler::{Prediction, Sampler};
