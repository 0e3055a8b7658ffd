//! Overload by latency: what the engine has admitted and not answered, and how fast it drains,
//! so that a request whose expected wait would break the queue-time budget (or its deadline)
//! is refused at once — before it is rasterised — with a `Retry-After` from the drain rate.
//!
//! The service has two stages in a row: the rasterising pool (one thread per core: features,
//! and CNN2/CNN3 on the host path) and the one model worker. The slower one sets the drain
//! rate. Each keeps a moving average of its time per vehicle, measured on the requests it
//! serves; the expected wait of a new request is the vehicles admitted ahead of it times the
//! slower stage's time per vehicle.
//!
//! How long a request may expect to wait depends on whether the backlog is a burst or a
//! standing queue, the distinction CoDel draws (Nichols & Jacobson, 2012): while nothing has
//! been refused for `interval`, a request may expect to wait the whole `burst` budget, so a
//! burst at moderate load is absorbed; once one has been refused for its wait — the backlog
//! outgrew the long budget — every request is held to the short `standing` budget until an
//! interval passes without such a refusal. Under sustained overload refusals never stop, so
//! admitted requests wait at most the short budget, not the long one; the state ends by itself
//! when arrivals fit again.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Weight of a new measurement in the moving averages, in 1/1024ths (≈ the last 8 requests).
const NEW_WEIGHT: u64 = 128;

/// How far ahead refused requests are scheduled at most ([`Backlog::retry_slot`]): an open
/// loop's refused requests may never come back, and past this a client's own backoff knows
/// as much as the queue of hints does. (A request's own expected wait is told as it is.)
pub const MAX_RETRY_AHEAD: Duration = Duration::from_secs(1);

/// The queue-time budgets (`super::settings`: `--max-queue-ms`, `--standing-queue-ms`,
/// `--standing-interval-ms`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct QueueBudget {
    /// The longest expected wait admitted while nothing has been refused for `interval`.
    pub burst: Duration,
    /// The longest expected wait admitted within `interval` of a refusal (at most `burst`).
    pub standing: Duration,
    pub interval: Duration,
}

/// The budget a request is held to now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Budget {
    /// Nothing refused for its wait within the interval: the whole budget.
    Burst(Duration),
    /// A refusal within it: the short one.
    Standing(Duration),
}

impl Budget {
    pub fn limit(self) -> Duration {
        match self {
            Self::Burst(d) | Self::Standing(d) => d,
        }
    }
}

#[derive(Debug)]
pub struct Backlog {
    /// Vehicles admitted and not yet answered.
    vehicles: AtomicUsize,
    budget: Option<QueueBudget>,
    /// When a request was last refused for its wait, ns after `born`; 0: never.
    refused_ns: AtomicU64,
    born: Instant,
    /// The rasterising pool's time per vehicle, ns (one thread's).
    raster_ns: AtomicU64,
    /// The model worker's time per vehicle of a forward pass, ns.
    model_ns: AtomicU64,
    /// How long an answered request held its place among the concurrent ones, ns: admission
    /// to its answer encoded, every stage and wait between them included.
    held_ns: AtomicU64,
    /// Vehicles of an admitted request, moving average (×1024, for the fraction).
    request_vehicles: AtomicU64,
    /// The end of the queue of refused requests told to come back, ns after `born` (0: none):
    /// each refusal's hint is a slot after the ones already given, a request's drain time
    /// long, so that refused clients return one after another at the rate the server drains
    /// rather than all at the first instant one would fit (where all but one are refused
    /// again: with 32 closed-loop clients, ~40 000 refusals in 10 s, costing a quarter of the
    /// answers).
    retry_end_ns: AtomicU64,
    /// Rasterising threads.
    threads: u64,
}

/// One admitted request's place in the backlog; gives it back when dropped.
#[derive(Debug)]
pub struct Place {
    backlog: Arc<Backlog>,
    vehicles: usize,
}

impl Drop for Place {
    fn drop(&mut self) {
        self.backlog
            .vehicles
            .fetch_sub(self.vehicles, Ordering::Relaxed);
    }
}

fn average(cell: &AtomicU64, sample_ns: u64) {
    let _ = cell.fetch_update(Ordering::Relaxed, Ordering::Relaxed, |old| {
        Some(if old == 0 {
            sample_ns
        } else {
            (old * (1024 - NEW_WEIGHT) + sample_ns * NEW_WEIGHT) / 1024
        })
    });
}

fn per_vehicle(d: Duration, vehicles: usize) -> u64 {
    (d.as_nanos() / vehicles.max(1) as u128).min(u64::MAX as u128) as u64
}

impl Backlog {
    /// `budget`: `None` admits whatever the wait (deadlines still hold, in the engine).
    pub fn new(threads: usize, budget: Option<QueueBudget>) -> Arc<Self> {
        Arc::new(Self {
            vehicles: AtomicUsize::new(0),
            budget: budget.map(|b| QueueBudget {
                standing: b.standing.min(b.burst),
                ..b
            }),
            refused_ns: AtomicU64::new(0),
            born: Instant::now(),
            raster_ns: AtomicU64::new(0),
            model_ns: AtomicU64::new(0),
            held_ns: AtomicU64::new(0),
            request_vehicles: AtomicU64::new(0),
            retry_end_ns: AtomicU64::new(0),
            threads: threads.max(1) as u64,
        })
    }

