//! Data sets: episodes on disk, per-vehicle windows, splits by seed, statistics.

pub mod build;
pub mod family;
pub mod format;
pub mod situations;
pub mod stats;
pub mod tracker;
pub mod windows;

pub use build::{Manifest, build, build_splits};
pub use family::{FamilyManifest, FamilySpec, MapGroup};
pub use windows::{Window, WindowSpec, windows};
