//! Evaluation over a family of maps (`maip eval --data <family data set>`): every map's test
//! seeds scored as one map's are, and the tallies merged per map group — the training maps
//! (new traffic on geometry the model was trained on) and the held-out test maps (geometry it
//! never saw) — with issue 18's bars checked on them. Every map and its episodes may be turned
//! about its junction first (`--rotate-deg`), to measure what the allocentric input owes to the
//! maps' orientation.

use std::path::Path;

use burn::tensor::Device;
use serde::{Deserialize, Serialize};

use super::report::Check;
use super::{EvalSettings, Group, Method, MethodScores, Tally, tally};
use crate::dataset::situations::Classifier;
use crate::dataset::{FamilyManifest, MapGroup};
use crate::map::{Motion, Net};
use crate::model::ModelKind;
use crate::scenario::{Scenario, Split};
use crate::scene::DT;

#[derive(Debug, thiserror::Error)]
pub enum FamilyEvalError {
    #[error("map {map}: {detail}")]
    Map { map: String, detail: String },
}

/// One map's scores, every method.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MapScores {
    pub map: String,
    pub group: MapGroup,
    pub results: Vec<MethodScores>,
}

/// Per map, and per map group (their windows together).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FamilyScores {
    pub maps: Vec<MapScores>,
    pub groups: Vec<(MapGroup, Vec<MethodScores>)>,
}

/// What [`evaluate_family`] scores: the `split` seeds of every map of a family data set that
/// has them, each map and its episodes turned about its junction first where `rotate` is set.
#[derive(Debug, Clone, Copy)]
pub struct FamilySplit<'a> {
    /// The data set's root directory and its `family.json`.
    pub root: &'a Path,
    pub family: &'a FamilyManifest,
    pub split: Split,
    /// An angle in radians, counter-clockwise.
    pub rotate: Option<f64>,
    /// Only the maps of these groups; empty: every group.
    pub groups: &'a [MapGroup],
}

/// Scores `methods` on `data`: the test seeds of the training maps and the test maps (the
/// report), or the validation maps' validation seeds (for choosing between models without
/// looking at any test seed). `resolution` gives each method's grid.
pub fn evaluate_family(
    methods: &[Method],
    data: &FamilySplit<'_>,
    s: &EvalSettings,
    resolution: impl Fn(&Method) -> f64,
    device: &Device,
) -> Result<FamilyScores, FamilyEvalError> {
    let FamilySplit {
        root,
        family,
        split,
        rotate,
        groups: only,
    } = *data;
    let mut maps = Vec::new();
    let mut merged: Vec<(MapGroup, Vec<Tally>)> = Vec::new();
    let chosen =
        |m: &&crate::dataset::family::FamilyMap| only.is_empty() || only.contains(&m.group);
    for m in family
        .maps
        .iter()
        .filter(|m| m.splits.contains(&split))
        .filter(chosen)
    {
        let err = |detail: String| FamilyEvalError::Map {
            map: m.id.clone(),
            detail,
        };
        let scenario = Scenario::load(Path::new(&m.scenario)).map_err(|e| err(e.to_string()))?;
        let mut episodes = family
            .load(root, m, split)
            .map_err(|e| err(e.to_string()))?;
        let motion = match rotate {
            None => None,
            Some(angle) => {
                let net = Net::from_file(&scenario.net).map_err(|e| err(e.to_string()))?;
                let m = Motion::about_junction(&net, &scenario.junction, angle)
                    .ok_or_else(|| err(format!("the net has no junction {}", scenario.junction)))?;
                for e in &mut episodes {
                    m.frames(&mut e.frames);
                }
                Some(m)
            }
        };
        let load =
            |res| crate::map::load_moved(&scenario, res, motion).map_err(|e| err(e.to_string()));
        let (net, groups, _) = load(crate::map::DEFAULT_RESOLUTION)?;
        let classifier = Classifier::new(&net, &scenario.junction, groups);
        let mut tallies = Vec::new();
        for method in methods {
            let (_, _, layout) = load(resolution(method))?;
            let t = tally(method, &layout, &classifier, &episodes, s, device)
                .map_err(|e| err(e.to_string()))?;
            tracing::info!(map = %m.id, method = %t.method, "evaluated");
            tallies.push(t);
        }
        maps.push(MapScores {
            map: m.id.clone(),
            group: m.group,
            results: tallies.iter().map(Tally::scores).collect(),
        });
        match merged.iter_mut().find(|(g, _)| *g == m.group) {
            Some((_, all)) => {
                for (a, b) in all.iter_mut().zip(&tallies) {
                    a.merge(b);
                }
            }
            None => merged.push((m.group, tallies)),
        }
    }
    merged.sort_by_key(|(g, _)| *g);
    let groups = merged
        .into_iter()
        .map(|(g, t)| (g, t.iter().map(Tally::scores).collect()))
        .collect();
    Ok(FamilyScores { maps, groups })
}