    /// Vehicles admitted and not yet answered.
    pub fn vehicles(&self) -> usize {
        self.vehicles.load(Ordering::Relaxed)
    }

    /// The slower stage's time per vehicle: how long each vehicle ahead adds to a wait.
    pub fn per_vehicle(&self) -> Duration {
        let raster = self.raster_ns.load(Ordering::Relaxed) / self.threads;
        Duration::from_nanos(raster.max(self.model_ns.load(Ordering::Relaxed)))
    }

    /// The expected wait of a request admitted now, before its own work starts.
    pub fn expected_wait(&self) -> Duration {
        self.per_vehicle().saturating_mul(self.vehicles() as u32)
    }

    fn now_ns(&self) -> u64 {
        // From 1, so that 0 can mean "never".
        (self.born.elapsed().as_nanos() + 1).min(u64::MAX as u128) as u64
    }

    /// A request was refused for its expected wait: the short budget for an interval.
    pub fn refused(&self) {
        self.refused_ns.fetch_max(self.now_ns(), Ordering::Relaxed);
    }

    /// How long ago a request was last refused for its wait; `None`: never.
    pub fn since_refusal(&self) -> Option<Duration> {
        let at = self.refused_ns.load(Ordering::Relaxed);
        (at > 0).then(|| Duration::from_nanos(self.now_ns().saturating_sub(at)))
    }

    /// The budget a request arriving now is held to; `None`: no budget.
    pub fn budget(&self) -> Option<Budget> {
        let b = self.budget?;
        Some(match self.since_refusal() {
            Some(d) if d <= b.interval => Budget::Standing(b.standing),
            _ => Budget::Burst(b.burst),
        })
    }

    /// Takes a place for `vehicles` vehicles.
    pub fn admit(self: &Arc<Self>, vehicles: usize) -> Place {
        self.vehicles.fetch_add(vehicles, Ordering::Relaxed);
        average(&self.request_vehicles, vehicles as u64 * 1024);
        Place {
            backlog: self.clone(),
            vehicles,
        }
    }

    /// A request's rasterising took `d` for `vehicles` vehicles.
    pub fn rasterised(&self, d: Duration, vehicles: usize) {
        average(&self.raster_ns, per_vehicle(d, vehicles));
    }

    /// A forward pass took `d` for `vehicles` vehicles.
    pub fn inferred(&self, d: Duration, vehicles: usize) {
        average(&self.model_ns, per_vehicle(d, vehicles));
    }

    /// An answered request held one of the concurrent places for `d`.
    pub fn held(&self, d: Duration) {
        average(&self.held_ns, d.as_nanos().min(u64::MAX as u128) as u64);
    }

