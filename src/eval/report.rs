//! Markdown tables of evaluation results.

use std::fmt::Write;

use super::metrics::{MeanStd, Scores};
use super::{Group, MethodScores};
use crate::scene::DT;

fn cell(m: &MeanStd, digits: usize) -> String {
    match m.std {
        Some(s) => format!("{:.*} ± {:.*}", digits, m.mean, digits, s),
        None => format!("{:.*}", digits, m.mean),
    }
}

/// Table I (yaw θ in degrees, speed v in m/s, per horizon), one block per group.
pub fn table_one(results: &[MethodScores], group: Group) -> String {
    let steps = results
        .first()
        .and_then(|r| r.groups.get(&group))
        .map_or(0, |s| s.speed_rmse.len());
    let mut out = String::new();
    let head: Vec<String> = (1..=steps)
        .map(|k| format!("{:.1} s", k as f64 * DT))
        .collect();
    let _ = writeln!(out, "| method | | {} |", head.join(" | "));
    let _ = writeln!(out, "|---|---|{}", "---:|".repeat(steps));
    for r in results {
        let Some(s) = r.groups.get(&group) else {
            continue;
        };
        let yaw: Vec<String> = s.yaw_rmse_deg.iter().map(|m| cell(m, 2)).collect();
        let speed: Vec<String> = s.speed_rmse.iter().map(|m| cell(m, 3)).collect();
        let _ = writeln!(out, "| {} | θ (°) | {} |", r.method, yaw.join(" | "));
        let _ = writeln!(out, "| | v (m/s) | {} |", speed.join(" | "));
    }
    out
}

/// Displacement metrics on integrated positions, one row per method.
pub fn displacement(results: &[MethodScores], group: Group) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| method | samples | windows | minADE₆ (m) | minFDE₆ (m) | minADE (m) | minFDE (m) | miss rate @2 m | ADE of mean (m) | FDE of mean (m) | KDE NLL | truth in 50 % / 90 % region |"
    );
    let _ = writeln!(
        out,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    let opt = |v: Option<f64>| v.map_or("–".into(), |v| format!("{v:.3}"));
    for r in results {
        let Some(s) = r.groups.get(&group) else {
            continue;
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {} | {} |",
            r.method,
            s.samples,
            s.windows,
            opt(s.min_ade_6),
            opt(s.min_fde_6),
            s.min_ade,
            s.min_fde,
            s.miss_rate,
            s.mean_ade,
            s.mean_fde,
            s.kde_nll.map_or("–".into(), |v| format!("{v:.2}")),
            match (s.inside_50, s.inside_90) {
                (Some(a), Some(b)) => format!("{:.0} % / {:.0} %", a * 100.0, b * 100.0),
                _ => "–".into(),
            }
        );
    }
    out
}

/// Displacement at every whole second of the horizon: a sampler's minFDE_K and the FDE of its
/// K-sample mean, a deterministic method's FDE (both columns the same).
pub fn displacement_per_second(results: &[MethodScores], group: Group) -> String {
    let mut out = String::new();
    let Some(steps) = results
        .iter()
        .filter_map(|r| r.groups.get(&group))
        .map(|s| s.min_fde_at.len())
        .min()
    else {
        return out;
    };
    let per_s = (1.0 / DT).round() as usize;
    let at: Vec<usize> = (1..=steps / per_s).map(|s| s * per_s - 1).collect();
    let head: Vec<String> = at
        .iter()
        .map(|&i| format!("{:.0} s", (i + 1) as f64 * DT))
        .collect();
    let _ = writeln!(
        out,
        "| method | | {} |\n|---|---|{}",
        head.join(" | "),
        "---:|".repeat(at.len())
    );
    for r in results {
        let Some(s) = r.groups.get(&group) else {
            continue;
        };
        let row = |v: &[f64]| {
            at.iter()
                .map(|&i| format!("{:.3}", v[i]))
                .collect::<Vec<_>>()
                .join(" | ")
        };
        if s.samples > 1 {
            let _ = writeln!(
                out,
                "| {} | minFDE (m) | {} |",
                r.method,
                row(&s.min_fde_at)
            );
            let _ = writeln!(out, "| | FDE of the mean (m) | {} |", row(&s.mean_fde_at));
        } else {
            let _ = writeln!(out, "| {} | FDE (m) | {} |", r.method, row(&s.mean_fde_at));
        }
    }
    out
}

