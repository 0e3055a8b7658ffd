//! Training and validation samples: every `stride`-th window of a split, turned into batches
//! by the same [`FeatureBuilder`] the server uses, with their labels. A set can span several
//! maps (a family data set): each episode belongs to one, and each sample is built with its
//! map's builder.

use rand::SeedableRng;
use rand::rngs::StdRng;

use crate::dataset::tracker::SensorSchedule;
use crate::dataset::{WindowSpec, windows};
use crate::features::target::{TARGET_CHANNELS, TargetScale, encode, floors, label_rows};
use crate::features::{Batch, FeatureBuilder, FeatureError, Normalizer};
use crate::scene::{Episode, Vehicle};

/// One window: a vehicle of an episode at a current frame.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sample {
    /// Index of its map (into the builders a batch is made with).
    pub map: usize,
    pub episode: usize,
    pub current: usize,
    pub vehicle: String,
}

/// The windows of a split.
#[derive(Debug)]
pub struct WindowSet {
    pub episodes: Vec<Episode>,
    pub samples: Vec<Sample>,
    pub spec: WindowSpec,
}

/// A batch's inputs and labels `[B, T_p · 2]` (target units).
#[derive(Debug)]
pub struct LabelledBatch {
    pub inputs: Batch,
    pub labels: Vec<f32>,
    /// Per label, the output at or below which it decodes to what was recorded
    /// ([`floors`]), `[B, T_p · 2]`.
    pub floors: Vec<f32>,
    /// Each vehicle's map (its X1, through the static branch).
    pub maps: Vec<usize>,
}

impl WindowSet {
    /// Every `stride`-th window (in frame order) of each episode, at most `limit` in all.
    /// Windows of one vehicle 0.2 s apart are nearly the same sample, so a stride loses little.
    pub fn new(
        episodes: Vec<Episode>,
        spec: WindowSpec,
        stride: usize,
        limit: Option<usize>,
    ) -> Self {
        Self::of_maps(vec![(0, episodes)], spec, stride, limit)
    }

    /// [`Self::new`] over the episodes of several maps: `(map index, its episodes)`.
    pub fn of_maps(
        parts: Vec<(usize, Vec<Episode>)>,
        spec: WindowSpec,
        stride: usize,
        limit: Option<usize>,
    ) -> Self {
        let mut samples = Vec::new();
        let mut episodes = Vec::new();
        for (map, eps) in parts {
            for ep in eps {
                let e = episodes.len();
                for w in windows(&ep.frames, spec).into_iter().step_by(stride.max(1)) {
                    samples.push(Sample {
                        map,
                        episode: e,
                        current: w.current,
                        vehicle: w.vehicle,
                    });
                }
                episodes.push(ep);
            }
        }
        Self::limited(episodes, samples, spec, limit)
    }