/// The motion groups the situation bar is checked in.
pub const MOTION_GROUPS: [Group; 6] = [
    Group::Stopped,
    Group::Starting,
    Group::TurningLeft,
    Group::TurningRight,
    Group::Straight,
    Group::InJunction,
];

fn find(results: &[MethodScores], pick: impl Fn(&MethodScores) -> bool) -> Option<&MethodScores> {
    results.iter().find(|r| pick(r))
}

fn step(seconds: f64) -> usize {
    (seconds / DT).round() as usize
}

/// The bars on the held-out maps alone (none without them, or below 3 s).
fn held_out_bars(scores: &FamilyScores) -> Vec<Check> {
    let mut checks = Vec::new();
    let group = |g: MapGroup| scores.groups.iter().find(|(x, _)| *x == g).map(|(_, r)| r);
    let maip = |r: &MethodScores| r.kind == Some(ModelKind::Maip);
    let ctra = |r: &MethodScores| r.kind.is_none() && r.method == "CTRA";
    let Some(held) = group(MapGroup::Test) else {
        return checks;
    };
    let (Some(m), Some(c)) = (find(held, maip), find(held, ctra)) else {
        return checks;
    };
    let (Some(ms), Some(cs)) = (m.groups.get(&Group::All), c.groups.get(&Group::All)) else {
        return checks;
    };
    let (s1, s3) = (step(1.0), step(3.0));
    if ms.speed_rmse.len() < s3 {
        return checks;
    }
    checks.push(Check {
        claim: "held-out maps, 3 s: MAIP minFDE₂₀ ≤ ½ CTRA's FDE".into(),
        holds: ms.min_fde <= 0.5 * cs.min_fde,
        detail: format!(
            "{:.3} m against ½ · {:.3} = {:.3} m",
            ms.min_fde,
            cs.min_fde,
            0.5 * cs.min_fde
        ),
    });
    let (mv, cv) = (ms.mean_speed_rmse[s3 - 1], cs.speed_rmse[s3 - 1].mean);
    checks.push(Check {
        claim: "held-out maps, 3 s: MAIP K-sample-mean speed RMSE < CTRA's".into(),
        holds: mv < cv,
        detail: format!("{mv:.3} against {cv:.3} m/s"),
    });
    let (my, cy) = (ms.yaw_rmse_deg[s1 - 1].mean, cs.yaw_rmse_deg[s1 - 1].mean);
    checks.push(Check {
        claim: "held-out maps, 1 s: MAIP per-sample yaw RMSE < CTRA's".into(),
        holds: my < cy,
        detail: format!("{my:.2}° against {cy:.2}°"),
    });
    checks
}

