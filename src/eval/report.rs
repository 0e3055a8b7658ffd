//! Markdown tables of evaluation results.

use std::fmt::Write;

use super::metrics::MeanStd;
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
        "| method | samples | windows | minADE (m) | minFDE (m) | miss rate @2 m | ADE of mean (m) | FDE of mean (m) |"
    );
    let _ = writeln!(out, "|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in results {
        let Some(s) = r.groups.get(&group) else {
            continue;
        };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
            r.method,
            s.samples,
            s.windows,
            s.min_ade,
            s.min_fde,
            s.miss_rate,
            s.mean_ade,
            s.mean_fde
        );
    }
    out
}

/// Per situation group: the last horizon's RMSEs and the displacement metrics.
pub fn by_group(results: &[MethodScores]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| situation | method | windows | θ RMSE @last (°) | v RMSE @last (m/s) | minADE (m) | minFDE (m) | miss rate |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|---:|");
    for g in Group::ALL.into_iter().filter(|g| *g != Group::All) {
        for r in results {
            let Some(s) = r.groups.get(&g) else {
                continue;
            };
            let last = |v: &Vec<MeanStd>| v.last().map_or("-".into(), |m| cell(m, 2));
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {:.3} | {:.3} | {:.3} |",
                g.label(),
                r.method,
                s.windows,
                last(&s.yaw_rmse_deg),
                last(&s.speed_rmse),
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
