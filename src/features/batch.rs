//! The one batch builder: frames + the ids to predict → the model's input tensors.

use burn::tensor::{Device, Tensor, TensorData};

use super::FeatureError;
use super::dynamic::{FrameRaster, VEHICLE};
use super::ego::{InputFrame, Pose, Window};
use super::mask::{MaskBuffer, mask_into};
use super::raster::SparseRasters;
use super::state::{Normalizer, STATE_FEATURES, state_row};
use crate::map::Layout;
use crate::scene::Frame;

use std::borrow::Cow;

/// Builds the inputs of a batch of vehicles of one scene on one map.
#[derive(Debug, Clone)]
pub struct FeatureBuilder<'a> {
    /// The layout the model reads ([`Layout::for_model`]): a left-hand map's mirror image.
    layout: &'a Layout,
    /// For a left-hand map, the line x = axis its scenes are mirrored about first.
    mirror: Option<f64>,
    history: usize,
    norm: Normalizer,
    frame: InputFrame,
}

/// A batch's inputs (B vehicles, T = T_h frames, H = W grid cells): the rasters as their
/// non-zero cells, X4 as a flat row-major buffer.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Batch {
    pub ids: Vec<String>,
    pub history: usize,
    /// Cells per grid side (H = W).
    pub cells: usize,
    /// X̂2 = M ⊙ X2: `[B, T, H, W]`, plane b·T + t.
    pub x2: SparseRasters,
    /// X3: `[B, T, H, W]`.
    pub x3: SparseRasters,
    /// X4, normalised: `[B, T, F]`.
    pub x4: Vec<f32>,
    /// Egocentric input only: each vehicle's window of X1, `[B, 1, H, W]` (allocentric input
    /// has one X1 per map, cached).
    pub x1: Option<SparseRasters>,
    /// Each vehicle's current yaw, rad: what its predicted yaw changes are added to (X4's
    /// yaw is relative to it in egocentric input). Mirrored where `mirrored` says so.
    pub headings: Vec<f32>,
    /// Per vehicle, whether its scene was mirrored (a left-hand map): its predicted headings
    /// are then mirrored back ([`crate::scene::mirrored_yaw`]).
    pub mirrored: Vec<bool>,
}

/// A batch on a device.
#[derive(Debug, Clone)]
pub struct BatchTensors {
    /// Egocentric input: `[B, 1, H, W]`.
    pub x1: Option<Tensor<4>>,
    /// `[B, T, H, W]`
    pub x2: Tensor<4>,
    /// `[B, T, H, W]`
    pub x3: Tensor<4>,
    /// `[B, T, F]`
    pub x4: Tensor<3>,
}

impl Batch {
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// Appends `other`'s vehicles (built with the same T_h and grid) after this batch's.
    pub fn extend(&mut self, other: Batch) {
        assert_eq!(
            (self.history, self.cells),
            (other.history, other.cells),
            "batches of one builder"
        );
        assert_eq!(
            self.x1.is_some(),
            other.x1.is_some(),
            "batches of one input frame"
        );
        self.ids.extend(other.ids);
        if let (Some(a), Some(b)) = (&mut self.x1, &other.x1) {
            a.extend(b);
        }
        self.headings.extend(other.headings);
        self.mirrored.extend(other.mirrored);
        self.x2.extend(&other.x2);
        self.x3.extend(&other.x3);
        self.x4.extend(other.x4);
    }

    /// The batch on `device`, X̂2 and X3 densified.
    pub fn into_tensors(self, device: &Device) -> BatchTensors {
        let (b, t, n) = (self.len(), self.history, self.cells);
        BatchTensors {
            x1: self.x1.map(|x1| x1.to_tensor([b, 1, n, n], device)),
            x2: self.x2.to_tensor([b, t, n, n], device),
            x3: self.x3.to_tensor([b, t, n, n], device),
            x4: Tensor::<3>::from_data(TensorData::new(self.x4, [b, t, STATE_FEATURES]), device),
        }
    }
}

impl<'a> FeatureBuilder<'a> {
    /// Inputs on map `layout` (for a left-hand map, read mirrored: [`Layout::mirrored`]).
    pub fn new(layout: &'a Layout, history: usize, norm: Normalizer) -> Result<Self, FeatureError> {
        norm.check()?;
        Ok(Self {
            layout: layout.for_model(),
            mirror: layout.mirror_axis(),
            history: history.max(1),
            norm,
            frame: InputFrame::Allocentric,
        })
    }

