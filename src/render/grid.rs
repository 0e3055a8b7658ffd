//! Grid maps as pictures, one coloured square per cell (the paper's Figs. 3 and 4).

use super::RenderError;
use super::canvas::{Canvas, Rgb};
use crate::features::dynamic::{PEDESTRIAN, VEHICLE, light_code};
use crate::map::Grid;
use crate::map::layout::{MAX_CODE, StaticClass};
use crate::scene::SignalColour;

/// Pixels per grid cell in the pictures.
pub const CELL_PX: f64 = 6.0;

/// X1 colours; lanes as the paper's Fig. 2: L1 purple, L2 yellow, L3 blue.
pub fn static_colour(value: f32) -> Rgb {
    let code = (value * MAX_CODE).round() as u8;
    const SIDEWALK: u8 = StaticClass::Sidewalk as u8;
    const WALKING: u8 = StaticClass::WalkingArea as u8;
    const CROSSWALK: u8 = StaticClass::Crosswalk as u8;
    const JUNCTION: u8 = StaticClass::Junction as u8;
    const L1: u8 = StaticClass::LaneL1 as u8;
    const L2: u8 = StaticClass::LaneL2 as u8;
    const L3: u8 = StaticClass::LaneL3 as u8;
    const OTHER: u8 = StaticClass::LaneOther as u8;
    const OUT: u8 = StaticClass::Outgoing as u8;
    const STOP: u8 = StaticClass::StopLine as u8;
    const HEAD: u8 = StaticClass::SignalHead as u8;
    const LEFT: u8 = StaticClass::LaneLeft as u8;
    const RIGHT: u8 = StaticClass::LaneRight as u8;
    match code {
        SIDEWALK => Rgb(150, 150, 150),
        WALKING => Rgb(175, 175, 175),
        CROSSWALK => Rgb(200, 205, 225),
        JUNCTION => Rgb(85, 85, 85),
        L1 => Rgb(150, 80, 200),
        L2 => Rgb(230, 200, 40),
        L3 => Rgb(60, 120, 230),
        OTHER => Rgb(120, 120, 120),
        OUT => Rgb(105, 105, 125),
        STOP => Rgb(255, 255, 255),
        HEAD => Rgb(255, 140, 0),
        LEFT => Rgb(220, 110, 40),
        RIGHT => Rgb(40, 180, 170),
        _ => Rgb(30, 30, 30),
    }
}

/// X2 / X3 colours (Fig. 3): vehicles white, pedestrians yellow, lights in their colour.
pub fn dynamic_colour(value: f32) -> Option<Rgb> {
    let is = |code: f32| (value - code).abs() < 1e-6;
    if value == 0.0 {
        None
    } else if is(VEHICLE) {
        Some(Rgb(255, 255, 255))
    } else if is(PEDESTRIAN) {
        Some(Rgb(255, 220, 0))
    } else if is(light_code(SignalColour::Green)) {
        Some(Rgb(0, 200, 60))
    } else if is(light_code(SignalColour::Yellow)) {
        Some(Rgb(255, 170, 0))
    } else if is(light_code(SignalColour::Red)) {
        Some(Rgb(230, 30, 30))
    } else {
        Some(Rgb(128, 128, 128))
    }
}

fn canvas(grid: &Grid) -> Result<Canvas, RenderError> {
    let size = grid.cells as f64 * grid.resolution;
    Canvas::new(
        grid.x0,
        grid.y0,
        size,
        CELL_PX / grid.resolution,
        Rgb(0, 0, 0),
    )
}

fn cell(c: &mut Canvas, grid: &Grid, i: usize, colour: Rgb) {
    let (row, col) = (i / grid.cells, i % grid.cells);
    let px = CELL_PX as f32;
    c.rect_px(col as f32 * px, row as f32 * px, px, px, colour);
}

/// X1 alone.
pub fn static_map(grid: &Grid, x1: &[f32]) -> Result<Canvas, RenderError> {
    let mut c = canvas(grid)?;
    for (i, v) in x1.iter().enumerate() {
        cell(&mut c, grid, i, static_colour(*v));
    }
    Ok(c)
}

/// A dynamic map (X2 or X3) on black.
pub fn dynamic_map(grid: &Grid, x: &[f32]) -> Result<Canvas, RenderError> {
    let mut c = canvas(grid)?;
    for (i, v) in x.iter().enumerate() {
        if let Some(col) = dynamic_colour(*v) {
            cell(&mut c, grid, i, col);
        }
    }
    Ok(c)
}

/// Fig. 4: X1 with the dynamic map drawn over it, the masked-out cells dimmed to a third.
pub fn masked_map(
    grid: &Grid,
    x1: &[f32],
    x2: &[f32],
    mask: &[f32],
) -> Result<Canvas, RenderError> {
    let mut c = canvas(grid)?;
    for i in 0..grid.len() {
        let attended = mask[i] > 0.0;
        let base = match dynamic_colour(x2[i]).filter(|_| attended) {
            Some(col) => col,
            None => static_colour(x1[i]),
        };
        let col = if attended {
            base
        } else {
            Rgb(base.0 / 3, base.1 / 3, base.2 / 3)
        };
        cell(&mut c, grid, i, col);
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::layout::tests::shipped;

    #[test]
    fn cells_become_squares_of_their_class_colour() {
        let l = shipped(1.0);
        let c = static_map(&l.grid, &l.x1).unwrap();
        assert_eq!(c.width(), 600);
        // N2C lane 2 (L1, purple) at (-4.8, 30): cell row 19, col 45 → pixel centre.
        let i = l.grid.index_of(-4.8, 30.0).unwrap();
        let (row, col) = (i / 100, i % 100);
        let px = |v: usize| (v as f64 * CELL_PX + CELL_PX / 2.0) as u32;
        assert_eq!(c.pixel(px(col), px(row)), Rgb(150, 80, 200));
        // A mask dims what it leaves out.
        let mut x2 = vec![0.0; l.grid.len()];
        x2[i] = VEHICLE;
        let none = vec![0.0; l.grid.len()];
        let all = vec![1.0; l.grid.len()];
        let dim = masked_map(&l.grid, &l.x1, &x2, &none).unwrap();
        assert_eq!(dim.pixel(px(col), px(row)), Rgb(50, 26, 66));
        let lit = masked_map(&l.grid, &l.x1, &x2, &all).unwrap();
        assert_eq!(lit.pixel(px(col), px(row)), Rgb(255, 255, 255));
    }
}
