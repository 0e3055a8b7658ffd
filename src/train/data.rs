//! Training and validation samples: every `stride`-th window of a split, turned into batches
//! by the same [`FeatureBuilder`] the server uses, with their labels. A set can span several
//! maps (a family data set): each episode belongs to one, and each sample is built with its
//! map's builder.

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
    pub fn batch(
        &self,
        builders: &[FeatureBuilder<'_>],
        scales: &[TargetScale],
        steps: usize,
        indices: &[usize],
    ) -> Result<LabelledBatch, FeatureError> {
        let mut inputs: Option<Batch> = None;
        let mut labels = Vec::with_capacity(indices.len() * steps * TARGET_CHANNELS);
        let mut floor = Vec::with_capacity(labels.capacity());
        let mut maps = Vec::with_capacity(indices.len());
        for &i in indices {
            let s = &self.samples[i];
            let frames = &self.episodes[s.episode].frames[..=s.current];
            let one = builders[s.map].build(frames, &[&s.vehicle])?;
            maps.push(s.map);
            match &mut inputs {
                Some(b) => b.extend(one),
                None => inputs = Some(one),
            }
            let (now, future) = self.window(s);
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
