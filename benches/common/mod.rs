//! Synthetic scenes on the shipped map, shared by the benchmarks.
//!
//! The scenes are laid out on the map's real lanes: vehicles spread over the twelve approach
//! lanes and the paths through the junction, each moving 8 m/s along its lane for ten frames,
//! with pedestrians on the crosswalks and the north–south group green.
#![allow(dead_code)]

pub mod engine;

/// The allocator `maip` itself runs with (`src/main.rs`), so the benchmarks measure the same.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// One thread per sgemm, as `maip` itself runs (`src/main.rs` says why). Call first in
/// `main`, before any thread starts.
pub fn one_thread_per_matmul() {
    if std::env::var_os("MATMUL_NUM_THREADS").is_none() {
        // SAFETY: called before any other thread exists.
        #[allow(unsafe_code)]
        unsafe {
            std::env::set_var("MATMUL_NUM_THREADS", "1")
        };
    }
}

/// `criterion_main!` with [`one_thread_per_matmul`] first.
#[macro_export]
macro_rules! bench_main {
    ($($group:path),+ $(,)?) => {
        fn main() {
            common::one_thread_per_matmul();
            $($group();)+
            criterion::Criterion::default().configure_from_args().final_summary();
        }
    };
}

use std::collections::BTreeMap;
use std::path::Path;

use maip::map::Layout;
use maip::map::grid::heading_at;
use maip::map::layout::Role;
use maip::scene::{Frame, Pedestrian, SignalColour, Vehicle};

pub fn layout() -> Layout {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection");
    let s = maip::scenario::Scenario::load(&dir).unwrap();
    maip::map::load(&s, maip::map::DEFAULT_RESOLUTION)
        .unwrap()
        .2
}

/// `n` vehicles over T_h = 10 frames.
pub fn scene(layout: &Layout, n: usize) -> Vec<Frame> {
    let lanes: Vec<(&maip::map::lanes::Strip, bool)> = layout
        .lanes
        .iter()
        .filter_map(|l| match l.role {
            Role::Incoming { .. } => Some((&l.strip, false)),
            Role::Internal { .. } => Some((&l.strip, true)),
            Role::Outgoing | Role::Other { .. } => None,
        })
        .collect();
    let signals: BTreeMap<String, SignalColour> = [
        ("ns".to_owned(), SignalColour::Green),
        ("ew".to_owned(), SignalColour::Red),
    ]
    .into();
    (0..10)
        .map(|t| {
            let vehicles = (0..n)
                .map(|k| {
                    let (strip, internal) = lanes[k % lanes.len()];
                    let base = if internal {
                        0.5 * strip.length
                    } else {
                        strip.length - 12.0 - 9.0 * (k / lanes.len()) as f64
                    };
                    let s = (base - 1.6 * (9 - t) as f64).clamp(0.0, strip.length);
                    let [x, y] = point_at(&strip.line, s);
                    Vehicle {
                        id: format!("v{k}"),
                        x,
                        y,
                        yaw: heading_at(&strip.line, s),
                        speed: 8.0,
                        accel: 0.0,
                        length: 4.5,
                        width: 1.8,
                        lane: String::new(),
                        lane_pos: 0.0,
                        movement: None,
                        flagged: false,
                    }
                })
                .collect();
            let pedestrians = layout
                .crosswalks
                .iter()
                .map(|c| &c.strip)
                .map(|s| point_at(&s.line, 0.3 * s.length + 0.1 * t as f64))
                .enumerate()
                .map(|(i, [x, y])| Pedestrian {
                    id: format!("p{i}"),
                    x,
                    y,
                    edge: String::new(),
                })
                .collect();
            Frame {
                step: t as u32,
                time: 0.2 * t as f64,
                vehicles,
                pedestrians,
                signals: signals.clone(),
            }
        })
        .collect()
}

fn point_at(line: &[[f64; 2]], s: f64) -> [f64; 2] {
    let mut start = 0.0;
    for w in line.windows(2) {
        let len = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        if s <= start + len {
            let f = (s - start) / len;
            return [
                w[0][0] + f * (w[1][0] - w[0][0]),
                w[0][1] + f * (w[1][1] - w[0][1]),
            ];
        }
        start += len;
    }
    *line.last().unwrap()
}