/// For the methods with several samples, at the last horizon: the paper's per-sample RMSE
/// (mean over the samples), the RMSE of the samples' mean, and their spread. For speed the
/// per-sample MSE is exactly mean² + spread²: the share of Table I's error that sampling adds.
pub fn decomposition(results: &[MethodScores]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| method | v per-sample RMSE (m/s) | v RMSE of the mean | v spread | θ per-sample RMSE (°) | θ RMSE of the mean | θ spread |"
    );
    let _ = writeln!(out, "|---|---:|---:|---:|---:|---:|---:|");
    for r in results {
        let Some(s) = r.groups.get(&Group::All).filter(|s| s.samples > 1) else {
            continue;
        };
        let last = |v: &Vec<f64>| v.last().map_or("-".into(), |x| format!("{x:.3}"));
        let lastm = |v: &Vec<MeanStd>| v.last().map_or("-".into(), |m| format!("{:.3}", m.mean));
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {} |",
            r.method,
            lastm(&s.speed_rmse),
            last(&s.mean_speed_rmse),
            last(&s.spread_speed),
            lastm(&s.yaw_rmse_deg),
            last(&s.mean_yaw_rmse_deg),
            last(&s.spread_yaw_deg),
        );
    }
    out
}

/// Per situation group: the last horizon's RMSEs and the displacement metrics.
pub fn by_group(results: &[MethodScores]) -> String {
    let groups: Vec<Group> = Group::ALL
        .into_iter()
        .filter(|g| *g != Group::All)
        .collect();
    by_groups(results, &groups)
}

/// [`by_group`] for the groups `groups`.
pub fn by_groups(results: &[MethodScores], groups: &[Group]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| situation | method | windows | θ RMSE @last (°) | v RMSE @last (m/s) | θ RMSE of the mean @last (°) | v RMSE of the mean @last (m/s) | minADE (m) | minFDE (m) | miss rate |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for &g in groups {
        for r in results {
            let Some(s) = r.groups.get(&g).filter(|s| s.windows > 0) else {
                continue;
            };
            let last = |v: &Vec<MeanStd>| v.last().map_or("-".into(), |m| cell(m, 2));
            let last_mean = |v: &Vec<f64>| v.last().map_or("-".into(), |m| format!("{m:.2}"));
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {} | {} | {:.3} | {:.3} | {:.3} |",
                g.label(),
                r.method,
                s.windows,
                last(&s.yaw_rmse_deg),
                last(&s.speed_rmse),
                last_mean(&s.mean_yaw_rmse_deg),
                last_mean(&s.mean_speed_rmse),
                s.min_ade,
                s.min_fde,
                s.miss_rate
            );
        }
    }
    out
}

/// Multimodality at straight-or-turn lanes.
pub fn multimodality(results: &[MethodScores]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| method | cases | samples include the movement taken | samples include both movements |"
    );
    let _ = writeln!(out, "|---|---:|---:|---:|");
    for r in results {
        let c = &r.multimodality;
        let share = |n: usize| n as f64 / c.cases.max(1) as f64;
        let _ = writeln!(
            out,
            "| {} | {} | {:.3} | {:.3} |",
            r.method,
            c.cases,
            share(c.taken),
            share(c.both)
        );
    }
    out
}

/// Horizons (s) at which the paper's claim is that MAIP is best.
pub const BAR_HORIZONS_S: [f64; 3] = [0.6, 0.8, 1.0];

/// One check of issue 5's bar: what was compared, and whether it held.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Check {
    pub claim: String,
    pub holds: bool,
    /// The figures behind the verdict, in words.
    pub detail: String,
}

