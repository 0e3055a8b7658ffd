//! Text in the pictures: DejaVu Sans (`assets/fonts/`, its licence beside it), rasterised
//! with ab_glyph and blended onto the canvas, and labels placed so that they do not overlap
//! each other or the boxes they name.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};

use super::canvas::{Canvas, Rgb};

const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn font() -> &'static FontRef<'static> {
    static F: OnceLock<FontRef<'static>> = OnceLock::new();
    F.get_or_init(|| FontRef::try_from_slice(FONT).expect("the bundled font parses"))
}

/// A box in pixels: left, top, right, bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PxRect {
    pub x0: f32,
    pub y0: f32,
    pub x1: f32,
    pub y1: f32,
}

impl PxRect {
    pub fn overlap(&self, o: &PxRect) -> f32 {
        let w = (self.x1.min(o.x1) - self.x0.max(o.x0)).max(0.0);
        let h = (self.y1.min(o.y1) - self.y0.max(o.y0)).max(0.0);
        w * h
    }

    fn inside(&self, width: f32, height: f32) -> bool {
        self.x0 >= 0.0 && self.y0 >= 0.0 && self.x1 <= width && self.y1 <= height
    }
}

/// The width and height in pixels of `text` at `size` px (the em).
pub fn measure(text: &str, size: f32) -> (f32, f32) {
    let f = font().as_scaled(PxScale::from(size));
    let mut width = 0.0;
    let mut last = None;
    for ch in text.chars() {
        let id = f.glyph_id(ch);
        if let Some(prev) = last {
            width += f.kern(prev, id);
        }
        width += f.h_advance(id);
        last = Some(id);
    }
    (width, f.ascent() - f.descent())
}

impl Canvas {
    /// `text` at `size` px with its top-left corner at pixel (x, y), in `c`, over a one-pixel
    /// halo of `halo` that keeps it readable on any background.
    pub fn text_px(&mut self, x: f32, y: f32, text: &str, size: f32, c: Rgb, halo: Option<Rgb>) {
        if let Some(h) = halo {
            for (dx, dy) in [(-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0)] {
                self.glyphs(x + dx, y + dy, text, size, h);
            }
        }
        self.glyphs(x, y, text, size, c);
    }

    /// `text` with its top-left corner at world point `at`.
    pub fn text(&mut self, at: [f64; 2], text: &str, size: f32, c: Rgb) {
        let (x, y) = self.to_px(at);
        self.text_px(x, y, text, size, c, Some(Rgb(20, 20, 20)));
    }

    fn glyphs(&mut self, x: f32, y: f32, text: &str, size: f32, c: Rgb) {
        let f = font().as_scaled(PxScale::from(size));
        let mut caret = x;
        let baseline = y + f.ascent();
        let mut last = None;
        for ch in text.chars() {
            let id = f.glyph_id(ch);
            if let Some(prev) = last {
                caret += f.kern(prev, id);
            }
            let glyph = id.with_scale_and_position(size, point(caret, baseline));
            caret += f.h_advance(id);
            last = Some(id);
            if let Some(outline) = font().outline_glyph(glyph) {
                let b = outline.px_bounds();
                outline.draw(|gx, gy, coverage| {
                    let (px, py) = (b.min.x as i64 + gx as i64, b.min.y as i64 + gy as i64);
                    self.blend(px, py, c, coverage);
                });
            }
        }
    }