    /// The builder for inputs in `frame` (a model's `input_frame`).
    pub fn with_frame(mut self, frame: InputFrame) -> Self {
        self.frame = frame;
        self
    }

    pub fn frame(&self) -> InputFrame {
        self.frame
    }

    /// The window of egocentric input for a vehicle whose current state is `now`.
    fn window_of(&self, now: &crate::scene::Vehicle) -> Option<(Pose, Window)> {
        (self.frame == InputFrame::Egocentric).then(|| {
            let pose = Pose::of(now);
            (pose, Window::new(self.layout.grid, pose))
        })
    }

    /// The layout the model reads (a left-hand map's mirror image).
    /// T_h: the frames of history it reads.
    pub fn history(&self) -> usize {
        self.history
    }

    pub fn layout(&self) -> &Layout {
        self.layout
    }

    /// Whether scenes are mirrored before they are read (a left-hand map).
    pub fn mirrors(&self) -> bool {
        self.mirror.is_some()
    }

    /// X1 as a tensor: `[1, 1, H, W]`.
    pub fn x1_tensor(&self, device: &Device) -> Tensor<4> {
        let n = self.layout.grid.cells;
        Tensor::<4>::from_data(
            TensorData::new(self.layout.x1.clone(), [1, 1, n, n]),
            device,
        )
    }

    /// For slot k = 0..T_h (oldest first) of `id`, the index into `window` of the frame it is
    /// built from: the frame itself where the vehicle is seen, else its oldest observed frame of
    /// the run that reaches the last frame (the short-history rule).
    /// `seen`: [`presence`] of `id` in `window`.
    fn sources(&self, id: &str, seen: &[Option<usize>]) -> Result<Vec<usize>, FeatureError> {
        let last = seen.len() - 1;
        if seen[last].is_none() {
            return Err(FeatureError::UnknownVehicle(id.to_owned()));
        }
        let mut first = last;
        while first > 0 && seen[first - 1].is_some() {
            first -= 1;
        }
        let missing = self.history - seen.len();
        Ok((0..self.history)
            .map(|k| k.saturating_sub(missing).max(first))
            .collect())
    }

    /// The unnormalised X4 rows of `id` (for fitting the normaliser on training windows).
    pub fn raw_states(
        &self,
        frames: &[Frame],
        id: &str,
    ) -> Result<Vec<[f32; STATE_FEATURES]>, FeatureError> {
        let window = self.window(frames)?;
        let window = &window[..];
        let seen = presence(window, id);
        let sources = self.sources(id, &seen)?;
        let last = window.len() - 1;
        let ego = self.window_of(&window[last].vehicles[seen[last].expect("sources checked it")]);
        Ok(sources
            .into_iter()
            .map(|s| {
                let v = &window[s].vehicles[seen[s].expect("sources point at frames with it")];
                let previous = previous_yaw(window, &seen, s);
                let pos = self.layout.locate(v.x, v.y, v.yaw);
                let colours = self.layout.colours(&window[s].signals);
                let row = state_row(self.layout, v, pos, previous, &colours);
                match &ego {
                    Some((pose, _)) => pose.row(v, row).to_array(),
                    None => row.to_array(),
                }
            })
            .collect())
    }

    /// Fits the X4 normaliser on every `every`-th window of the given (training) episodes.
    pub fn fit_normalizer(
        &self,
        episodes: &[crate::scene::Episode],
        spec: crate::dataset::WindowSpec,
        every: usize,
    ) -> Result<Normalizer, FeatureError> {
        let mut rows = Vec::new();
        for e in episodes {
            for w in crate::dataset::windows(&e.frames, spec)
                .iter()
                .step_by(every.max(1))
            {
                rows.extend(self.raw_states(&e.frames[..=w.current], &w.vehicle)?);
            }
        }
        Ok(Normalizer::fit(rows.iter()))
    }

