//! Pictures: the grid maps the model sees (X1, X2, M ⊙ X2, X3, like the paper's Figs. 3 and 4)
//! and a top-down scene view (map, vehicles with ids, pedestrians, light colours) that the
//! prediction issues draw sampled trajectories onto.

mod canvas;
pub mod grid;
pub mod scene;
pub mod text;

pub use canvas::{Canvas, Rgb};
pub use text::PxRect;

#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("picture of {width} × {height} px cannot be made")]
    Size { width: u32, height: u32 },
    #[error("writing {path}: {detail}")]
    Write { path: String, detail: String },
}