    /// Where [`Canvas::labels`] puts each label: beside its box, on the first side where it
    /// overlaps no other label, no box and stays inside the picture, trying farther out ring
    /// by ring; where none is free, where it overlaps least. With each: whether it stands off
    /// its box (and gets a leader line).
    pub fn place_labels(&self, items: &[(PxRect, String)], size: f32) -> Vec<(PxRect, bool)> {
        let (width, height) = (self.width() as f32, self.height() as f32);
        let boxes: Vec<PxRect> = items.iter().map(|(b, _)| *b).collect();
        let mut placed: Vec<(PxRect, bool)> = Vec::new();
        for (anchor, text) in items {
            let (w, h) = measure(text, size);
            let gap = 2.0;
            let (cx, cy) = ((anchor.x0 + anchor.x1) / 2.0, (anchor.y0 + anchor.y1) / 2.0);
            // Right, left, above, below, then the four corners; each ring farther out.
            let mut candidates = Vec::new();
            for ring in [0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0] {
                let far = ring * h;
                candidates.extend([
                    (anchor.x1 + gap + far, cy - h / 2.0),
                    (anchor.x0 - gap - w - far, cy - h / 2.0),
                    (cx - w / 2.0, anchor.y0 - gap - h - far),
                    (cx - w / 2.0, anchor.y1 + gap + far),
                    (anchor.x1 + gap + far, anchor.y0 - h - far),
                    (anchor.x0 - gap - w - far, anchor.y0 - h - far),
                    (anchor.x1 + gap + far, anchor.y1 + far),
                    (anchor.x0 - gap - w - far, anchor.y1 + far),
                ]);
            }
            let scored = candidates.iter().enumerate().map(|(i, &(x, y))| {
                let r = PxRect {
                    x0: x,
                    y0: y,
                    x1: x + w,
                    y1: y + h,
                };
                let clash: f32 = placed
                    .iter()
                    .map(|(p, _)| p)
                    .chain(&boxes)
                    .map(|o| r.overlap(o))
                    .sum();
                let outside = if r.inside(width, height) { 0.0 } else { w * h };
                (clash + outside, r, i >= 8)
            });
            let mut best = (f32::INFINITY, *anchor, false);
            for c in scored {
                if c.0 < best.0 {
                    best = c;
                }
                if best.0 == 0.0 {
                    break;
                }
            }
            placed.push((best.1, best.2));
        }
        placed
    }

    /// Draws a label for each `(box, text)` where [`Canvas::place_labels`] puts it.
    pub fn labels(&mut self, items: &[(PxRect, String)], size: f32, c: Rgb) {
        for ((anchor, text), (r, far)) in items.iter().zip(self.place_labels(items, size)) {
            if far {
                let from = ((anchor.x0 + anchor.x1) / 2.0, (anchor.y0 + anchor.y1) / 2.0);
                let to = (from.0.clamp(r.x0, r.x1), from.1.clamp(r.y0, r.y1));
                self.line_px(&[from, to], 1.0, c, 170);
            }
            self.text_px(r.x0, r.y0, text, size, c, Some(Rgb(20, 20, 20)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_drawn_in_its_colour_within_its_measured_box() {
        let mut c = Canvas::new(0.0, 0.0, 100.0, 2.0, Rgb(0, 0, 0)).unwrap();
        let (w, h) = measure("N_left.3", 16.0);
        assert!(w > 40.0 && w < 90.0 && h > 14.0 && h < 22.0, "{w} × {h}");
        c.text_px(10.0, 10.0, "N_left.3", 16.0, Rgb(255, 255, 255), None);
        let mut lit = 0;
        for y in 0..200 {
            for x in 0..200 {
                if c.pixel(x, y) != Rgb(0, 0, 0) {
                    lit += 1;
                    let (x, y) = (x as f32, y as f32);
                    assert!(
                        (9.0..=11.0 + w).contains(&x) && (9.0..=11.0 + h).contains(&y),
                        "({x}, {y}) outside"
                    );
                }
            }
        }
        // Glyphs cover a good part of their box, antialiased (grey edges).
        assert!(lit as f32 > 0.15 * w * h, "{lit} px lit");
        assert!(
            (0..200)
                .flat_map(|y| (0..200).map(move |x| (x, y)))
                .any(|(x, y)| matches!(c.pixel(x, y), Rgb(r, _, _) if r > 20 && r < 230))
        );
    }

    #[test]
    fn labels_of_crowded_boxes_do_not_overlap() {
        let mut c = Canvas::new(0.0, 0.0, 100.0, 4.0, Rgb(0, 0, 0)).unwrap();
        // Ten vehicles in a queue, 6 px apart: labels beside them would all collide.
        let items: Vec<(PxRect, String)> = (0..10)
            .map(|i| {
                let x = 150.0 + 7.0 * i as f32;
                (
                    PxRect {
                        x0: x,
                        y0: 200.0,
                        x1: x + 5.0,
                        y1: 208.0,
                    },
                    format!("W_left.{i}"),
                )
            })
            .collect();
        let rects: Vec<PxRect> = c
            .place_labels(&items, 12.0)
            .into_iter()
            .map(|p| p.0)
            .collect();
        for (i, a) in rects.iter().enumerate() {
            for b in &rects[i + 1..] {
                assert_eq!(a.overlap(b), 0.0, "{a:?} and {b:?}");
            }
            for (anchor, _) in &items {
                assert_eq!(a.overlap(anchor), 0.0, "{a:?} over a box");
            }
        }
        c.labels(&items, 12.0, Rgb(255, 255, 255));
    }
}