    /// The last T_h frames, mirrored for a left-hand map.
    fn window<'f>(&self, frames: &'f [Frame]) -> Result<Cow<'f, [Frame]>, FeatureError> {
        if frames.is_empty() {
            return Err(FeatureError::NoFrames);
        }
        let window = &frames[frames.len().saturating_sub(self.history)..];
        Ok(match self.mirror {
            Some(axis) => Cow::Owned(window.iter().map(|f| f.mirrored(axis)).collect()),
            None => Cow::Borrowed(window),
        })
    }

    /// Inputs for `targets` in the scene `frames` (oldest first; the last is the current frame
    /// t; only the last T_h are used).
    pub fn build(&self, frames: &[Frame], targets: &[&str]) -> Result<Batch, FeatureError> {
        let window = self.window(frames)?;
        let window = &window[..];
        let (t, cells) = (self.history, self.layout.grid.cells);
        let plane = cells * cells;
        for (i, id) in targets.iter().enumerate() {
            if targets[..i].contains(id) {
                return Err(FeatureError::DuplicateVehicle((*id).to_owned()));
            }
        }
        let seen: Vec<Vec<Option<usize>>> = targets.iter().map(|id| presence(window, id)).collect();
        let sources = targets
            .iter()
            .zip(&seen)
            .map(|(id, seen)| self.sources(id, seen))
            .collect::<Result<Vec<_>, _>>()?;
        // X2 of each frame is shared by every vehicle: draw each needed frame once and keep its
        // non-zero cells (ascending) and its vehicles' footprints (X3).
        let mut x2_frames: Vec<Option<FrameRaster>> = vec![None; window.len()];
        for s in sources.iter().flatten() {
            if x2_frames[*s].is_none() {
                x2_frames[*s] = Some(FrameRaster::new(self.layout, &window[*s]));
            }
        }
        let b = targets.len();
        let mut x2 = SparseRasters::new(plane);
        let mut x3 = SparseRasters::new(plane);
        let mut x4 = vec![0.0f32; b * t * STATE_FEATURES];
        let mut x1 = (self.frame == InputFrame::Egocentric).then(|| SparseRasters::new(plane));
        let mut headings = Vec::with_capacity(b);
        let mut buffer = MaskBuffer::new(plane);
        let last = window.len() - 1;
        for (bi, (src, seen)) in sources.iter().zip(&seen).enumerate() {
            let now = &window[last].vehicles[seen[last].expect("sources checked it")];
            headings.push(now.yaw as f32);
            let ego = self.window_of(now);
            if let (Some(x1), Some((_, w))) = (&mut x1, &ego) {
                x1.push_plane(w.sample(&self.layout.x1));
            }
            for (k, &s) in src.iter().enumerate() {
                let f = &window[s];
                let index = seen[s].expect("sources point at frames with it");
                let v = &f.vehicles[index];
                // Map matching once per vehicle and frame: the mask and X4 both need it.
                let pos = self.layout.locate(v.x, v.y, v.yaw);
                let drawn = x2_frames[s].as_ref().expect("drawn above");
                let m = mask_into(self.layout, v, pos, &drawn.colours, &mut buffer);
                // X̂2 = M ⊙ X2 (eq. 6) on X2's non-zero cells.
                let masked = drawn.x2.iter().filter(|&&(c, _)| m.attended(c)).copied();
                let footprint = drawn.footprint(index).iter().map(|&c| (c, VEHICLE));
                let previous = previous_yaw(window, seen, s);
                let row = state_row(self.layout, v, pos, previous, &drawn.colours);
                let row = match &ego {
                    Some((pose, w)) => {
                        x2.push_plane(w.carry(masked));
                        x3.push_plane(w.carry(footprint));
                        pose.row(v, row)
                    }
                    None => {
                        x2.push_plane(masked);
                        x3.push_plane(footprint);
                        row
                    }
                };
                let mut row = row.to_array();
                self.norm.apply(&mut row);
                let at = (bi * t + k) * STATE_FEATURES;
                x4[at..at + STATE_FEATURES].copy_from_slice(&row);
            }
        }
        Ok(Batch {
            ids: targets.iter().map(|s| (*s).to_owned()).collect(),
            history: t,
            cells,
            x2,
            x3,
            x4,
            x1,
            headings,
            mirrored: vec![self.mirror.is_some(); b],
        })
    }
}

/// The index of `id` among the vehicles of each frame of `window`, `None` where it is not
/// seen. Each frame is asked first at the index the vehicle had in the frame after it (clients
/// and recordings mostly keep their order), then searched; this runs once per vehicle, where
/// three searches per vehicle and frame ran before. Ids are unique within a frame (the service
/// validates it; recordings have them so), so the hint finds what a search would.
fn presence(window: &[Frame], id: &str) -> Vec<Option<usize>> {
    let mut seen = vec![None; window.len()];
    let mut hint: Option<usize> = None;
    for (s, f) in window.iter().enumerate().rev() {
        let at = hint
            .filter(|&i| f.vehicles.get(i).is_some_and(|v| v.id == id))
            .or_else(|| f.vehicles.iter().position(|v| v.id == id));
        seen[s] = at;
        hint = at.or(hint);
    }
    seen
}

