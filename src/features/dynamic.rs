//! The dynamic maps X2 (everything) and X3 (the predicted vehicle alone), paper Fig. 3.
//!
//! One channel with a distinct value per class, as X1: empty 0, red light 0.25, yellow light
//! 0.375, green light 0.5, pedestrian 0.75, vehicle 1.0. Vehicles are their oriented footprint
//! (length × width at yaw), pedestrians a 0.8 m box, signal heads coloured by their group.
//! Later classes cover earlier ones (a vehicle over a light's cell wins).

use crate::map::Layout;
use crate::map::layout::Colours;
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
    let mut out = vec![0.0; layout.grid.len()];
    let colours = layout.colours(&frame.signals);
    paint(layout, frame, &colours, &footprints, |c, v| out[c] = v);
    out
}

/// Every cell write of X2, class after class (lights, pedestrians, vehicles), the vehicles'
/// footprints given in the frame's vehicle order: a later write to a cell covers an earlier one.
fn paint(
    layout: &Layout,
    frame: &Frame,
    colours: &Colours,
    footprints: &[Vec<usize>],
    mut set: impl FnMut(usize, f32),
) {
    for h in &layout.heads {
        let code = light_code(colours.of(h.group));
        for &c in &h.cells {
            set(c, code);
        }
    }
    for p in &frame.pedestrians {
        let cells = layout
            .grid
            .oriented_box_cells(p.x, p.y, 0.0, PEDESTRIAN_SIZE, PEDESTRIAN_SIZE);
        for c in cells {
            set(c, PEDESTRIAN);
        }
    }
    for cells in footprints {
        for &c in cells {
            set(c, VEHICLE);
        }
    }
}

/// One frame's rasters for the batch builder: X2 as its non-zero cells, ascending, and every
/// vehicle's footprint (its X3 cells, ascending; in the frame's vehicle order) — each
/// footprint drawn once for both X2 and the X3 of every vehicle predicted.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameRaster {
    pub x2: Vec<(usize, f32)>,
    footprints: Vec<Vec<usize>>,
    /// The frame's signal colours by group, resolved once for its vehicles' masks and X4.
    pub colours: Colours,
}

impl FrameRaster {
    /// X2 from its writes alone: a few hundred, where painting the dense map and scanning its
    /// 10 000 cells for the non-zero ones took ~6 % of a busy server's CPU. Each write lands in
    /// a kept dense map (so the last write to a cell wins, as in [`draw_x2`]) and marks its
    /// cell in a bitmap; the bitmap's set bits, read word by word, give the written cells in
    /// ascending order. (Sorting the writes instead, stably by cell, was ~5 % of the
    /// rasterising threads' time in the batched server.)
    pub fn new(layout: &Layout, frame: &Frame) -> Self {
        let footprints: Vec<Vec<usize>> = frame
            .vehicles
            .iter()
            .map(|v| vehicle_cells(layout, v))
            .collect();
        let colours = layout.colours(&frame.signals);
        let x2 = super::writes::with(layout.grid.len(), |w| {
            paint(layout, frame, &colours, &footprints, |c, v| w.set(c, v));
            w.take()
        });
        Self {
            x2,
            footprints,
            colours,
        }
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
    let cells = layout
        .grid
        .oriented_box_cells(v.x, v.y, v.yaw, v.length, v.width);
    debug_assert!(cells.is_sorted_by(|a, b| a < b), "row by row, each once");
    cells
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::map::layout::tests::shipped;
    use crate::scene::Pedestrian;

    /// The writes-only X2 is the dense map's non-zero cells where classes overlap (a car on a
    /// signal head and on a pedestrian) and where a group is off (its heads write 0).
    #[test]
    fn frame_raster_x2_is_the_dense_maps_nonzero_cells() {
        let l = shipped(1.0);
        let n = (l.grid.len() as f64).sqrt() as usize;
        let head = &l.heads[0];
        let [x, y] = l.grid.centre(head.cells[0] / n, head.cells[0] % n);
        let frame = Frame {
            step: 0,
            time: 0.0,
            vehicles: vec![Vehicle {
                x,
                y,
                yaw: 0.3,
                ..vehicle("on the head")
            }],
            // One under the car, one beside it.
            pedestrians: [("under", x + 1.0, y), ("beside", x, y + 3.0)]
                .map(|(id, x, y)| Pedestrian {
                    id: id.into(),
                    x,
                    y,
                    edge: String::new(),
                })
                .into(),
            // The first head's group green, the other group's off.
            signals: [(l.group_name(head.group).to_owned(), SignalColour::Green)].into(),
        };
        let dense = draw_x2(&l, &frame);
        let expected: Vec<(usize, f32)> = dense
            .iter()
            .copied()
            .enumerate()
            .filter(|&(_, v)| v != 0.0)
            .collect();
        assert_eq!(dense[head.cells[0]], VEHICLE, "the car covers the head");
        assert!(expected.iter().any(|&(_, v)| v == PEDESTRIAN));
        assert!(
            l.heads.iter().any(|h| h.group != head.group),
            "a second group, off here"
        );
        assert_eq!(FrameRaster::new(&l, &frame).x2, expected);
    }
}
