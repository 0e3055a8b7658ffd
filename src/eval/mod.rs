//! `maip eval`: every method on the held-out test split, scored as in the paper's Table I and
//! with the field's displacement metrics, overall and per situation.

pub mod chart;
pub mod family;
pub mod metrics;
pub mod multimodal;
pub mod report;

use std::collections::BTreeMap;

use burn::tensor::Device;
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

use crate::baselines::{Future, constant_velocity, ctra, idm};
use crate::dataset::situations::{Classifier, Situation};
use crate::features::FeatureError;
use crate::infer::trajectory::integrate;
use crate::infer::{Convolver, Draws, FromRng, Sampler};
use crate::map::Layout;
use crate::model::{Artifact, ModelKind};
use crate::scene::{Episode, Frame, Vehicle};
use metrics::{Accumulator, Sampled, Scores, Truth};

/// A predictor under evaluation.
pub enum Method {
    ConstantVelocity,
    /// Constant turn rate and acceleration.
    Ctra,
    /// CTRA fitted over the history, its turn rate and acceleration fading
    /// ([`crate::baselines::ctra_fitted`]).
    CtraFitted,
    Idm(idm::IdmParams),
    /// A trained model sampled K times per vehicle.
    Model(Box<Artifact>),
    /// Deterministic models whose members stand for the samples (the paper's CNN-LSTM).
    Ensemble(Vec<Artifact>),
}

impl Method {
    /// The row label: the paper's name, and for a trained model the preset it was trained
    /// with (so a table can hold the same network at two budgets).
    pub fn name(&self) -> String {
        fn trained(a: &Artifact) -> String {
            let frame = match a.meta.model.frame() {
                crate::features::InputFrame::Egocentric => ", egocentric",
                crate::features::InputFrame::Allocentric => "",
            };
            match &a.meta.training {
                Some(t) => format!("{} ({}{frame})", a.meta.model.kind.label(), t.preset),
                None if frame.is_empty() => a.meta.model.kind.label().to_owned(),
                None => format!("{} (egocentric)", a.meta.model.kind.label()),
            }
        }
        match self {
            Self::ConstantVelocity => "constant velocity".into(),
            Self::Ctra => "CTRA".into(),
            Self::CtraFitted => "CTRA (fitted, fading)".into(),
            Self::Idm(_) => "IDM".into(),
            Self::Model(a) => trained(a),
            Self::Ensemble(m) => format!(
                "{}, ensemble of {}",
                m.first().map_or_else(|| "?".into(), trained),
                m.len()
            ),
        }
    }

    /// The network, for the learned methods.
    pub fn kind(&self) -> Option<ModelKind> {
        match self {
            Self::ConstantVelocity | Self::Ctra | Self::CtraFitted | Self::Idm(_) => None,
            Self::Model(a) => Some(a.meta.model.kind),
            Self::Ensemble(m) => m.first().map(|a| a.meta.model.kind),
        }
    }

    fn samples(&self, k: usize) -> usize {
        match self {
            Self::ConstantVelocity | Self::Ctra | Self::CtraFitted | Self::Idm(_) => 1,
            Self::Model(a) if a.model.latent() == 0 => 1,
            Self::Model(_) => k,
            Self::Ensemble(m) => m.len(),
        }
    }
}

/// The situation groups results are broken down by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Group {
    All,
    UnprotectedLeftTurn,
    RightTurnMerge,
    PedestrianYield,
    FollowingOrRed,
    FreeFlow,
    /// Below 0.5 m/s now.
    Stopped,
    /// Below 2 m/s now and at least 2 m/s faster at the horizon.
    Starting,
    /// Turning more than 10° to the left over the horizon (recorded yaw), or to the right.
    TurningLeft,
    TurningRight,
    /// Moving, and turning by at most 10° over the horizon.
    Straight,
    /// On a path through the junction now (map-matched).
    InJunction,
}

impl Group {
    pub const ALL: [Group; 12] = [
        Group::All,
        Group::UnprotectedLeftTurn,
        Group::RightTurnMerge,
        Group::PedestrianYield,
        Group::FollowingOrRed,
        Group::FreeFlow,
        Group::Stopped,
        Group::Starting,
        Group::TurningLeft,
        Group::TurningRight,
        Group::Straight,
        Group::InJunction,
    ];

