//! Where the dynamic branches' (CNN2, CNN3) convolutions run, and the batch that choice
//! prepares.
//!
//! On the CPU the host path is the default: the rasters are ~99 % zeros, and convolving only
//! their non-zero cells ([`SparseBranches`]) is many times faster than burn's dense
//! convolution (equal within float rounding, tested). It also moves that per-vehicle work to
//! where the batch is built: the service's rasterising threads, in parallel, ahead of its one
//! model worker, so a forward pass over several requests runs only the part batching shares.

use std::sync::Arc;

use burn::tensor::{Device, Tensor};

use crate::features::raster::SparseRasters;
use crate::features::{Batch, STATE_FEATURES};
use crate::model::Artifact;
use crate::model::head::Encoded;
use crate::model::sparse::SparseBranches;

/// How CNN2's and CNN3's convolutions are computed: what a user picks (`maip serve
/// --convolutions`). [`Convolver::new`] turns it into the means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Convolutions {
    /// From the rasters' non-zero cells, on the host.
    Sparse,
    /// burn's dense convolution, on the backend's device.
    Dense,
}

/// Where CNN2's and CNN3's convolutions run: the one value every caller passes.
#[derive(Debug, Clone)]
pub enum Convolver {
    /// On the host from the rasters' non-zero cells, as each batch is prepared.
    Host(Arc<SparseBranches>),
    /// In the forward pass, burn's dense convolutions on the device.
    Device,
}

impl Convolver {
    /// `choice` for `artifact`'s network. A network whose convolutions the host path cannot
    /// run (none of the shipped ones) gets the device's.
    pub fn new(artifact: &Artifact, choice: Convolutions) -> Self {
        match choice {
            Convolutions::Dense => Self::Device,
            Convolutions::Sparse => Self::host(artifact),
        }
    }

    /// The host path where `artifact`'s network allows it.
    pub fn host(artifact: &Artifact) -> Self {
        match artifact.sparse_branches() {
            Some(b) => Self::Host(b),
            None => {
                tracing::warn!("the network's convolutions have no host path: dense on the device");
                Self::Device
            }
        }
    }

    pub fn on_host(&self) -> bool {
        matches!(self, Self::Host(_))
    }

    /// `batch` ready for the forward pass: on the host path the per-vehicle work runs here
    /// (CNN2, CNN3, their FC layers, X4's branch: [`SparseBranches::encode`]) and the rasters
    /// are dropped.
    pub fn prepare(&self, batch: Batch) -> Prepared {
        let Batch {
            ids,
            history,
            cells,
            x2,
            x3,
            x4,
            x1,
            headings,
            mirrored,
        } = batch;
        let vehicles = ids.len();
        let maps = match self {
            Self::Host(branches) => {
                MapInputs::Encoded(branches.encode(x1.as_ref(), &x2, &x3, &x4, vehicles))
            }
            Self::Device => MapInputs::Rasters {
                vehicles,
                cells,
                x1,
                x2,
                x3,
            },
        };
        Prepared {
            vehicles,
            history,
            x4,
            headings,
            mirrored,
            runs: vec![maps],
        }
    }
}

/// A batch ready for the forward pass ([`Convolver::prepare`]); batches of one model
/// concatenate ([`Prepared::extend`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Prepared {
    vehicles: usize,
    /// T_h
    history: usize,
    /// X4, normalised: `[B, T_h, F]`, row-major.
    x4: Vec<f32>,
    /// Each vehicle's current yaw, rad.
    headings: Vec<f32>,
    /// Per vehicle, whether it was read mirrored ([`Batch::mirrored`]).
    mirrored: Vec<bool>,
    /// What the map branches take, in runs of consecutive vehicles prepared alike. A batch
    /// joined from parts prepared by different convolvers is two runs, each computed its own
    /// way: there is no mix to refuse. One convolver (the service's case) gives one run.
    runs: Vec<MapInputs>,
}

#[derive(Debug, Clone, PartialEq)]
enum MapInputs {
    /// X̂2 and X3, `[b, T_h, H, W]` each as non-zero cells, for the device's convolutions
    /// (and each vehicle's X1 window `[b, 1, H, W]`, for egocentric input).
    Rasters {
        vehicles: usize,
        cells: usize,
        x1: Option<SparseRasters>,
        x2: SparseRasters,
        x3: SparseRasters,
    },
    /// The map branches (and X4's) computed on the host.
    Encoded(Encoded),
}