    /// The retry hint of a refused request that could be admitted `earliest` from now: the
    /// next free slot in the queue of refused requests, at least `earliest` from now, each
    /// slot a mean request's drain time (its vehicles at the slower stage's pace), the queue
    /// at most [`MAX_RETRY_AHEAD`] long. Takes the slot.
    pub fn retry_slot(&self, earliest: Duration) -> Duration {
        let now = self.now_ns();
        let earliest = now.saturating_add(earliest.as_nanos().min(u64::MAX as u128) as u64);
        let slot = (self.per_vehicle().as_nanos() as u64)
            .saturating_mul(self.request_vehicles.load(Ordering::Relaxed))
            / 1024;
        let ahead = now.saturating_add(MAX_RETRY_AHEAD.as_nanos() as u64);
        let start = |end: u64| end.min(ahead).max(earliest);
        let previous = self
            .retry_end_ns
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |end| {
                Some(start(end).saturating_add(slot))
            })
            .expect("the update always gives a value");
        Duration::from_nanos(start(previous) - now)
    }

    /// The retry hint for a request refused because all `limit` concurrent places are taken:
    /// when one is likely to be free. With `limit` requests in flight that each hold a place
    /// for `held` on average, one ends every `held / limit`; and no sooner than the backlog
    /// drains. (The drain time alone is the stages' compute; under contention the time a place
    /// is held — waits between the stages, the answer's encoding — was 40× longer, and
    /// clients told the drain time came back dozens of times per answer.)
    pub fn place_wait(&self, limit: usize) -> Duration {
        let held = Duration::from_nanos(self.held_ns.load(Ordering::Relaxed));
        (held / limit.max(1) as u32).max(self.expected_wait())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wait_is_the_vehicles_ahead_at_the_slower_stages_pace() {
        let b = Backlog::new(2, None);
        assert_eq!(
            b.expected_wait(),
            Duration::ZERO,
            "nothing measured, nothing ahead"
        );
        // Rasterising 1 ms a vehicle on each of two threads; the model 0.2 ms a vehicle.
        b.rasterised(Duration::from_millis(6), 6);
        b.inferred(Duration::from_micros(1200), 6);
        assert_eq!(b.per_vehicle(), Duration::from_micros(500));
        let first = b.admit(10);
        let second = b.admit(4);
        assert_eq!(b.vehicles(), 14);
        assert_eq!(b.expected_wait(), Duration::from_millis(7));
        drop(first);
        assert_eq!(b.expected_wait(), Duration::from_millis(2));
        drop(second);
        assert_eq!(b.vehicles(), 0);
        // A slower model now sets the pace; the average moves towards it.
        for _ in 0..64 {
            b.inferred(Duration::from_millis(12), 6);
        }
        let p = b.per_vehicle();
        assert!(
            p > Duration::from_micros(1900) && p <= Duration::from_millis(2),
            "{p:?}"
        );
    }

    #[test]
    fn a_place_frees_after_the_time_one_is_held_over_the_places_or_the_drain() {
        let b = Backlog::new(2, None);
        assert_eq!(b.place_wait(4), Duration::ZERO, "nothing measured");
        b.held(Duration::from_millis(40));
        assert_eq!(b.place_wait(4), Duration::from_millis(10));
        assert_eq!(b.place_wait(1), Duration::from_millis(40));
        assert_eq!(b.place_wait(0), Duration::from_millis(40));
        // A backlog that drains later than that sets the hint.
        b.inferred(Duration::from_millis(6), 6);
        let _ahead = b.admit(30);
        assert_eq!(b.place_wait(4), Duration::from_millis(30));
    }

    #[test]
    fn refused_requests_are_told_to_come_back_one_after_another() {
        let b = Backlog::new(1, None);
        // 1 ms a vehicle, 6-vehicle requests: a slot is 6 ms.
        b.inferred(Duration::from_millis(6), 6);
        drop(b.admit(6));
        let hints: Vec<Duration> = (0..3)
            .map(|_| b.retry_slot(Duration::from_millis(2)))
            .collect();
        let ms: Vec<f64> = hints.iter().map(|h| h.as_secs_f64() * 1e3).collect();
        // 2, 8 and 14 ms, less what passed between the calls.
        for (got, want) in ms.iter().zip([2.0, 8.0, 14.0]) {
            assert!(*got <= want && *got > want - 0.5, "{ms:?}");
        }
        // Later than the queue's end: from the request's own earliest.
        assert!(b.retry_slot(Duration::from_millis(50)) > Duration::from_millis(49));
        // Never further ahead than the cap, however many were refused; a request's own wait
        // is told as it is.
        for _ in 0..1000 {
            assert!(b.retry_slot(Duration::ZERO) <= MAX_RETRY_AHEAD);
        }
        assert_eq!(b.retry_slot(Duration::from_secs(5)), Duration::from_secs(5));
        // Once the queue's end has passed, a refusal's hint is its own earliest again.
        let fresh = Backlog::new(1, None);
        fresh.inferred(Duration::from_millis(6), 6);
        drop(fresh.admit(6));
        assert!(fresh.retry_slot(Duration::from_millis(1)) <= Duration::from_millis(1));
        std::thread::sleep(Duration::from_millis(10));
        assert!(fresh.retry_slot(Duration::from_millis(1)) <= Duration::from_millis(1));
    }

    #[test]
    fn after_a_refusal_the_short_budget_holds_for_the_interval() {
        let b = Backlog::new(
            1,
            Some(QueueBudget {
                burst: Duration::from_millis(50),
                standing: Duration::from_millis(10),
                interval: Duration::from_millis(30),
            }),
        );
        let burst = Some(Budget::Burst(Duration::from_millis(50)));
        let standing = Some(Budget::Standing(Duration::from_millis(10)));
        assert_eq!(b.budget(), burst, "nothing refused yet");
        assert_eq!(b.since_refusal(), None);
        let _admitted = b.admit(6);
        assert_eq!(b.budget(), burst, "a backlog alone changes nothing");
        b.refused();
        assert_eq!(b.budget(), standing, "just refused");
        std::thread::sleep(Duration::from_millis(20));
        b.refused();
        std::thread::sleep(Duration::from_millis(20));
        assert_eq!(b.budget(), standing, "refused again within the interval");
        std::thread::sleep(Duration::from_millis(15));
        assert_eq!(b.budget(), burst, "an interval without refusals");
        assert!(b.since_refusal().unwrap() > Duration::from_millis(30));
    }

    #[test]
    fn the_short_budget_is_never_longer_than_the_long_one() {
        let b = Backlog::new(
            1,
            Some(QueueBudget {
                burst: Duration::from_millis(1),
                standing: Duration::from_millis(10),
                interval: Duration::from_secs(60),
            }),
        );
        b.refused();
        assert_eq!(b.budget(), Some(Budget::Standing(Duration::from_millis(1))));
        assert_eq!(Backlog::new(1, None).budget(), None);
    }
}
