//! Statistics of a data set split: sizes, traffic in the area, movements and situations.

use std::collections::{BTreeMap, BTreeSet};

use serde::Serialize;

use super::situations::{Classifier, Situation};
use super::windows::{WindowSpec, windows};
use crate::scene::{Episode, Movement};

#[derive(Debug, Clone, Default, Serialize)]
pub struct SplitStats {
    pub episodes: usize,
    pub frames: usize,
    pub windows: usize,
    /// Windows whose vehicle has the full T_h frames of history.
    pub windows_full_history: usize,
    /// Vehicles in the area of interest per frame.
    pub vehicles_mean: f64,
    pub vehicles_p5: usize,
    pub vehicles_p95: usize,
    pub pedestrians_mean: f64,
    /// Distinct vehicles, by movement.
    pub vehicles_by_movement: BTreeMap<Movement, usize>,
    /// Distinct vehicles whose route takes no movement through the junction (side roads,
    /// driveways, trips ending before it, U-turns).
    pub vehicles_without_movement: usize,
    pub flagged_vehicles: usize,
    pub teleports: usize,
    pub collisions: usize,
    /// Events (maximal runs of frames) per situation.
    pub situations: BTreeMap<Situation, usize>,
}

/// Computes the statistics of the episodes of one split.
pub fn split_stats(episodes: &[Episode], spec: WindowSpec, classifier: &Classifier) -> SplitStats {
    let mut s = SplitStats {
        episodes: episodes.len(),
        situations: Situation::ALL.iter().map(|k| (*k, 0)).collect(),
        ..SplitStats::default()
    };
    let mut per_frame = Vec::new();
    let mut pedestrians = 0usize;
    for e in episodes {
        s.frames += e.frames.len();
        let w = windows(&e.frames, spec);
        s.windows += w.len();
        s.windows_full_history += w.iter().filter(|w| w.history_len == spec.history).count();
        per_frame.extend(e.frames.iter().map(|f| f.vehicles.len()));
        pedestrians += e.frames.iter().map(|f| f.pedestrians.len()).sum::<usize>();
        let mut seen = BTreeSet::new();
        for v in e.frames.iter().flat_map(|f| &f.vehicles) {
            if seen.insert(v.id.as_str()) {
                match v.movement {
                    Some(m) => *s.vehicles_by_movement.entry(m).or_default() += 1,
                    None => s.vehicles_without_movement += 1,
                }
            }
        }
        s.flagged_vehicles += e.meta.flagged_vehicles.len();
        s.teleports += e.meta.teleports;
        s.collisions += e.meta.collisions;
        for (k, n) in classifier.count_events(&e.frames) {
            *s.situations.entry(k).or_default() += n;
        }
    }
    if !per_frame.is_empty() {
        s.vehicles_mean = per_frame.iter().sum::<usize>() as f64 / per_frame.len() as f64;
        s.pedestrians_mean = pedestrians as f64 / per_frame.len() as f64;
        per_frame.sort_unstable();
        s.vehicles_p5 = percentile(&per_frame, 0.05);
        s.vehicles_p95 = percentile(&per_frame, 0.95);
    }
    s
}

/// Nearest-rank percentile of sorted values.
fn percentile(sorted: &[usize], q: f64) -> usize {
    let rank = (q * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

/// The statistics of every split as a Markdown table.
pub fn markdown(stats: &BTreeMap<String, SplitStats>) -> String {
    let names: Vec<&String> = stats.keys().collect();
    let mut out = format!(
        "| | {} |\n|---|{}\n",
        names
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join(" | "),
        "---:|".repeat(names.len())
    );
    let mut row = |label: &str, f: &dyn Fn(&SplitStats) -> String| {
        out.push_str(&format!(
            "| {label} | {} |\n",
            stats.values().map(f).collect::<Vec<_>>().join(" | ")
        ));
    };
    row("episodes", &|s| s.episodes.to_string());
    row("frames", &|s| s.frames.to_string());
    row("vehicle windows", &|s| s.windows.to_string());
    row("… with full history", &|s| {
        s.windows_full_history.to_string()
    });
    row("vehicles in area: mean", &|s| {
        format!("{:.2}", s.vehicles_mean)
    });
    row("vehicles in area: p5 / p95", &|s| {
        format!("{} / {}", s.vehicles_p5, s.vehicles_p95)
    });
    row("pedestrians in area: mean", &|s| {
        format!("{:.2}", s.pedestrians_mean)
    });
    for m in [Movement::Straight, Movement::Left, Movement::Right] {
        row(&format!("vehicles going {m:?}").to_lowercase(), &|s| {
            s.vehicles_by_movement
                .get(&m)
                .copied()
                .unwrap_or(0)
                .to_string()
        });
    }
    row("vehicles through no movement (side roads, U-turns)", &|s| {
        s.vehicles_without_movement.to_string()
    });
    for k in Situation::ALL {
        row(k.label(), &|s| {
            s.situations.get(&k).copied().unwrap_or(0).to_string()
        });
    }
    row("flagged vehicles (teleport / collision)", &|s| {
        format!(
            "{} ({} / {})",
            s.flagged_vehicles, s.teleports, s.collisions
        )
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentiles() {
        let v: Vec<usize> = (1..=20).collect();
        assert_eq!(percentile(&v, 0.05), 1);
        assert_eq!(percentile(&v, 0.95), 19);
        assert_eq!(percentile(&v, 1.0), 20);
        assert_eq!(percentile(&[7], 0.05), 7);
    }
}
