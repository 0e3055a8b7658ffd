//! The features pipeline on scenes past validation's reach: vehicles and pedestrians anywhere
//! on and around the map, any heading, footprint and signal colours, 1–10 frames — it must
//! never panic and X4 must be finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use maip::scene::{Frame, Pedestrian, SignalColour, Vehicle};

/// Bytes read as small numbers, 0 once they run out.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        let (b, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        b
    }
    fn i16(&mut self) -> i16 {
        i16::from_le_bytes([self.u8(), self.u8()])
    }
    /// −80 … 80 m: the 100 m map and beyond its edges.
    fn coordinate(&mut self) -> f64 {
        f64::from(self.i16()) * 80.0 / 32768.0
    }
}

fuzz_target!(|data: &[u8]| {
    maip_fuzz::fixture();
    let mut b = Bytes(data);
    let frames_n = 1 + usize::from(b.u8() % 10);
    let vehicles = 1 + usize::from(b.u8() % 12);
    let pedestrians = usize::from(b.u8() % 6);
    let colours = [
        SignalColour::Red,
        SignalColour::Yellow,
        SignalColour::Green,
        SignalColour::Off,
    ];
    let mut frames = Vec::with_capacity(frames_n);
    for t in 0..frames_n {
        let mut vs = Vec::new();
        for i in 0..vehicles {
            // Vehicle 0 is in every frame, every vehicle in the last; the others come and go.
            if i != 0 && t + 1 != frames_n && b.u8() % 4 == 0 {
                continue;
            }
            vs.push(Vehicle {
                id: format!("v{i}"),
                x: b.coordinate(),
                y: b.coordinate(),
                yaw: f64::from(b.i16()) * std::f64::consts::PI / 32768.0,
                speed: f64::from(b.u8()) * 0.25,
                accel: f64::from(b.u8() as i8) * 0.1,
                length: 1.0 + f64::from(b.u8()) * 0.1,
                width: 0.5 + f64::from(b.u8()) * 0.02,
                lane: String::new(),
                lane_pos: 0.0,
                movement: None,
                flagged: false,
            });
        }
        let mut ps = Vec::new();
        for i in 0..pedestrians {
            ps.push(Pedestrian {
                id: format!("p{i}"),
                x: b.coordinate(),
                y: b.coordinate(),
                edge: String::new(),
            });
        }
        let signals = [
            ("ns".to_owned(), colours[usize::from(b.u8() % 4)]),
            ("ew".to_owned(), colours[usize::from(b.u8() % 4)]),
        ]
        .into();
        frames.push(Frame {
            step: t as u32,
            time: t as f64 * 0.2,
            vehicles: vs,
            pedestrians: ps,
            signals,
        });
    }
    let last = frames.last().expect("at least one frame");
    let targets: Vec<String> = last.vehicles.iter().map(|v| v.id.clone()).collect();
    maip_fuzz::rasterise(&frames, &targets);
});