/// The paper's claims, checked on `results` (the whole test split): every MAIP row against
/// every method that is not MAIP — lowest yaw and speed RMSE at 0.6, 0.8 and 1.0 s, and a
/// minFDE below constant velocity's FDE — and every learned method below constant velocity at
/// every horizon, in both yaw and speed.
pub fn bar(results: &[MethodScores]) -> Vec<Check> {
    use crate::model::ModelKind;
    fn all(r: &MethodScores) -> Option<&Scores> {
        r.groups.get(&Group::All)
    }
    let mut checks = Vec::new();
    let cv = results
        .iter()
        .find(|r| r.kind.is_none() && r.method == "constant velocity");
    for m in results.iter().filter(|r| r.kind == Some(ModelKind::Maip)) {
        let Some(ms) = all(m) else { continue };
        let rivals: Vec<(&MethodScores, &Scores)> = results
            .iter()
            .filter(|r| r.kind != Some(ModelKind::Maip))
            .filter_map(|r| all(r).map(|s| (r, s)))
            .collect();
        for (quantity, pick) in [
            (
                "yaw",
                (|s: &Scores| &s.yaw_rmse_deg) as fn(&Scores) -> &Vec<MeanStd>,
            ),
            ("speed", |s: &Scores| &s.speed_rmse),
        ] {
            let mut lost = Vec::new();
            for h in BAR_HORIZONS_S {
                let step = (h / DT).round() as usize;
                let Some(own) = pick(ms).get(step.wrapping_sub(1)) else {
                    continue;
                };
                for (r, s) in &rivals {
                    if let Some(o) = pick(s).get(step - 1)
                        && o.mean <= own.mean
                    {
                        lost.push(format!(
                            "{h:.1} s: {} {:.3} ≤ {:.3}",
                            r.method, o.mean, own.mean
                        ));
                    }
                }
            }
            checks.push(Check {
                claim: format!(
                    "{} has the lowest {quantity} RMSE at 0.6, 0.8 and 1.0 s",
                    m.method
                ),
                holds: lost.is_empty(),
                detail: if lost.is_empty() {
                    "below every other method at each".into()
                } else {
                    lost.join("; ")
                },
            });
        }
        if let Some(c) = cv.and_then(all) {
            checks.push(Check {
                claim: format!(
                    "{} minFDE (K = {}) is below constant velocity's FDE",
                    m.method, ms.samples
                ),
                holds: ms.min_fde < c.min_fde,
                detail: format!("{:.3} m vs {:.3} m", ms.min_fde, c.min_fde),
            });
        }
    }
    if let Some(c) = cv.and_then(all) {
        for r in results.iter().filter(|r| r.kind.is_some()) {
            let Some(s) = all(r) else { continue };
            let mut lost = Vec::new();
            for (quantity, own, base) in [
                ("yaw", &s.yaw_rmse_deg, &c.yaw_rmse_deg),
                ("speed", &s.speed_rmse, &c.speed_rmse),
            ] {
                for (k, (o, b)) in own.iter().zip(base).enumerate() {
                    if o.mean >= b.mean {
                        lost.push(format!(
                            "{quantity} at {:.1} s: {:.3} ≥ {:.3}",
                            (k + 1) as f64 * DT,
                            o.mean,
                            b.mean
                        ));
                    }
                }
            }
            checks.push(Check {
                claim: format!("{} beats constant velocity at every horizon", r.method),
                holds: lost.is_empty(),
                detail: if lost.is_empty() {
                    "yaw and speed RMSE below it at 0.2 … 1.0 s".into()
                } else {
                    lost.join("; ")
                },
            });
        }
    }
    checks
}

