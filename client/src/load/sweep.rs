//! The highest open-loop rate at which p99 stays under a bound with no errors: double the
//! rate until a step fails, then bisect between the last pass and the first failure.

use serde::{Deserialize, Serialize};

use super::report::Report;
use super::{LoadConfig, Mode, Workload};
use crate::Error;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SweepResult {
    pub p99_bound_ms: f64,
    /// The highest rate that passed, req/s (None: even the first failed).
    pub best_rate: Option<f64>,
    /// Every step, in the order run.
    pub steps: Vec<Report>,
}

impl SweepResult {
    pub fn markdown(&self) -> String {
        let mut s = format!(
            "# maip-load sweep: highest rate with p99 ≤ {} ms and no errors\n\n",
            self.p99_bound_ms
        );
        match self.best_rate {
            Some(r) => s.push_str(&format!("**{r:.1} requests/s** passes.\n\n")),
            None => s.push_str("**No rate passed**, not even the first.\n\n"),
        }
        s.push_str(Report::markdown_header());
        for r in &self.steps {
            s.push_str(&r.markdown_row());
        }
        s
    }
}

/// A step passes when it had no errors, kept up with the offered rate (at least 95 % of it
/// answered) and its p99 is within the bound.
pub fn passes(r: &Report, rate: f64, p99_bound_ms: f64) -> bool {
    r.error_count() == 0 && r.throughput_rps >= 0.95 * rate && r.latency_ms.p99 <= p99_bound_ms
}

pub async fn sweep(
    base: &LoadConfig,
    w: &Workload,
    p99_bound_ms: f64,
    start_rate: f64,
    max_rate: f64,
    bisections: usize,
) -> Result<SweepResult, Error> {
    let mut steps = Vec::new();
    let step = async |rate: f64, steps: &mut Vec<Report>| -> Result<bool, Error> {
        let cfg = LoadConfig {
            mode: Mode::Open { rate },
            ..base.clone()
        };
        let r = super::run(&cfg, w).await?;
        tracing::info!(
            rate,
            p99_ms = r.latency_ms.p99,
            errors = r.error_count(),
            achieved = r.throughput_rps,
            "sweep step"
        );
        let ok = passes(&r, rate, p99_bound_ms);
        steps.push(r);
        Ok(ok)
    };
    let (mut good, mut bad) = (None::<f64>, None::<f64>);
    let mut rate = start_rate;
    while rate <= max_rate {
        if step(rate, &mut steps).await? {
            good = Some(rate);
            rate *= 2.0;
        } else {
            bad = Some(rate);
            break;
        }
    }
    if let (Some(mut lo), Some(mut hi)) = (good, bad) {
        for _ in 0..bisections {
            let mid = (lo + hi) / 2.0;
            if step(mid, &mut steps).await? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        good = Some(lo);
    }
    Ok(SweepResult {
        p99_bound_ms,
        best_rate: good,
        steps,
    })
}
