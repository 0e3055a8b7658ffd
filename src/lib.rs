//! maip: Multi-agent Interactive Prediction (MAIP) at urban intersections, from SUMO data to a
//! prediction service.
//!
//! Layout: [`scene`] holds the domain types; [`scenario`] a scenario directory; [`map`] SUMO
//! network geometry; [`sim`] runs SUMO and records episodes; [`dataset`] stores episodes and cuts
//! them into per-vehicle windows.
// No unsafe code but the call into the host loops compiled for the CPU's instruction set
// (`model::sparse`, which checks the CPU has it first): allowed there alone.
#![deny(unsafe_code)]

pub mod baselines;
pub mod dataset;
pub mod durable;
#[cfg(feature = "engine")]
pub mod eval;
pub mod features;
#[cfg(feature = "engine")]
pub mod infer;
pub mod map;
#[cfg(feature = "engine")]
pub mod model;
pub mod render;
pub mod scenario;
pub mod scene;
#[cfg(feature = "engine")]
pub mod serve;
pub mod sim;
#[cfg(feature = "train")]
pub mod train;
