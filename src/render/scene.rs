//! The top-down scene view: the map drawn from its geometry, vehicles with their ids,
//! pedestrians and light colours.

use super::RenderError;
use super::canvas::{Canvas, Rgb};
use crate::map::layout::{Layout, Role};
use crate::scene::{Frame, SignalColour};

/// Pixels per metre of the scene view (100 m → 800 px).
pub const SCENE_PX_PER_M: f64 = 8.0;

pub fn light_rgb(c: SignalColour) -> Rgb {
    match c {
        SignalColour::Green => Rgb(0, 200, 60),
        SignalColour::Yellow => Rgb(255, 170, 0),
        SignalColour::Red => Rgb(230, 30, 30),
        SignalColour::Off => Rgb(90, 90, 90),
    }
}

/// Draws the scene; `highlight` (a vehicle id) is drawn in orange.
pub fn scene_view(
    layout: &Layout,
    frame: &Frame,
    highlight: Option<&str>,
) -> Result<Canvas, RenderError> {
    let g = &layout.grid;
    let size = g.cells as f64 * g.resolution;
    let mut c = Canvas::new(g.x0, g.y0, size, SCENE_PX_PER_M, Rgb(120, 150, 110))?;
    for s in &layout.sidewalks {
        c.line(&s.line, s.width, Rgb(190, 190, 185), 255);
    }
    for w in &layout.walking_areas {
        c.polygon(w, Rgb(190, 190, 185), 255);
    }
    c.polygon(&layout.junction_shape, Rgb(70, 70, 72), 255);
    for lane in &layout.lanes {
        if !matches!(lane.role, Role::Internal { .. }) {
            c.line(&lane.strip.line, lane.strip.width, Rgb(70, 70, 72), 255);
        }
    }
    // Lane separators: thin light lines along each lane's centre would hide vehicles; draw the
    // lane class as a faint centre line instead, as the paper's Fig. 2 colours its lanes.
    for lane in &layout.lanes {
        let colour = match &lane.role {
            Role::Incoming { movements, .. } => match movements.len() {
                1 => Rgb(150, 80, 200),
                _ if movements.contains(&crate::scene::Movement::Left) => Rgb(230, 200, 40),
                _ => Rgb(60, 120, 230),
            },
            Role::Internal { .. } => Rgb(110, 110, 110),
            Role::Outgoing | Role::Other { .. } => Rgb(100, 100, 110),
        };
        c.line(&lane.strip.line, 0.25, colour, 200);
    }
    for cw in &layout.crosswalks {
        c.line(&cw.strip.line, cw.strip.width, Rgb(230, 230, 230), 170);
    }
    for h in &layout.heads {
        let colour = frame
            .signals
            .get(layout.group_name(h.group))
            .copied()
            .unwrap_or(SignalColour::Off);
        let lane = &layout.lanes[h.lane].strip;
        let [x, y] = *lane.line.last().expect("lanes have two points");
        c.circle(x, y, 0.9, light_rgb(colour));
    }
    for p in &frame.pedestrians {
        c.circle(p.x, p.y, 0.45, Rgb(255, 220, 0));
    }
    for v in &frame.vehicles {
        let colour = if Some(v.id.as_str()) == highlight {
            Rgb(255, 140, 0)
        } else {
            Rgb(245, 245, 245)
        };
        c.oriented_box([v.x, v.y], v.yaw, [v.length, v.width], Rgb(20, 20, 20));
        c.oriented_box([v.x, v.y], v.yaw, [v.length - 0.3, v.width - 0.3], colour);
        c.text([v.x + 1.5, v.y + 1.5], &v.id, 1.0, Rgb(255, 255, 255));
    }
    c.text(
        [g.x0 + 1.0, g.y0 + size - 1.0],
        &format!("t = {:.1} s", frame.time),
        2.0,
        Rgb(255, 255, 255),
    );
    Ok(c)
}