impl MapInputs {
    /// Appends `other` if it was prepared the same way; gives it back otherwise.
    fn absorb(&mut self, other: MapInputs) -> Option<MapInputs> {
        match (self, other) {
            (
                MapInputs::Rasters {
                    vehicles,
                    cells,
                    x1,
                    x2,
                    x3,
                },
                MapInputs::Rasters {
                    vehicles: v,
                    cells: c,
                    x1: one,
                    x2: a,
                    x3: b,
                },
            ) if *cells == c && x1.is_some() == one.is_some() => {
                if let (Some(x1), Some(one)) = (x1.as_mut(), &one) {
                    x1.extend(one);
                }
                *vehicles += v;
                x2.extend(&a);
                x3.extend(&b);
                None
            }
            (MapInputs::Encoded(a), MapInputs::Encoded(b)) => a.absorb(b).map(MapInputs::Encoded),
            (_, other) => Some(other),
        }
    }
}

impl Prepared {
    /// Vehicles.
    pub fn len(&self) -> usize {
        self.vehicles
    }

    pub fn is_empty(&self) -> bool {
        self.vehicles == 0
    }

    /// T_h.
    pub fn history(&self) -> usize {
        self.history
    }

    /// X4, normalised: `[B, T_h, F]`, row-major.
    pub fn x4(&self) -> &[f32] {
        &self.x4
    }

    /// Appends `other`'s vehicles after these (the same model's T_h).
    pub fn extend(&mut self, other: Prepared) {
        if other.is_empty() {
            return;
        }
        if self.is_empty() {
            *self = other;
            return;
        }
        assert_eq!(self.history, other.history, "batches of one model's T_h");
        self.vehicles += other.vehicles;
        self.x4.extend(other.x4);
        self.headings.extend(other.headings);
        self.mirrored.extend(other.mirrored);
        for run in other.runs {
            let left = match self.runs.last_mut() {
                Some(last) => last.absorb(run),
                None => Some(run),
            };
            self.runs.extend(left);
        }
    }

    /// Each vehicle's current yaw, rad.
    pub fn headings(&self) -> &[f32] {
        &self.headings
    }

    /// Per vehicle, whether it was read mirrored (a left-hand map's).
    pub fn mirrored(&self) -> &[bool] {
        &self.mirrored
    }

    /// The batch's branches where the host computed all of them with one head (one run):
    /// [`Encoded::decode`] may then finish the forward pass there too.
    pub fn encoded(&self) -> Option<&Encoded> {
        match self.runs.as_slice() {
            [MapInputs::Encoded(e)] => Some(e),
            _ => None,
        }
    }

    /// X4 on `device`: `[B, T_h, F]`.
    pub fn x4_tensor(&self, device: &Device) -> Tensor<3> {
        Tensor::from_data(
            burn::tensor::TensorData::new(
                self.x4.clone(),
                [self.vehicles, self.history, STATE_FEATURES],
            ),
            device,
        )
    }

