//! What a run records: latency and server-time histograms (HDR, µs), counts, errors by code.

use std::collections::BTreeMap;
use std::time::Duration;

use hdrhistogram::Histogram;
use serde::{Deserialize, Serialize};

/// Up to a minute, 3 significant digits.
const MAX_US: u64 = 60_000_000;

#[derive(Debug, Clone)]
pub struct Stats {
    /// Client-side latency, µs: from the intended send time (open loop) or the send (closed).
    pub latency: Histogram<u64>,
    /// The server's own `timings.total_ms`, µs.
    pub server: Histogram<u64>,
    /// Client-side latency of the answers that were errors (refusals above all), µs: an
    /// overloaded server should refuse fast.
    pub error_latency: Histogram<u64>,
    pub ok: u64,
    pub vehicles: u64,
    pub errors: BTreeMap<String, u64>,
    /// The first message of each error label, for the report.
    pub first_messages: BTreeMap<String, String>,
}

impl Default for Stats {
    fn default() -> Self {
        let h = || Histogram::new_with_bounds(1, MAX_US, 3).expect("valid bounds");
        Self {
            latency: h(),
            server: h(),
            error_latency: h(),
            ok: 0,
            vehicles: 0,
            errors: BTreeMap::new(),
            first_messages: BTreeMap::new(),
        }
    }
}

impl Stats {
    pub fn ok(&mut self, latency: Duration, server_ms: f64, vehicles: usize) {
        self.ok += 1;
        self.vehicles += vehicles as u64;
        self.latency
            .saturating_record((latency.as_micros() as u64).clamp(1, MAX_US));
        self.server
            .saturating_record(((server_ms * 1e3) as u64).clamp(1, MAX_US));
    }

    pub fn error(&mut self, e: &crate::Error) {
        let label = e.label();
        *self.errors.entry(label.clone()).or_default() += 1;
        self.first_messages
            .entry(label)
            .or_insert_with(|| e.to_string());
    }

    /// An error answered `latency` after the request was sent (or due).
    pub fn error_after(&mut self, e: &crate::Error, latency: Duration) {
        self.error(e);
        self.error_latency
            .saturating_record((latency.as_micros() as u64).clamp(1, MAX_US));
    }

    pub fn error_count(&self) -> u64 {
        self.errors.values().sum()
    }
}

/// Percentiles of a histogram, ms.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Percentiles {
    pub p50: f64,
    pub p90: f64,
    pub p99: f64,
    pub p999: f64,
    pub max: f64,
    pub mean: f64,
}

impl Percentiles {
    pub fn of(h: &Histogram<u64>) -> Self {
        if h.is_empty() {
            return Self::default();
        }
        let ms = |us: u64| us as f64 / 1e3;
        Self {
            p50: ms(h.value_at_quantile(0.5)),
            p90: ms(h.value_at_quantile(0.9)),
            p99: ms(h.value_at_quantile(0.99)),
            p999: ms(h.value_at_quantile(0.999)),
            max: ms(h.max()),
            mean: h.mean() / 1e3,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_of_known_latencies() {
        let mut s = Stats::default();
        for ms in 1..=1000u64 {
            s.ok(Duration::from_millis(ms), ms as f64 / 2.0, 6);
        }
        let p = Percentiles::of(&s.latency);
        // HDR with 3 significant digits: within 0.1 %.
        assert!((p.p50 - 500.0).abs() < 1.0, "{p:?}");
        assert!((p.p99 - 990.0).abs() < 1.0, "{p:?}");
        assert!((p.max - 1000.0).abs() < 1.0, "{p:?}");
        assert!((Percentiles::of(&s.server).p50 - 250.0).abs() < 0.5);
        assert_eq!(s.vehicles, 6000);
        assert_eq!(
            Percentiles::of(&Stats::default().latency),
            Percentiles::default()
        );
    }
}