/// The yaw of the vehicle seen at `window[s]` (`seen`: its [`presence`]) one frame earlier.
fn previous_yaw(window: &[Frame], seen: &[Option<usize>], s: usize) -> Option<f64> {
    let p = s.checked_sub(1)?;
    seen[p].map(|i| window[p].vehicles[i].yaw)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::map::layout::tests::shipped;
    use crate::scene::{SignalColour, Vehicle};

    /// A southbound car on N2C lane 2 moving 1 m per frame, and a parked one that appears late.
    fn frames(n: usize) -> Vec<Frame> {
        (0..n)
            .map(|t| {
                let mut vs = vec![Vehicle {
                    x: -4.8,
                    y: 45.0 - t as f64,
                    yaw: -std::f64::consts::FRAC_PI_2,
                    ..vehicle("a")
                }];
                if t + 3 >= n {
                    vs.push(Vehicle {
                        x: 8.0,
                        y: -30.0,
                        yaw: std::f64::consts::FRAC_PI_2,
                        ..vehicle("b")
                    });
                }
                Frame {
                    step: t as u32,
                    time: t as f64 * 0.2,
                    vehicles: vs,
                    pedestrians: vec![],
                    signals: [
                        ("ns".to_owned(), SignalColour::Green),
                        ("ew".to_owned(), SignalColour::Red),
                    ]
                    .into(),
                }
            })
            .collect()
    }

    #[test]
    fn presence_finds_what_a_search_finds_whatever_the_order() {
        let mut w = frames(12);
        // Reorder and drop vehicles from frame to frame.
        for (t, f) in w.iter_mut().enumerate() {
            f.vehicles.extend(["c", "d", "e"].map(vehicle));
            f.vehicles.rotate_left(t % 4);
            if t % 3 == 0 {
                f.vehicles.retain(|v| v.id != "d");
            }
        }
        for id in ["a", "b", "c", "d", "e", "x"] {
            let want: Vec<Option<usize>> = w
                .iter()
                .map(|f| f.vehicles.iter().position(|v| v.id == id))
                .collect();
            assert_eq!(presence(&w, id), want, "{id}");
        }
    }

    #[test]
    fn shapes_and_tensors() {
        let l = shipped(1.0);
        let fb = FeatureBuilder::new(&l, 10, Normalizer::identity()).unwrap();
        let b = fb.build(&frames(12), &["a", "b"]).unwrap();
        let plane = 100 * 100;
        assert_eq!(
            (b.x2.planes(), b.x3.planes(), b.x4.len()),
            (2 * 10, 2 * 10, 2 * 10 * STATE_FEATURES)
        );
        assert_eq!((b.x2.plane_len(), b.x3.plane_len()), (plane, plane));
        let t = b.clone().into_tensors(&crate::features::tests::cpu());
        assert_eq!(t.x2.dims(), [2, 10, 100, 100]);
        assert_eq!(t.x3.dims(), [2, 10, 100, 100]);
        assert_eq!(t.x4.dims(), [2, 10, STATE_FEATURES]);
        assert_eq!(
            fb.x1_tensor(&crate::features::tests::cpu()).dims(),
            [1, 1, 100, 100]
        );
        // X3 holds the vehicle (1.0) and nothing else.
        let x3_a: f32 = b.x3.dense_plane(9).iter().sum();
        assert!(
            (6.0..=12.0).contains(&x3_a),
            "a 4.5 × 1.8 m car covers ~8 cells: {x3_a}"
        );
        // The masked dynamic map keeps the vehicle itself (its lane is attended).
        assert!(b.x2.dense_plane(9).contains(&1.0));
    }

    /// The rasters as their non-zero cells hold exactly the dense construction of eq. 6:
    /// X2 painted class over class, X̂2 = M ⊙ X2 cell by cell, X3 the vehicle drawn on an
    /// empty map.
    #[test]
    fn sparse_rasters_equal_the_dense_construction() {
        use crate::features::dynamic::{PEDESTRIAN, PEDESTRIAN_SIZE, draw_vehicle, light_code};
        use crate::features::mask::mask;
        // X2 painted cell by cell, class over class, as Fig. 3 describes it.
        let paint_x2 = |l: &Layout, f: &Frame| {
            let mut out = vec![0.0; l.grid.len()];
            for h in &l.heads {
                let code = f
                    .signals
                    .get(l.group_name(h.group))
                    .copied()
                    .map_or(0.0, light_code);
                for &c in &h.cells {
                    out[c] = code;
                }
            }
            for p in &f.pedestrians {
                for c in l
                    .grid
                    .oriented_box_cells(p.x, p.y, 0.0, PEDESTRIAN_SIZE, PEDESTRIAN_SIZE)
                {
                    out[c] = PEDESTRIAN;
                }
            }
            for v in &f.vehicles {
                draw_vehicle(l, v, &mut out);
            }
            out
        };
        let l = shipped(1.0);
        let fb = FeatureBuilder::new(&l, 10, Normalizer::identity()).unwrap();
        let mut fs = frames(12);
        for f in &mut fs {
            // One on a crosswalk, one under car "a"'s path (the car covers it as it passes).
            for (id, x, y) in [("p", -4.0, 12.0), ("q", -4.8, 40.0)] {
                f.pedestrians.push(crate::scene::Pedestrian {
                    id: id.into(),
                    x,
                    y,
                    edge: String::new(),
                });
            }
        }
        let b = fb.build(&fs, &["a", "b"]).unwrap();
        let window = &fs[2..];
        for (bi, id) in ["a", "b"].into_iter().enumerate() {
            let src = fb.sources(id, &presence(window, id)).unwrap();
            for (k, &s) in src.iter().enumerate() {
                let f = &window[s];
                let v = f.vehicle(id).unwrap();
                let m = mask(&l, v, l.locate(v.x, v.y, v.yaw), &l.colours(&f.signals));
                let x2: Vec<f32> = paint_x2(&l, f).iter().zip(&m).map(|(d, m)| d * m).collect();
                let mut x3 = vec![0.0; l.grid.len()];
                draw_vehicle(&l, v, &mut x3);
                assert_eq!(b.x2.dense_plane(bi * 10 + k), x2, "X̂2 of {id} at slot {k}");
                assert_eq!(b.x3.dense_plane(bi * 10 + k), x3, "X3 of {id} at slot {k}");
            }
        }
        assert!(
            b.x2.nonzeros() > b.x3.nonzeros(),
            "X̂2 holds more than the vehicle"
        );
    }

    #[test]
    fn short_histories_repeat_the_oldest_observed_frame() {
        let l = shipped(1.0);
        let fb = FeatureBuilder::new(&l, 10, Normalizer::identity()).unwrap();
        let fs = frames(12);
        let b = fb.build(&fs, &["a", "b"]).unwrap();
        const F: usize = STATE_FEATURES;
        let row = |bi: usize, k: usize| &b.x4[(bi * 10 + k) * F..(bi * 10 + k + 1) * F];
        // "a" is seen in all ten frames: its y falls by 1 m a frame.
        assert_eq!(row(0, 0)[1], 45.0 - 2.0);
        assert_eq!(row(0, 9)[1], 45.0 - 11.0);
        // "b" is seen in the last three only: slots 0..=7 copy the oldest of those.
        for k in 0..8 {
            assert_eq!(row(1, k), row(1, 7));
        }
        // Fewer frames than T_h: padded the same way.
        let short = fb.build(&fs[..4], &["a"]).unwrap();
        let first = &short.x4[..F];
        assert!(short.x4.chunks(F).take(7).all(|r| r == first));
        assert_ne!(&short.x4[7 * F..8 * F], first);
        assert_eq!(fb.raw_states(&fs[..4], "a").unwrap().len(), 10);
    }

    #[test]
    fn bad_requests_are_errors() {
        let l = shipped(1.0);
        let fb = FeatureBuilder::new(&l, 10, Normalizer::identity()).unwrap();
        assert_eq!(fb.build(&[], &["a"]), Err(FeatureError::NoFrames));
        assert_eq!(
            fb.build(&frames(5), &["z"]),
            Err(FeatureError::UnknownVehicle("z".into()))
        );
        assert_eq!(
            fb.build(&frames(5), &["a", "a"]),
            Err(FeatureError::DuplicateVehicle("a".into()))
        );
        assert!(
            FeatureBuilder::new(
                &l,
                10,
                Normalizer {
                    mean: vec![],
                    std: vec![]
                }
            )
            .is_err()
        );
    }
}