    pub fn label(self) -> &'static str {
        match self {
            Group::All => "all windows",
            Group::UnprotectedLeftTurn => "unprotected left turn",
            Group::RightTurnMerge => "right-turn merge",
            Group::PedestrianYield => "yielding to a pedestrian",
            Group::FollowingOrRed => "queued / stopped at red",
            Group::FreeFlow => "free flow (none of the above)",
            Group::Stopped => "stopped",
            Group::Starting => "starting",
            Group::TurningLeft => "turning left",
            Group::TurningRight => "turning right",
            Group::Straight => "straight",
            Group::InJunction => "in the junction",
        }
    }

    /// Motion groups of a window: from the vehicle now, its recorded future and where the map
    /// puts it (not from the situation rules).
    pub fn of_motion(layout: &Layout, now: &Vehicle, truth: &Truth) -> Vec<Group> {
        let mut g = Vec::new();
        let end_speed = truth.speed.last().copied().unwrap_or(now.speed);
        let turn = crate::scene::wrap_angle(truth.yaw.last().copied().unwrap_or(now.yaw) - now.yaw)
            .to_degrees();
        if now.speed < 0.5 {
            g.push(Group::Stopped);
        }
        if now.speed < 2.0 && end_speed >= now.speed + 2.0 {
            g.push(Group::Starting);
        }
        if turn > multimodal::TURN_DEG {
            g.push(Group::TurningLeft);
        } else if turn < -multimodal::TURN_DEG {
            g.push(Group::TurningRight);
        } else if now.speed >= 0.5 {
            g.push(Group::Straight);
        }
        let junction = layout.locate(now.x, now.y, now.yaw).is_some_and(|p| {
            matches!(
                layout.lane_at(&p).role,
                crate::map::layout::Role::Internal { .. }
            )
        });
        if junction {
            g.push(Group::InJunction);
        }
        g
    }

    /// Groups of a window, from the data set's situation rules at its current frame.
    pub fn of(situations: &[Situation]) -> Vec<Group> {
        let mut g = vec![Group::All];
        for s in situations {
            g.push(match s {
                Situation::UnprotectedLeftTurn => Group::UnprotectedLeftTurn,
                Situation::RightTurnMerge => Group::RightTurnMerge,
                Situation::PedestrianYield => Group::PedestrianYield,
                Situation::StopAtRed | Situation::Queue => Group::FollowingOrRed,
            });
        }
        if situations.is_empty() {
            g.push(Group::FreeFlow);
        }
        g.dedup();
        g
    }
}

/// Settings of an evaluation run.
#[derive(Debug, Clone)]
pub struct EvalSettings {
    /// K: samples per vehicle for the generative models.
    pub samples: usize,
    /// T_p in frames.
    pub horizon: usize,
    /// Evaluate every n-th frame of the test episodes.
    pub frame_stride: usize,
    pub seed: u64,
    /// How each vehicle's K latent draws are made (the service's default: quasi-random).
    pub draws: Draws,
    /// Perturb every method's input history as a tracker reports it (the recorded future,
    /// which it is scored against, stays clean); `None`: the recorded history.
    pub noise: Option<crate::dataset::tracker::TrackerNoise>,
}

/// Frames of history perturbed before each evaluated frame under [`EvalSettings::noise`]:
/// more than any model or baseline reads.
const NOISY_HISTORY: usize = 30;

/// Gives every method of `results` (in `methods`' order, as the evaluations return them) a
/// row label of its own: where two share one ("MAIP (full)" for two checkpoints of one
/// training), each gets the name of the directory it was loaded from after it. `sources`:
/// per method, that directory (`None` for the baselines).
pub fn distinguish(results: &mut [MethodScores], sources: &[Option<&std::path::Path>]) {
    let names: Vec<String> = results.iter().map(|r| r.method.clone()).collect();
    for (i, r) in results.iter_mut().enumerate() {
        let shared = names.iter().filter(|n| **n == names[i]).count() > 1;
        let dir = sources.get(i).copied().flatten().and_then(|p| {
            p.file_name()
                .or_else(|| p.parent().and_then(|q| q.file_name()))
                .map(|n| n.to_string_lossy().into_owned())
        });
        if let (true, Some(dir)) = (shared, dir) {
            r.method = format!("{} · {dir}", names[i]);
        }
    }
}

/// One method's scores per group.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MethodScores {
    pub method: String,
    /// The network of a learned method; `None` for constant velocity and IDM.
    pub kind: Option<ModelKind>,
    pub groups: BTreeMap<Group, Scores>,
    /// Straight-or-turn lanes: do the samples cover both movements?
    pub multimodality: multimodal::Coverage,
}

