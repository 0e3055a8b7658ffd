//! A thin layer over tiny-skia: world-coordinate drawing (text is in [`super::text`]).

use std::path::Path;

use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

use super::RenderError;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb(pub u8, pub u8, pub u8);

/// A picture of the square world area `[x0, x0 + size] × [y0, y0 + size]`, `px` pixels per metre,
/// y up.
pub struct Canvas {
    pixmap: Pixmap,
    x0: f64,
    y0: f64,
    size: f64,
    px: f64,
}

impl Canvas {
    pub fn new(
        x0: f64,
        y0: f64,
        size: f64,
        px_per_m: f64,
        background: Rgb,
    ) -> Result<Self, RenderError> {
        let side = (size * px_per_m).round() as u32;
        let mut pixmap = Pixmap::new(side, side).ok_or(RenderError::Size {
            width: side,
            height: side,
        })?;
        pixmap.fill(tiny_skia::Color::from_rgba8(
            background.0,
            background.1,
            background.2,
            255,
        ));
        Ok(Self {
            pixmap,
            x0,
            y0,
            size,
            px: px_per_m,
        })
    }

    /// World (m) → pixel.
    pub fn to_px(&self, [x, y]: [f64; 2]) -> (f32, f32) {
        (
            ((x - self.x0) * self.px) as f32,
            ((self.y0 + self.size - y) * self.px) as f32,
        )
    }

    fn paint(c: Rgb, alpha: u8) -> Paint<'static> {
        let mut p = Paint::default();
        p.set_color_rgba8(c.0, c.1, c.2, alpha);
        p.anti_alias = true;
        p
    }

    pub fn polygon(&mut self, points: &[[f64; 2]], c: Rgb, alpha: u8) {
        // Degenerate outlines (SUMO writes some walking areas as a line) have nothing to fill.
        let twice_area: f64 = (0..points.len())
            .map(|i| {
                let (a, b) = (points[i], points[(i + 1) % points.len()]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum();
        if twice_area.abs() < 1e-9 {
            return;
        }
        let mut pb = self.trace(points);
        pb.close();
        if let Some(path) = pb.finish() {
            self.pixmap.fill_path(
                &path,
                &Self::paint(c, alpha),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// A path through the points, in pixels.
    fn trace(&self, points: &[[f64; 2]]) -> PathBuilder {
        let mut pb = PathBuilder::new();
        for (i, p) in points.iter().enumerate() {
            let (x, y) = self.to_px(*p);
            if i == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        pb
    }

    /// A polyline `width` metres wide; one shorter than a pixel (a stopped vehicle's future)
    /// draws nothing.
    pub fn line(&mut self, points: &[[f64; 2]], width_m: f64, c: Rgb, alpha: u8) {
        let length: f64 = points
            .windows(2)
            .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
            .sum();
        if length * self.px < 1.0 {
            return;
        }
        let px: Vec<(f32, f32)> = points.iter().map(|&p| self.to_px(p)).collect();
        self.line_px(&px, (width_m * self.px) as f32, c, alpha);
    }

    /// A rectangle of `[length, width]` m centred at `[x, y]`, heading `yaw`, opaque.
    pub fn oriented_box(&mut self, [x, y]: [f64; 2], yaw: f64, [length, width]: [f64; 2], c: Rgb) {
        let (co, si) = (yaw.cos(), yaw.sin());
        let (hl, hw) = (0.5 * length, 0.5 * width);
        let corners = [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
            .map(|(a, b)| [x + a * co - b * si, y + a * si + b * co]);
        self.polygon(&corners, c, 255);
    }

    pub fn circle(&mut self, x: f64, y: f64, radius_m: f64, c: Rgb) {
        let (px, py) = self.to_px([x, y]);
        if let Some(path) = PathBuilder::from_circle(px, py, (radius_m * self.px) as f32) {
            self.pixmap.fill_path(
                &path,
                &Self::paint(c, 255),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// Fills pixel-space rectangle (for grid cells and text).
    pub fn rect_px(&mut self, x: f32, y: f32, w: f32, h: f32, c: Rgb) {
        if let Some(r) = Rect::from_xywh(x, y, w, h) {
            let mut p = Self::paint(c, 255);
            p.anti_alias = false;
            self.pixmap.fill_rect(r, &p, Transform::identity(), None);
        }
    }

    /// Blends `c` at `coverage` (0..1) over pixel (x, y); outside the picture, nothing.
    pub(super) fn blend(&mut self, x: i64, y: i64, c: Rgb, coverage: f32) {
        let (w, h) = (
            i64::from(self.pixmap.width()),
            i64::from(self.pixmap.height()),
        );
        if !(0..w).contains(&x) || !(0..h).contains(&y) || coverage <= 0.0 {
            return;
        }
        let a = coverage.min(1.0);
        let i = (y * w + x) as usize;
        let px = &mut self.pixmap.pixels_mut()[i];
        // The canvas is opaque (its background fills it), so premultiplied is plain colour.
        let mix =
            |dst: u8, src: u8| (f32::from(src) * a + f32::from(dst) * (1.0 - a)).round() as u8;
        if let Some(p) = tiny_skia::PremultipliedColorU8::from_rgba(
            mix(px.red(), c.0),
            mix(px.green(), c.1),
            mix(px.blue(), c.2),
            255,
        ) {
            *px = p;
        }
    }

    /// A polyline in pixel coordinates, `width` px wide.
    pub fn line_px(&mut self, points: &[(f32, f32)], width: f32, c: Rgb, alpha: u8) {
        let mut pb = PathBuilder::new();
        for (i, &(x, y)) in points.iter().enumerate() {
            if i == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width,
                ..Stroke::default()
            };
            self.pixmap.stroke_path(
                &path,
                &Self::paint(c, alpha),
                &stroke,
                Transform::identity(),
                None,
            );
        }
    }

    pub fn save(&self, path: &Path) -> Result<(), RenderError> {
        self.pixmap.save_png(path).map_err(|e| RenderError::Write {
            path: path.display().to_string(),
            detail: e.to_string(),
        })
    }

    pub fn width(&self) -> u32 {
        self.pixmap.width()
    }

    pub fn height(&self) -> u32 {
        self.pixmap.height()
    }

    /// Metres to pixels.
    pub fn px_per_m(&self) -> f64 {
        self.px
    }

    /// RGBA bytes, row-major (for tests).
    pub fn pixel(&self, x: u32, y: u32) -> Rgb {
        let p = self.pixmap.pixel(x, y).expect("inside");
        Rgb(p.red(), p.green(), p.blue())
    }
}
