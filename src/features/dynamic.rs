//! The dynamic maps X2 (everything) and X3 (the predicted vehicle alone), paper Fig. 3.
//!
//! One channel with a distinct value per class, as X1: empty 0, red light 0.25, yellow light
//! 0.375, green light 0.5, pedestrian 0.75, vehicle 1.0. Vehicles are their oriented footprint
//! (length × width at yaw), pedestrians a 0.8 m box, signal heads coloured by their group.
//! Later classes cover earlier ones (a vehicle over a light's cell wins).

use crate::map::Layout;
use crate::scene::{Frame, SignalColour, Vehicle};

pub const VEHICLE: f32 = 1.0;
pub const PEDESTRIAN: f32 = 0.75;
/// Pedestrians are drawn as a square of this side, m.
pub const PEDESTRIAN_SIZE: f64 = 0.8;

pub fn light_code(c: SignalColour) -> f32 {
    match c {
        SignalColour::Green => 0.5,
        SignalColour::Yellow => 0.375,
        SignalColour::Red => 0.25,
        SignalColour::Off => 0.0,
    }
}

/// X2 of one frame, `[H, W]` row-major.
pub fn draw_x2(layout: &Layout, frame: &Frame) -> Vec<f32> {
    let footprints: Vec<Vec<usize>> = frame
        .vehicles
        .iter()
        .map(|v| vehicle_cells(layout, v))
        .collect();
    paint_x2(layout, frame, &footprints)
}

/// X2 of `frame` with its vehicles' footprints given (in the frame's vehicle order).
fn paint_x2(layout: &Layout, frame: &Frame, footprints: &[Vec<usize>]) -> Vec<f32> {
    let g = &layout.grid;
    let mut out = vec![0.0; g.len()];
    for h in &layout.heads {
        let code = frame.signals.get(&h.group).copied().map_or(0.0, light_code);
        for &c in &h.cells {
            out[c] = code;
        }
    }
    for p in &frame.pedestrians {
        for c in g.oriented_box_cells(p.x, p.y, 0.0, PEDESTRIAN_SIZE, PEDESTRIAN_SIZE) {
            out[c] = PEDESTRIAN;
        }
    }
    for cells in footprints {
        for &c in cells {
            out[c] = VEHICLE;
        }
    }
    out
}

/// One frame's rasters for the batch builder: X2 as its non-zero cells, ascending, and every
/// vehicle's footprint (its X3 cells, ascending; in the frame's vehicle order) — each
/// footprint drawn once for both X2 and the X3 of every vehicle predicted.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameRaster {
    pub x2: Vec<(usize, f32)>,
    footprints: Vec<Vec<usize>>,
}

impl FrameRaster {
    /// (Painting the dense map and scanning it measured no slower than sorting the classes'
    /// writes, and it is [`draw_x2`] itself.)
    pub fn new(layout: &Layout, frame: &Frame) -> Self {
        let footprints: Vec<Vec<usize>> = frame
            .vehicles
            .iter()
            .map(|v| vehicle_cells(layout, v))
            .collect();
        let x2 = paint_x2(layout, frame, &footprints)
            .into_iter()
            .enumerate()
            .filter(|&(_, v)| v != 0.0)
            .collect();
        Self { x2, footprints }
    }

    /// The footprint of the frame's `index`-th vehicle.
    pub fn footprint(&self, index: usize) -> &[usize] {
        &self.footprints[index]
    }
}

/// Adds a vehicle's footprint to a map.
pub fn draw_vehicle(layout: &Layout, v: &Vehicle, out: &mut [f32]) {
    for c in vehicle_cells(layout, v) {
        out[c] = VEHICLE;
    }
}

/// The cells of a vehicle's footprint, ascending and each once: X3 is an empty map with these
/// cells set to [`VEHICLE`].
pub fn vehicle_cells(layout: &Layout, v: &Vehicle) -> Vec<usize> {
    let mut cells = layout
        .grid
        .oriented_box_cells(v.x, v.y, v.yaw, v.length, v.width);
    cells.sort_unstable();
    cells.dedup();
    cells
}