/// The windows evaluated at one frame: the vehicles present, unflagged, in every one of the
/// next T_p frames.
fn targets(frames: &[Frame], t: usize, horizon: usize) -> Vec<&Vehicle> {
    frames[t]
        .vehicles
        .iter()
        .filter(|v| !v.flagged)
        .filter(|v| {
            (1..=horizon).all(|k| {
                frames
                    .get(t + k)
                    .and_then(|f| f.vehicle(&v.id))
                    .is_some_and(|w| !w.flagged)
            })
        })
        .collect()
}

fn truth(frames: &[Frame], t: usize, id: &str, horizon: usize) -> Truth {
    let fut: Vec<&Vehicle> = (1..=horizon)
        .map(|k| frames[t + k].vehicle(id).expect("checked by targets"))
        .collect();
    Truth {
        speed: fut.iter().map(|v| v.speed).collect(),
        yaw: fut.iter().map(|v| v.yaw).collect(),
        xy: fut.iter().map(|v| (v.x, v.y)).collect(),
    }
}

fn sampled(v: &Vehicle, speed: &[f32], yaw: &[f32]) -> Sampled {
    Sampled {
        speed: speed.iter().map(|&s| s as f64).collect(),
        yaw: yaw.iter().map(|&y| y as f64).collect(),
        xy: integrate(v.x, v.y, speed, yaw),
    }
}

fn from_future(v: &Vehicle, f: &Future) -> Sampled {
    sampled(v, &f.speed, &f.yaw)
}

/// What every prediction of a run shares.
struct Ctx<'a> {
    layout: &'a Layout,
    settings: &'a EvalSettings,
    device: &'a Device,
}

/// The samples of every target at frame t, per target.
fn predict(
    method: &Method,
    ctx: &Ctx<'_>,
    frames: &[Frame],
    t: usize,
    ids: &[&Vehicle],
    rng: &mut StdRng,
) -> Result<Vec<Vec<Sampled>>, FeatureError> {
    let (layout, s, device) = (ctx.layout, ctx.settings, ctx.device);
    let names: Vec<&str> = ids.iter().map(|v| v.id.as_str()).collect();
    let model =
        |a: &Artifact, k: usize, rng: &mut StdRng| -> Result<Vec<Vec<Sampled>>, FeatureError> {
            let fb = a.feature_builder(layout)?;
            let batch = fb.build(&frames[..=t], &names)?;
            let st = a.model.static_features(fb.x1_tensor(device));
            let mut noise = FromRng::with(rng, s.draws);
            let p =
                Sampler::new(a, Convolver::host(a)).sample_with(&st, batch, k, &mut noise, device);
            Ok(ids
                .iter()
                .enumerate()
                .map(|(b, v)| {
                    (0..p.samples)
                        .map(|j| sampled(v, &p.speed(b, j)[..s.horizon], &p.yaw(b, j)[..s.horizon]))
                        .collect()
                })
                .collect())
        };
    Ok(match method {
        Method::ConstantVelocity => ids
            .iter()
            .map(|v| vec![from_future(v, &constant_velocity(v, s.horizon))])
            .collect(),
        Method::Ctra => ids
            .iter()
            .map(|v| {
                let prev = t.checked_sub(1).and_then(|p| frames[p].vehicle(&v.id));
                vec![from_future(v, &ctra(v, prev, s.horizon))]
            })
            .collect(),
        Method::CtraFitted => ids
            .iter()
            .map(|v| {
                // The vehicle's states back from now while it was seen without a gap.
                let mut hist: Vec<(f64, &Vehicle)> = (0..crate::baselines::FIT_FRAMES)
                    .map_while(|k| {
                        let f = &frames[t.checked_sub(k)?];
                        Some((f.time - frames[t].time, f.vehicle(&v.id)?))
                    })
                    .collect();
                hist.reverse();
                vec![from_future(
                    v,
                    &crate::baselines::ctra_fitted(&hist, s.horizon),
                )]
            })
            .collect(),
        Method::Idm(p) => ids
            .iter()
            .map(|v| {
                vec![from_future(
                    v,
                    &idm::predict(p, layout, &frames[t], v, s.horizon),
                )]
            })
            .collect(),
        Method::Model(a) => model(a, method.samples(s.samples), rng)?,
        Method::Ensemble(members) => {
            let mut out: Vec<Vec<Sampled>> = vec![Vec::new(); ids.len()];
            for a in members {
                for (o, mut m) in out.iter_mut().zip(model(a, 1, rng)?) {
                    o.append(&mut m);
                }
            }
            out
        }
    })
}

/// Scores `method` on the test episodes.
pub fn evaluate(
    method: &Method,
    layout: &Layout,
    classifier: &Classifier,
    episodes: &[Episode],
    s: &EvalSettings,
    device: &Device,
) -> Result<MethodScores, FeatureError> {
    Ok(tally(method, layout, classifier, episodes, s, device)?.scores())
}