    fn limited(
        episodes: Vec<Episode>,
        mut samples: Vec<Sample>,
        spec: WindowSpec,
        limit: Option<usize>,
    ) -> Self {
        if let Some(n) = limit {
            // Spread a limited set over the whole split, not its first minutes.
            let step = samples.len().div_ceil(n.max(1)).max(1);
            samples = samples.into_iter().step_by(step).take(n).collect();
        }
        Self {
            episodes,
            samples,
            spec,
        }
    }

    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Raw label rows of the first `steps` frames of every `every`-th sample (for fitting the
    /// target scale).
    pub fn label_rows(&self, every: usize, steps: usize) -> Vec<[f32; TARGET_CHANNELS]> {
        self.samples
            .iter()
            .step_by(every.max(1))
            .flat_map(|s| self.raw_labels(s).into_iter().take(steps))
            .collect()
    }

    fn raw_labels(&self, s: &Sample) -> Vec<[f32; TARGET_CHANNELS]> {
        let (now, future) = self.window(s);
        label_rows(now, &future)
    }

    /// A sample's vehicle at its current frame and at each future frame.
    fn window(&self, s: &Sample) -> (&Vehicle, Vec<&Vehicle>) {
        let frames = &self.episodes[s.episode].frames;
        let now = frames[s.current]
            .vehicle(&s.vehicle)
            .expect("a window's vehicle is in its current frame");
        let future: Vec<_> = (1..=self.spec.future)
            .map(|k| {
                frames[s.current + k]
                    .vehicle(&s.vehicle)
                    .expect("a window's vehicle is in its future frames")
            })
            .collect();
        (now, future)
    }

    /// X4's normaliser fitted on every `every`-th sample (`builders`: one per map).
    pub fn fit_normalizer(
        &self,
        builders: &[FeatureBuilder<'_>],
        every: usize,
    ) -> Result<Normalizer, FeatureError> {
        let mut rows = Vec::new();
        for s in self.samples.iter().step_by(every.max(1)) {
            let frames = &self.episodes[s.episode].frames[..=s.current];
            rows.extend(builders[s.map].raw_states(frames, &s.vehicle)?);
        }
        Ok(Normalizer::fit(rows.iter()))
    }

    /// The batch of the samples at `indices`, labelled with their first `steps` future frames
    /// (T_p, or 1 for the recursive variant), frame k in units of `scales[k]`.
    ///
    /// With `sensor` `(schedule, salt)`, each sample's history is perturbed as a tracker's
    /// output ([`SensorSchedule::draw`], from a generator seeded by the salt and the sample's
    /// index, so a batch is the same however often it is built): its inputs come from the
    /// perturbed history and its labels are the recorded future relative to the perturbed
    /// current state — what a decoder starting from the tracker's report must output.
    pub fn batch(
        &self,
        builders: &[FeatureBuilder<'_>],
        scales: &[TargetScale],
        steps: usize,
        indices: &[usize],
        sensor: Option<(&SensorSchedule, u64)>,
    ) -> Result<LabelledBatch, FeatureError> {
        let mut inputs: Option<Batch> = None;
        let mut labels = Vec::with_capacity(indices.len() * steps * TARGET_CHANNELS);
        let mut floor = Vec::with_capacity(labels.capacity());
        let mut maps = Vec::with_capacity(indices.len());
        for &i in indices {
            let s = &self.samples[i];
            let frames = &self.episodes[s.episode].frames[..=s.current];
            let noisy = sensor.and_then(|(schedule, salt)| {
                let mut rng =
                    StdRng::seed_from_u64(salt ^ (i as u64).wrapping_mul(0x2545_f491_4f6c_dd1d));
                let noise = schedule.draw(&mut rng)?;
                // The history the builder reads (T_h frames), plus one for a yaw rate.
                let from = frames.len().saturating_sub(builders[s.map].history() + 1);
                Some(noise.perturb(&frames[from..], &mut rng))
            });
            let one = builders[s.map].build(noisy.as_deref().unwrap_or(frames), &[&s.vehicle])?;
            maps.push(s.map);
            match &mut inputs {
                Some(b) => b.extend(one),
                None => inputs = Some(one),
            }
            let (clean_now, future) = self.window(s);
            let now = noisy
                .as_ref()
                .and_then(|h| h.last())
                .and_then(|f| f.vehicle(&s.vehicle))
                .unwrap_or(clean_now);
            let mut rows = label_rows(now, &future[..steps]);
            if builders[s.map].mirrors() {
                // Read mirrored (a left-hand map): its turns are the other way round there.
                for [_, dyaw] in &mut rows {
                    *dyaw = -*dyaw;
                }
            }
            labels.extend(encode(&rows, scales));
            floor.extend(floors(now, &future[..steps], scales));
        }
        Ok(LabelledBatch {
            inputs: inputs.ok_or(FeatureError::NoFrames)?,
            labels,
            floors: floor,
            maps,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::windows::tests::vehicle;
    use crate::scene::{EpisodeMeta, Frame};

    /// A left-hand map's windows train the network on their mirror image: a scene on a map
    /// mirrored into left-hand traffic, itself mirrored, gives the unmirrored scene's inputs and
    /// labels (its yaw changes, of the other sign there, negated back).
    #[test]
    fn a_left_hand_map_s_windows_are_labelled_as_their_mirror_image() {
        let crate::map::mirror_tests::Pair {
            axis,
            right: (_, a),
            left: (_, b),
        } = crate::map::mirror_tests::pair("intersection", [0.0, 0.0]);
        // One vehicle turning left across the junction, 0.02 rad a frame.
        let frames: Vec<Frame> = (0..30u32)
            .map(|t| Frame {
                step: t,
                time: f64::from(t) * 0.2,
                vehicles: vec![Vehicle {
                    x: -20.0 + f64::from(t),
                    y: -2.0,
                    yaw: 0.02 * f64::from(t),
                    ..vehicle("v")
                }],
                pedestrians: vec![],
                signals: Default::default(),
            })
            .collect();
        let meta = EpisodeMeta {
            scenario: a.id.clone(),
            seed: 1,
            scale: 1.0,
            warmup_s: 0.0,
            duration_s: 6.0,
            dt: 0.2,
            sumo_version: String::new(),
            flagged_vehicles: vec![],
            teleports: 0,
            collisions: 0,
        };
        let episode = |frames| Episode {
            meta: meta.clone(),
            frames,
        };
        let spec = WindowSpec::new(10, 15).unwrap();
        let mirrored = frames.iter().map(|f| f.mirrored(axis)).collect();
        let on_right = WindowSet::new(vec![episode(frames)], spec, 1, None);
        let on_left = WindowSet::new(vec![episode(mirrored)], spec, 1, None);
        assert!(!on_right.is_empty());
        assert_eq!(on_right.len(), on_left.len());
        let norm = Normalizer::identity();
        let fa = FeatureBuilder::new(&a, 10, norm.clone()).unwrap();
        let fb = FeatureBuilder::new(&b, 10, norm).unwrap();
        let scales = vec![TargetScale::IDENTITY; 15];
        let all: Vec<usize> = (0..on_right.len()).collect();
        let x = on_right.batch(&[fa], &scales, 15, &all, None).unwrap();
        let y = on_left.batch(&[fb], &scales, 15, &all, None).unwrap();
        assert_eq!(x.inputs.x2, y.inputs.x2);
        assert_eq!(x.inputs.x3, y.inputs.x3);
        for (p, q) in x.inputs.x4.iter().zip(&y.inputs.x4) {
            assert!((p - q).abs() < 1e-4, "X4 {p} vs {q}");
        }
        for (p, q) in x.labels.iter().zip(&y.labels) {
            assert!((p - q).abs() < 1e-5, "label {p} vs {q}");
        }
        // There is a turn to negate: the yaw labels (odd entries) are not all zero.
        assert!(x.labels.iter().skip(1).step_by(2).any(|d| d.abs() > 0.01));
    }
}
