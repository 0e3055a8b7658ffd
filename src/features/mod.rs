//! The model's inputs, built by ONE code path that training, evaluation and the server all call
//! (paper §III-C, Figs. 3 and 4).
//!
//! Per predicted vehicle, over the last T_h frames (oldest first):
//! - **X1** `[1, H, W]`: the static map of the [`Layout`](crate::map::Layout), per map, cached;
//! - **X̂2** `[T_h, H, W]`: the dynamic map X2 of each frame masked by that frame's M (eq. 6);
//! - **X3** `[T_h, H, W]`: the predicted vehicle alone;
//! - **X4** `[T_h, F]`: its state, normalised with statistics of the training split.
//!
//! Only what a sensor stack sees is read: vehicle centre, yaw, speed, acceleration, length,
//! width; pedestrian positions; signal-group colours. SUMO's lane ids and the vehicles' true
//! movements, which the data set also records, never enter a feature: lanes come from map
//! matching ([`Layout::locate`](crate::map::Layout::locate)).
//!
//! **Short histories.** A vehicle seen in fewer than T_h of the frames (it just entered the
//! area, or the client sent fewer frames) has its missing oldest frames filled with copies of
//! its oldest observed frame — X2, X3, X4 and the mask alike.

// The tensors need burn: only in builds with the engine (maip-client draws scenes with
// `dynamic` and never builds a batch).
#[cfg(feature = "engine")]
mod batch;
pub mod dynamic;
#[cfg(feature = "engine")]
pub mod ego;
#[cfg(feature = "engine")]
mod frame;
pub mod mask;
#[cfg(feature = "engine")]
pub mod raster;
pub mod state;
pub mod target;
mod writes;

#[cfg(feature = "engine")]
pub use batch::{Batch, BatchTensors, FeatureBuilder};
#[cfg(feature = "engine")]
pub use ego::InputFrame;
#[cfg(feature = "engine")]
pub use raster::SparseRasters;
pub use state::{Normalizer, STATE_FEATURES, X4Row};
pub use target::{TARGET_CHANNELS, TargetScale};

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum FeatureError {
    #[error("the scene has no frames")]
    NoFrames,
    #[error("vehicle {0:?} is not in the scene's last frame")]
    UnknownVehicle(String),
    #[error("vehicle {0:?} is listed twice")]
    DuplicateVehicle(String),
    #[error("normaliser has {got} features, the state has {want}")]
    Normaliser { got: usize, want: usize },
    #[error("target scale {0:?} must be finite and positive")]
    TargetScale(target::TargetScale),
}

#[cfg(test)]
pub(crate) mod tests {
    /// The CPU device the unit tests run on.
    #[allow(deprecated)] // burn 0.22 deprecates NdArray in favour of flex; the service still measures it
    pub(crate) fn cpu() -> burn::tensor::Device {
        burn::tensor::Device::ndarray()
    }
}