    /// The map branches' part of eq. 4's sum for every vehicle, `[B, branch_units]`, the
    /// static branch `st` cached: the one seam where the convolution path shows in the
    /// forward pass.
    pub fn map_features(
        self,
        model: &crate::model::Maip,
        st: &crate::model::StaticFeatures,
        device: &Device,
    ) -> Tensor<2> {
        let history = self.history;
        let mut parts: Vec<Tensor<2>> = self
            .runs
            .into_iter()
            .map(|run| match run {
                MapInputs::Rasters {
                    vehicles,
                    cells,
                    x1,
                    x2,
                    x3,
                } => {
                    let shape = [vehicles, history, cells, cells];
                    // Egocentric input: CNN1 over each vehicle's window instead of the map's.
                    let own = x1.map(|x1| {
                        model.static_features(x1.to_tensor([vehicles, 1, cells, cells], device))
                    });
                    let x2 = x2.to_tensor(shape, device);
                    model.map_features(own.as_ref().unwrap_or(st), x2, x3.to_tensor(shape, device))
                }
                MapInputs::Encoded(e) => model.map_features_encoded(st, &e, device),
            })
            .collect();
        match parts.len() {
            1 => parts.pop().expect("one run"),
            _ => Tensor::cat(parts, 0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::FeatureBuilder;
    use crate::infer::{FromRng, Sampler};
    use crate::scene::{Frame, SignalColour, Vehicle};
    use rand::SeedableRng;

    /// Three southbound cars on N2C's lanes, 1 m a frame.
    fn frames() -> Vec<Frame> {
        (0..10)
            .map(|t| Frame {
                step: t,
                time: f64::from(t) * 0.2,
                vehicles: [-8.0, -4.8, -1.6]
                    .iter()
                    .enumerate()
                    .map(|(i, &x)| Vehicle {
                        x,
                        y: 45.0 - f64::from(t) - 6.0 * i as f64,
                        yaw: -std::f64::consts::FRAC_PI_2,
                        speed: 5.0,
                        ..crate::dataset::windows::tests::vehicle(&format!("v{i}"))
                    })
                    .collect(),
                pedestrians: vec![],
                signals: [
                    ("ns".to_owned(), SignalColour::Green),
                    ("ew".to_owned(), SignalColour::Red),
                ]
                .into(),
            })
            .collect()
    }

    /// Every speed and yaw of `a` and `b` within the host path's float rounding.
    fn same_futures(a: &crate::infer::Prediction, b: &crate::infer::Prediction) {
        for (p, q) in a
            .speed
            .iter()
            .chain(&a.yaw)
            .zip(b.speed.iter().chain(&b.yaw))
        {
            assert!((p - q).abs() < 1e-4, "{p} vs {q}");
        }
    }

    /// Parts prepared by different convolvers join into one batch of two runs, and its
    /// futures are those of the batch prepared one way (within the host path's float
    /// rounding): the mix that once panicked is simply computed.
    #[test]
    fn a_batch_prepared_two_ways_gives_the_futures_of_one_way() {
        #[allow(deprecated)]
        let device = Device::ndarray();
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let art = Artifact::load(&root.join("models/maip-family"), &device).unwrap();
        let layout = crate::map::layout::tests::shipped(art.meta.model.resolution_m);
        let fb = art.feature_builder(&layout).unwrap();
        let frames = frames();
        let host = Convolver::host(&art);
        assert!(host.on_host());
        let st = art.model.static_features(fb.x1_tensor(&device));
        let sample = |p: Prepared| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(3);
            Sampler::new(&art, Convolver::Device).sample_prepared(
                &st,
                p,
                4,
                &mut FromRng::new(&mut rng),
                &device,
            )
        };
        let all = host.prepare(fb.build(&frames, &["v0", "v1", "v2"]).unwrap());
        let mut mixed = host.prepare(fb.build(&frames, &["v0"]).unwrap());
        mixed.extend(Convolver::Device.prepare(fb.build(&frames, &["v1"]).unwrap()));
        mixed.extend(host.prepare(fb.build(&frames, &["v2"]).unwrap()));
        assert_eq!(mixed.len(), 3);
        assert_eq!(mixed.runs.len(), 3, "host, device, host");
        assert_eq!(mixed.x4(), all.x4());
        let (a, b) = (sample(all), sample(mixed));
        same_futures(&a, &b);
        // Parts prepared alike join into one run.
        let mut alike = host.prepare(fb.build(&frames, &["v0"]).unwrap());
        alike.extend(host.prepare(fb.build(&frames, &["v1", "v2"]).unwrap()));
        assert_eq!(alike.runs.len(), 1);
    }

    /// Egocentric input: CNN1 runs per vehicle on its X1 window, on the host as on the
    /// device, and the futures agree; the cached per-map row is not what they depend on.
    #[test]
    fn egocentric_windows_give_the_same_futures_on_the_host_and_the_device() {
        use crate::features::{InputFrame, Normalizer, TargetScale};
        use crate::model::ModelConfig;
        #[allow(deprecated)]
        let device = Device::ndarray();
        let frame = InputFrame::Egocentric;
        let config = ModelConfig::new().with_input_frame(Some(frame));
        let model = config.init_seeded(&device, 9);
        let layout = crate::map::layout::tests::shipped(1.0);
        let norm = Normalizer::identity();
        let fb = FeatureBuilder::new(&layout, 10, norm.clone())
            .unwrap()
            .with_frame(frame);
        let batch = fb.build(&frames(), &["v0", "v1", "v2"]).unwrap();
        assert_eq!(
            batch.x1.as_ref().map(|x| x.planes()),
            Some(3),
            "a window each"
        );
        let host = Convolver::Host(Arc::new(model.sparse_branches(100, true).unwrap()));
        let map_row = model.static_features(fb.x1_tensor(&device));
        let zero = crate::model::StaticFeatures(map_row.0.zeros_like());
        let sample = |convolver: &Convolver, st: &crate::model::StaticFeatures| {
            let sampler = Sampler {
                model: &model,
                normalizer: &norm,
                scales: &[TargetScale::IDENTITY],
                horizon: config.horizon,
                convolver: convolver.clone(),
                model_frame: frame,
                max_curvature: None,
            };
            let mut rng = rand::rngs::StdRng::seed_from_u64(3);
            sampler.sample_with(st, batch.clone(), 4, &mut FromRng::new(&mut rng), &device)
        };
        let (a, b) = (sample(&host, &map_row), sample(&Convolver::Device, &zero));
        same_futures(&a, &b);
        // Futures decode from each car's own heading (south), not from X4's relative yaw 0.
        let south = -std::f32::consts::FRAC_PI_2;
        let off = a.yaw.iter().map(|y| (y - south).abs()).fold(0f32, f32::max);
        let unturned = a.yaw.iter().map(|y| y.abs()).fold(f32::INFINITY, f32::min);
        assert!(off < unturned, "yaws {:?}", &a.yaw[..4]);
    }
}