/// Issue 18's bars on the group scores: on the held-out maps MAIP's minFDE₂₀ at 3 s at most
/// half CTRA's FDE, its K-sample-mean speed RMSE at 3 s below CTRA's, its per-sample yaw RMSE
/// at 1 s below CTRA's; in every motion group of both map groups the K-sample mean at or
/// below CTRA (within 2 %) in speed and yaw at every horizon; the held-out maps' minADE₂₀ at
/// 3 s within 25 % of the training maps'. Needs a horizon of 15 frames.
pub fn bars(scores: &FamilyScores) -> Vec<Check> {
    let mut checks = held_out_bars(scores);
    let maip = |r: &MethodScores| r.kind == Some(ModelKind::Maip);
    let ctra = |r: &MethodScores| r.kind.is_none() && r.method == "CTRA";
    let group = |g: MapGroup| scores.groups.iter().find(|(x, _)| *x == g).map(|(_, r)| r);
    let (known, held) = (group(MapGroup::Train), group(MapGroup::Test));
    for (g, results) in &scores.groups {
        let (Some(m), Some(c)) = (find(results, maip), find(results, ctra)) else {
            continue;
        };
        let mut worse = Vec::new();
        for mg in MOTION_GROUPS {
            let (Some(ms), Some(cs)) = (m.groups.get(&mg), c.groups.get(&mg)) else {
                continue;
            };
            if ms.windows == 0 {
                continue;
            }
            for i in 0..ms.mean_speed_rmse.len().min(cs.speed_rmse.len()) {
                let t = (i + 1) as f64 * DT;
                let (v, cv) = (ms.mean_speed_rmse[i], cs.speed_rmse[i].mean);
                let (y, cy) = (ms.mean_yaw_rmse_deg[i], cs.yaw_rmse_deg[i].mean);
                if v > 1.02 * cv {
                    worse.push(format!("{} v at {t:.1} s {v:.3} > {cv:.3}", mg.label()));
                }
                if y > 1.02 * cy {
                    worse.push(format!("{} θ at {t:.1} s {y:.2}° > {cy:.2}°", mg.label()));
                }
            }
        }
        let n = worse.len();
        worse.truncate(20);
        checks.push(Check {
            claim: format!(
                "{} maps: K-sample mean ≤ 1.02 × CTRA in speed and yaw, every motion group and horizon",
                g.name()
            ),
            holds: n == 0,
            detail: match n {
                0 => "no exception".into(),
                _ => format!("{n} exceptions, e.g. {}", worse.join("; ")),
            },
        });
    }
    if let (Some(k), Some(h)) = (
        known.and_then(|r| find(r, maip)),
        held.and_then(|r| find(r, maip)),
    ) && let (Some(ks), Some(hs)) = (k.groups.get(&Group::All), h.groups.get(&Group::All))
    {
        let gap = hs.min_ade / ks.min_ade - 1.0;
        let mut detail = format!(
            "{:.3} m held out against {:.3} m on the training maps' test seeds ({:+.0} %)",
            hs.min_ade,
            ks.min_ade,
            100.0 * gap
        );
        // How much harder the held-out maps' traffic is for a method that learns no map: CTRA's
        // own gap (its one sample's ADE), and MAIP's gap relative to it.
        let ctra_ade = |g: Option<&Vec<MethodScores>>| {
            g.and_then(|r| find(r, ctra))
                .and_then(|c| c.groups.get(&Group::All))
                .map(|s| s.min_ade)
        };
        if let (Some(kc), Some(hc)) = (ctra_ade(known), ctra_ade(held)) {
            detail += &format!(
                "; CTRA's ADE {:.3} against {:.3} m ({:+.0} %), so relative to CTRA {:+.0} %",
                hc,
                kc,
                100.0 * (hc / kc - 1.0),
                100.0 * ((hs.min_ade / hc) / (ks.min_ade / kc) - 1.0)
            );
        }
        checks.push(Check {
            claim: "held-out minADE₂₀ at 3 s within 25 % of the training maps'".into(),
            holds: gap <= 0.25,
            detail,
        });
    }
    checks
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::metrics::{MeanStd, Scores};
    use crate::eval::multimodal::Coverage;

    /// A method with the same errors at each of 15 steps: per-sample yaw `yaw` (°) and speed
    /// `v` (m/s), its K-sample mean's `mean_v`, and minADE / minFDE.
    fn method(
        name: &str,
        kind: Option<ModelKind>,
        yaw: f64,
        v: f64,
        mean_v: f64,
        ade: f64,
        fde: f64,
    ) -> MethodScores {
        let s = Scores {
            windows: 100,
            samples: if kind.is_some() { 20 } else { 1 },
            yaw_rmse_deg: vec![
                MeanStd {
                    mean: yaw,
                    std: None
                };
                15
            ],
            speed_rmse: vec![MeanStd { mean: v, std: None }; 15],
            min_ade: ade,
            min_fde: fde,
            miss_rate: 0.0,
            mean_ade: ade,
            mean_fde: fde,
            mean_yaw_rmse_deg: vec![yaw; 15],
            mean_speed_rmse: vec![mean_v; 15],
            spread_yaw_deg: vec![0.0; 15],
            spread_speed: vec![0.0; 15],
            kde_nll: None,
            min_fde_at: vec![fde; 15],
            mean_fde_at: vec![fde; 15],
            ..Scores::default()
        };
        let groups = [Group::All]
            .into_iter()
            .chain(MOTION_GROUPS)
            .map(|g| (g, s.clone()))
            .collect();
        MethodScores {
            method: name.into(),
            kind,
            groups,
            multimodality: Coverage::default(),
        }
    }

    fn family(held_fde: f64, held_mean_v: f64, held_ade: f64) -> FamilyScores {
        let ctra = method("CTRA", None, 6.0, 2.0, 2.0, 1.0, 2.0);
        let known = method("MAIP", Some(ModelKind::Maip), 5.0, 2.0, 1.5, 0.4, 0.8);
        let held = method(
            "MAIP",
            Some(ModelKind::Maip),
            5.0,
            2.0,
            held_mean_v,
            held_ade,
            held_fde,
        );
        FamilyScores {
            maps: Vec::new(),
            groups: vec![
                (MapGroup::Train, vec![ctra.clone(), known]),
                (MapGroup::Test, vec![ctra, held]),
            ],
        }
    }

    #[test]
    fn the_bars_hold_only_where_the_figures_reach_them() {
        let ok = bars(&family(0.9, 1.5, 0.45));
        assert_eq!(ok.len(), 6);
        assert!(ok.iter().all(|c| c.holds), "{ok:?}");
        // minFDE above half CTRA's FDE; the K-sample mean's speed above CTRA's (and so the
        // motion groups of the held-out maps); a 50 % gap in minADE.
        let bad = bars(&family(1.1, 2.1, 0.6));
        let held: Vec<bool> = bad.iter().map(|c| c.holds).collect();
        assert_eq!(held, [false, false, true, true, false, false], "{bad:?}");
        assert!(bad[4].detail.contains("exceptions"), "{}", bad[4].detail);
        // CTRA is alike on both groups (ADE 1.0 m), so MAIP's gap relative to it is its own.
        assert!(
            bad[5].detail.contains("(+50 %)") && bad[5].detail.ends_with("relative to CTRA +50 %"),
            "{}",
            bad[5].detail
        );
    }
}
