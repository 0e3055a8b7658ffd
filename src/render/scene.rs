//! The top-down scene view: the map drawn from its geometry, vehicles with their ids,
//! pedestrians and light colours.

use super::RenderError;
use super::canvas::{Canvas, Rgb};
use super::text::PxRect;
use crate::map::layout::{Layout, Role};
use crate::scene::{Frame, SignalColour};

/// Pixels per metre of the scene view (100 m → 1000 px).
pub const SCENE_PX_PER_M: f64 = 10.0;

/// The labels' size, px.
const LABEL_PX: f32 = 14.0;

pub fn light_rgb(c: SignalColour) -> Rgb {
    match c {
        SignalColour::Green => Rgb(0, 200, 60),
        SignalColour::Yellow => Rgb(255, 170, 0),
        SignalColour::Red => Rgb(230, 30, 30),
        SignalColour::Off => Rgb(90, 90, 90),
    }
}

/// Draws the scene with its labels; `highlight` (a vehicle id) is drawn in orange.
pub fn scene_view(
    layout: &Layout,
    frame: &Frame,
    highlight: Option<&str>,
) -> Result<Canvas, RenderError> {
    let mut c = scene_base(layout, frame, highlight)?;
    label(&mut c, frame);
    Ok(c)
}

/// The scene without its labels, for pictures that draw futures over it before
/// [`label`] puts the labels on top.
pub fn scene_base(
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
        c.circle(h.at[0], h.at[1], 0.8, Rgb(20, 20, 20));
        c.circle(h.at[0], h.at[1], 0.65, light_rgb(colour));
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
    }
    Ok(c)
}

/// Vehicle ids beside their boxes, none over another or over a vehicle, and the frame's time.
pub fn label(c: &mut Canvas, frame: &Frame) {
    let items: Vec<(PxRect, String)> = frame
        .vehicles
        .iter()
        .map(|v| {
            // The box's pixel bounds: its corners, in pixels.
            let (co, si) = (v.yaw.cos(), v.yaw.sin());
            let (hl, hw) = (0.5 * v.length, 0.5 * v.width);
            let corners = [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
                .map(|(a, b)| c.to_px([v.x + a * co - b * si, v.y + a * si + b * co]));
            let r = corners.iter().fold(
                PxRect {
                    x0: f32::INFINITY,
                    y0: f32::INFINITY,
                    x1: f32::NEG_INFINITY,
                    y1: f32::NEG_INFINITY,
                },
                |r, &(x, y)| PxRect {
                    x0: r.x0.min(x),
                    y0: r.y0.min(y),
                    x1: r.x1.max(x),
                    y1: r.y1.max(y),
                },
            );
            (r, v.id.clone())
        })
        .collect();
    c.labels(&items, LABEL_PX, Rgb(255, 255, 255));
    c.text_px(
        8.0,
        6.0,
        &format!("t = {:.1} s", frame.time),
        20.0,
        Rgb(255, 255, 255),
        Some(Rgb(20, 20, 20)),
    );
}

/// One vehicle's sampled futures: its id and K lines of future positions (m, from the first
/// step on; the vehicle's position now is prepended).
pub type Futures = (String, Vec<Vec<[f64; 2]>>);

/// The scene at `frames[t]` with each vehicle's sampled futures (red, over the vehicles) and
/// its recorded future over the same `horizon` frames (white, where the frames have it), the
/// labels on top and a key: the paper's Fig. 6, and what `maip-client replay` draws.
pub fn predictions_view(
    layout: &Layout,
    frames: &[Frame],
    t: usize,
    futures: &[Futures],
    horizon: usize,
) -> Result<Canvas, RenderError> {
    let frame = &frames[t];
    let mut c = scene_base(layout, frame, None)?;
    for (id, samples) in futures {
        let Some(now) = frame.vehicle(id) else {
            continue;
        };
        let mut truth = vec![[now.x, now.y]];
        truth.extend(
            (1..=horizon)
                .map_while(|k| frames.get(t + k)?.vehicle(id))
                .map(|w| [w.x, w.y]),
        );
        for s in samples {
            let mut line = vec![[now.x, now.y]];
            line.extend(s);
            c.line(&line, 0.35, Rgb(235, 35, 45), 140);
        }
        // Over the samples, thin and outlined: visible where they cover it.
        c.line(&truth, 0.32, Rgb(20, 20, 20), 220);
        c.line(&truth, 0.16, Rgb(255, 255, 255), 255);
    }
    label(&mut c, frame);
    let k = futures.first().map_or(0, |f| f.1.len());
    let key = format!(
        "red: K = {k} sampled futures · white: recorded future ({:.1} s)",
        horizon as f64 * crate::scene::DT
    );
    let y = c.height() as f32 - 24.0;
    c.text_px(
        8.0,
        y,
        &key,
        15.0,
        Rgb(255, 255, 255),
        Some(Rgb(20, 20, 20)),
    );
    Ok(c)
}