/// A method's accumulated errors, per group: tallies of several maps merge into the scores of
/// all their windows together (a map group's).
#[derive(Debug, Clone)]
pub struct Tally {
    pub method: String,
    pub kind: Option<ModelKind>,
    pub groups: BTreeMap<Group, Accumulator>,
    pub coverage: multimodal::Coverage,
}

impl Tally {
    pub fn merge(&mut self, o: &Tally) {
        for (g, a) in &mut self.groups {
            if let Some(b) = o.groups.get(g) {
                a.merge(b);
            }
        }
        self.coverage.merge(&o.coverage);
    }

    pub fn scores(&self) -> MethodScores {
        MethodScores {
            method: self.method.clone(),
            kind: self.kind,
            groups: self.groups.iter().map(|(g, a)| (*g, a.scores())).collect(),
            multimodality: self.coverage,
        }
    }
}

/// [`evaluate`]'s tallies, before scoring.
pub fn tally(
    method: &Method,
    layout: &Layout,
    classifier: &Classifier,
    episodes: &[Episode],
    s: &EvalSettings,
    device: &Device,
) -> Result<Tally, FeatureError> {
    let k = method.samples(s.samples);
    let mut acc: BTreeMap<Group, Accumulator> = Group::ALL
        .iter()
        .map(|g| (*g, Accumulator::new(k, s.horizon)))
        .collect();
    let mut coverage = multimodal::Coverage::default();
    let mut rng = StdRng::seed_from_u64(s.seed);
    let ctx = Ctx {
        layout,
        settings: s,
        device,
    };
    for (e, ep) in episodes.iter().enumerate() {
        let frames = &ep.frames;
        for t in (0..frames.len()).step_by(s.frame_stride.max(1)) {
            let ids = targets(frames, t, s.horizon);
            if ids.is_empty() {
                continue;
            }
            let preds = match &s.noise {
                None => predict(method, &ctx, frames, t, &ids, &mut rng)?,
                Some(noise) => {
                    // The same perturbation for every method: seeded by the window alone.
                    let mut nrng = StdRng::seed_from_u64(
                        s.seed ^ ((e as u64) << 32 | t as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15),
                    );
                    let from = t.saturating_sub(NOISY_HISTORY);
                    let window = noise.perturb(&frames[from..=t], &mut nrng);
                    let now = &window[t - from];
                    let seen: Vec<&Vehicle> = ids
                        .iter()
                        .map(|v| {
                            now.vehicle(&v.id)
                                .expect("the current frame keeps every vehicle")
                        })
                        .collect();
                    predict(method, &ctx, &window, t - from, &seen, &mut rng)?
                }
            };
            for (v, samples) in ids.iter().zip(&preds) {
                let tr = truth(frames, t, &v.id, s.horizon);
                let mut groups = Group::of(&classifier.classify(&frames[t], v));
                groups.extend(Group::of_motion(layout, v, &tr));
                for g in groups {
                    acc.get_mut(&g).expect("every group").add(&tr, samples);
                }
                let later = frames[t + s.horizon].vehicle(&v.id).expect("a target");
                if let Some((took, turn)) = multimodal::case(layout, v, later) {
                    coverage.add(took, turn, v.yaw, samples);
                }
            }
        }
    }
    Ok(Tally {
        method: method.name(),
        kind: method.kind(),
        groups: acc,
        coverage,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scores(method: &str) -> MethodScores {
        MethodScores {
            method: method.into(),
            kind: None,
            groups: BTreeMap::new(),
            multimodality: Default::default(),
        }
    }

    /// Two checkpoints of one training share a label: each gets its directory's name; labels
    /// that are already distinct stay as they are.
    #[test]
    fn methods_that_share_a_label_are_told_apart_by_their_directory() {
        let mut r = vec![
            scores("CTRA"),
            scores("MAIP (full)"),
            scores("MAIP (full)"),
            scores("CNN-LSTM (full)"),
        ];
        let (base, tuned, lstm) = (
            std::path::Path::new("out/maip-family-base"),
            std::path::Path::new("models/maip-family/"),
            std::path::Path::new("models/cnn-lstm-family"),
        );
        distinguish(&mut r, &[None, Some(base), Some(tuned), Some(lstm)]);
        let labels: Vec<&str> = r.iter().map(|s| s.method.as_str()).collect();
        assert_eq!(
            labels,
            [
                "CTRA",
                "MAIP (full) · maip-family-base",
                "MAIP (full) · maip-family",
                "CNN-LSTM (full)"
            ]
        );
    }
}