/// The checks as a Markdown list.
pub fn bar_markdown(checks: &[Check]) -> String {
    let mut out = String::new();
    for c in checks {
        let mark = if c.holds { "holds" } else { "**fails**" };
        let _ = writeln!(out, "- {} — {mark} ({})", c.claim, c.detail);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::multimodal::Coverage;
    use crate::model::ModelKind;

    /// A method whose RMSEs are `yaw` (°) and `speed` (m/s) at every horizon.
    fn scores(
        method: &str,
        kind: Option<ModelKind>,
        yaw: [f64; 5],
        speed: [f64; 5],
        fde: f64,
    ) -> MethodScores {
        let ms = |v: [f64; 5]| v.map(|mean| MeanStd { mean, std: None }).to_vec();
        let s = Scores {
            windows: 10,
            samples: 1,
            yaw_rmse_deg: ms(yaw),
            speed_rmse: ms(speed),
            min_ade: fde / 2.0,
            min_fde: fde,
            miss_rate: 0.0,
            mean_ade: fde / 2.0,
            mean_fde: fde,
            mean_yaw_rmse_deg: yaw.to_vec(),
            mean_speed_rmse: speed.to_vec(),
            spread_yaw_deg: vec![0.0; 5],
            spread_speed: vec![0.0; 5],
            kde_nll: None,
            min_fde_at: vec![fde; 5],
            mean_fde_at: vec![fde; 5],
            ..Scores::default()
        };
        MethodScores {
            method: method.into(),
            kind,
            groups: [(Group::All, s)].into(),
            multimodality: Coverage::default(),
        }
    }

    #[test]
    fn the_bar_holds_only_where_maip_is_below_every_other_method() {
        let cv = scores(
            "constant velocity",
            None,
            [2.0, 4.0, 6.0, 8.0, 10.0],
            [0.4; 5],
            0.6,
        );
        let lstm = scores(
            "CNN-LSTM",
            Some(ModelKind::CnnLstm),
            [1.0, 2.0, 3.0, 4.0, 5.0],
            [0.3; 5],
            0.3,
        );
        // Below CNN-LSTM at 0.6 s and later in yaw, but not in speed at 1.0 s.
        let maip = scores(
            "MAIP",
            Some(ModelKind::Maip),
            [1.5, 2.5, 2.9, 3.9, 4.9],
            [0.2, 0.2, 0.2, 0.2, 0.35],
            0.1,
        );
        let checks = bar(&[cv.clone(), lstm.clone(), maip]);
        let verdicts: Vec<(&str, bool)> =
            checks.iter().map(|c| (c.claim.as_str(), c.holds)).collect();
        assert_eq!(
            verdicts,
            [
                ("MAIP has the lowest yaw RMSE at 0.6, 0.8 and 1.0 s", true),
                (
                    "MAIP has the lowest speed RMSE at 0.6, 0.8 and 1.0 s",
                    false
                ),
                ("MAIP minFDE (K = 1) is below constant velocity's FDE", true),
                ("CNN-LSTM beats constant velocity at every horizon", true),
                ("MAIP beats constant velocity at every horizon", true),
            ]
        );
        assert_eq!(checks[1].detail, "1.0 s: CNN-LSTM 0.300 ≤ 0.350");
        // A tie is not a win, and a learned method at constant velocity's level fails.
        let same = scores(
            "CNN-CVAE",
            Some(ModelKind::CnnCvae),
            [2.0, 3.0, 4.0, 5.0, 6.0],
            [0.4; 5],
            0.5,
        );
        let checks = bar(&[cv, same]);
        assert!(!checks[0].holds, "{:?}", checks[0]);
        assert!(
            checks[0].detail.starts_with("yaw at 0.2 s: 2.000 ≥ 2.000"),
            "{}",
            checks[0].detail
        );
        let md = bar_markdown(&checks);
        assert!(
            md.starts_with("- CNN-CVAE beats constant velocity at every horizon — **fails** (")
        );
    }

    #[test]
    fn displacement_per_second_reads_each_whole_second() {
        let mut m = scores("MAIP", Some(ModelKind::Maip), [1.0; 5], [1.0; 5], 0.5);
        let s = m.groups.get_mut(&Group::All).unwrap();
        s.samples = 20;
        s.min_fde_at = (1..=10).map(|i| i as f64 / 10.0).collect();
        s.mean_fde_at = (1..=10).map(|i| i as f64).collect();
        let cv = scores("CV", None, [1.0; 5], [1.0; 5], 0.5);
        let mut cv = cv;
        cv.groups.get_mut(&Group::All).unwrap().mean_fde_at =
            (1..=10).map(|i| i as f64 * 2.0).collect();
        cv.groups.get_mut(&Group::All).unwrap().min_fde_at = vec![0.0; 10];
        let t = displacement_per_second(&[cv, m], Group::All);
        assert!(
            t.starts_with("| method | | 1 s | 2 s |\n|---|---|---:|---:|\n"),
            "{t}"
        );
        assert!(t.contains("| CV | FDE (m) | 10.000 | 20.000 |"), "{t}");
        assert!(t.contains("| MAIP | minFDE (m) | 0.500 | 1.000 |"), "{t}");
        assert!(
            t.contains("| | FDE of the mean (m) | 5.000 | 10.000 |"),
            "{t}"
        );
    }
}
