//! Domain types of a recorded or live scene: frames of vehicles, pedestrians and signal groups.
//!
//! Conventions, everywhere in maip:
//! - positions are metres in the map's x-y frame (x east, y north), as SUMO's network has them;
//! - a vehicle's position is the **centre** of its footprint (SUMO reports the front bumper);
//! - yaw is radians, counter-clockwise from +x, wrapped to (-π, π] (SUMO's angle is a compass
//!   bearing in degrees: 0 = north, clockwise);
//! - speed m/s, acceleration m/s², time seconds.

use std::collections::BTreeMap;
use std::f64::consts::PI;

use maip_api::v1 as pb;
use serde::{Deserialize, Serialize};

/// Recording rate of every data set and of the service: 5 Hz.
pub const DT: f64 = 0.2;

/// The movement a vehicle makes through the junction (the paper's F, L, R).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Movement {
    Straight,
    Left,
    Right,
}

impl Movement {
    /// From the `dir` attribute of a SUMO connection (`s`, `l`, `r`, and the partial variants).
    pub fn from_sumo_dir(dir: &str) -> Option<Self> {
        match dir {
            "s" => Some(Self::Straight),
            "l" | "L" => Some(Self::Left),
            "r" | "R" => Some(Self::Right),
            _ => None,
        }
    }

    /// Its letter in SUMO's `dir` (and in group names and `edge:s|l|r` entries).
    pub fn letter(self) -> char {
        match self {
            Self::Straight => 's',
            Self::Left => 'l',
            Self::Right => 'r',
        }
    }

    /// In the order group names list them.
    pub const ALL: [Movement; 3] = [Self::Straight, Self::Left, Self::Right];
}

/// Colour of a signal group.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SignalColour {
    Red,
    Yellow,
    Green,
    /// Switched off or blinking: no signal control.
    Off,
}

impl SignalColour {
    pub fn to_wire(self) -> pb::SignalColour {
        match self {
            Self::Red => pb::SignalColour::Red,
            Self::Yellow => pb::SignalColour::Yellow,
            Self::Green => pb::SignalColour::Green,
            Self::Off => pb::SignalColour::Off,
        }
    }

    /// From one character of a SUMO traffic-light state string.
    pub fn from_sumo_char(c: char) -> Option<Self> {
        match c {
            'G' | 'g' => Some(Self::Green),
            'y' | 'Y' => Some(Self::Yellow),
            // 'u' is red-yellow (about to turn green): still no entry.
            'r' | 'R' | 'u' => Some(Self::Red),
            'o' | 'O' | 's' => Some(Self::Off),
            _ => None,
        }
    }
}

/// One vehicle at one instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub id: String,
    /// Centre of the footprint, m.
    pub x: f64,
    pub y: f64,
    /// Radians, counter-clockwise from +x, in (-π, π].
    pub yaw: f64,
    /// m/s.
    pub speed: f64,
    /// m/s², longitudinal.
    pub accel: f64,
    /// Footprint, m.
    pub length: f64,
    pub width: f64,
    /// SUMO lane id (`N2C_2`, or an internal junction lane `:C_1_1`).
    pub lane: String,
    /// Position of the front bumper along that lane, m.
    pub lane_pos: f64,
    /// The movement its route takes through the junction; `None` where it takes none of them:
    /// its route does not pass through the junction (a side road's or a driveway's traffic, a
    /// trip that ends before it) or turns back there. Such a vehicle is recorded like any
    /// other — the others react to it — and is a prediction target like any other; only the
    /// statistics and the situations that depend on a movement leave it out. Unknown, so
    /// `None`, for a served vehicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub movement: Option<Movement>,
    /// The vehicle teleported or collided during the episode: it stays visible to the others
    /// (they reacted to it) but is never a prediction target.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub flagged: bool,
}

/// One pedestrian at one instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pedestrian {
    pub id: String,
    pub x: f64,
    pub y: f64,
    /// SUMO edge the pedestrian walks on: a sidewalk, a walking area (`:C_w0`) or a crossing
    /// (`:C_c0`).
    pub edge: String,
}

/// Everything in the area of interest at one time step. Entities are sorted by id.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Simulation step index (time / DT).
    pub step: u32,
    /// Seconds since the simulation started.
    pub time: f64,
    pub vehicles: Vec<Vehicle>,
    pub pedestrians: Vec<Pedestrian>,
    /// Colour of each signal group, by group id.
    pub signals: BTreeMap<String, SignalColour>,
}

impl Frame {
    /// The vehicle with this id (a linear scan: live scenes need not be sorted).
    pub fn vehicle(&self, id: &str) -> Option<&Vehicle> {
        self.vehicles.iter().find(|v| v.id == id)
    }

    /// The frame mirrored about the line x = `axis`, as a left-hand map's scenes are read
    /// ([`crate::map::layout::Mirrored`]): x → 2·axis − x, yaw θ → π − θ, a movement's left
    /// and right swapped; speeds, footprints, lanes and signals as they are.
    pub fn mirrored(&self, axis: f64) -> Frame {
        let x = |x: f64| 2.0 * axis - x;
        Frame {
            step: self.step,
            time: self.time,
            vehicles: self
                .vehicles
                .iter()
                .map(|v| Vehicle {
                    x: x(v.x),
                    yaw: mirrored_yaw(v.yaw),
                    movement: v.movement.map(|m| match m {
                        Movement::Left => Movement::Right,
                        Movement::Right => Movement::Left,
                        Movement::Straight => Movement::Straight,
                    }),
                    ..v.clone()
                })
                .collect(),
            pedestrians: self
                .pedestrians
                .iter()
                .map(|p| Pedestrian {
                    x: x(p.x),
                    ..p.clone()
                })
                .collect(),
            signals: self.signals.clone(),
        }
    }

    /// This recorded frame as a client sends it: what SUMO knew and a sensor would not (lanes,
    /// routes, movements) is left out.
    pub fn to_wire(&self) -> pb::Frame {
        pb::Frame {
            timestamp: self.time,
            vehicles: self
                .vehicles
                .iter()
                .map(|v| pb::Vehicle {
                    id: v.id.clone(),
                    x: v.x,
                    y: v.y,
                    yaw: v.yaw,
                    speed: v.speed,
                    acceleration: v.accel,
                    length: Some(v.length),
                    width: Some(v.width),
                })
                .collect(),
            pedestrians: self
                .pedestrians
                .iter()
                .map(|p| pb::Pedestrian {
                    id: p.id.clone(),
                    x: p.x,
                    y: p.y,
                })
                .collect(),
            signals: self
                .signals
                .iter()
                .map(|(id, c)| pb::Signal {
                    id: id.clone(),
                    colour: c.to_wire() as i32,
                })
                .collect(),
        }
    }
}

/// How an episode was made.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeMeta {
    /// Scenario (and map) id.
    pub scenario: String,
    pub seed: u64,
    /// Demand scale given to SUMO (`--scale`).
    pub scale: f64,
    /// Seconds simulated before the first recorded frame.
    pub warmup_s: f64,
    /// Recorded seconds.
    pub duration_s: f64,
    pub dt: f64,
    pub sumo_version: String,
    /// Vehicles that teleported or collided (kept in the frames, flagged, never targets).
    pub flagged_vehicles: Vec<String>,
    pub teleports: usize,
    pub collisions: usize,
}

/// One simulation run's frames, consecutive at DT, oldest first.
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    pub meta: EpisodeMeta,
    pub frames: Vec<Frame>,
}

/// A heading mirrored about a line of constant x: θ → π − θ, in (−π, π].
pub fn mirrored_yaw(yaw: f64) -> f64 {
    wrap_angle(PI - yaw)
}

/// Wraps an angle in radians to (-π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let mut w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w -= 2.0 * PI;
    }
    w
}

/// SUMO's angle (degrees, compass bearing: 0 = north, clockwise) → yaw (radians,
/// counter-clockwise from +x = east), wrapped to (-π, π].
pub fn yaw_from_sumo_angle(angle_deg: f64) -> f64 {
    wrap_angle((90.0 - angle_deg).to_radians())
}

/// SUMO reports a vehicle's front bumper; the centre lies half a length behind it along yaw.
pub fn centre_from_front(front_x: f64, front_y: f64, yaw: f64, length: f64) -> (f64, f64) {
    let half = 0.5 * length;
    (front_x - half * yaw.cos(), front_y - half * yaw.sin())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn compass_bearings_become_counter_clockwise_yaw() {
        assert!(close(yaw_from_sumo_angle(0.0), PI / 2.0)); // north
        assert!(close(yaw_from_sumo_angle(90.0), 0.0)); // east
        assert!(close(yaw_from_sumo_angle(180.0), -PI / 2.0)); // south
        assert!(close(yaw_from_sumo_angle(270.0), PI)); // west, the (-π, π] end
        assert!(close(yaw_from_sumo_angle(45.0), PI / 4.0)); // north-east
        assert!(close(yaw_from_sumo_angle(360.0), PI / 2.0));
        assert!(close(yaw_from_sumo_angle(-90.0), PI));
    }

    #[test]
    fn wrap_keeps_half_open_interval() {
        assert!(close(wrap_angle(PI), PI));
        assert!(close(wrap_angle(-PI), PI));
        assert!(close(wrap_angle(3.0 * PI / 2.0), -PI / 2.0));
        assert!(close(wrap_angle(-3.0 * PI / 2.0), PI / 2.0));
        assert!(close(wrap_angle(0.1 + 4.0 * PI), 0.1));
    }

    #[test]
    fn centre_is_half_a_length_behind_the_front() {
        // Heading north (yaw π/2): the centre is south of the front bumper.
        let (x, y) = centre_from_front(10.0, 20.0, PI / 2.0, 4.0);
        assert!(close(x, 10.0) && close(y, 18.0));
        // Heading west: the centre is east of the front.
        let (x, y) = centre_from_front(10.0, 20.0, yaw_from_sumo_angle(270.0), 5.0);
        assert!(close(x, 12.5) && close(y, 20.0));
    }

    #[test]
    fn signal_characters() {
        assert_eq!(SignalColour::from_sumo_char('G'), Some(SignalColour::Green));
        assert_eq!(SignalColour::from_sumo_char('g'), Some(SignalColour::Green));
        assert_eq!(
            SignalColour::from_sumo_char('y'),
            Some(SignalColour::Yellow)
        );
        assert_eq!(SignalColour::from_sumo_char('r'), Some(SignalColour::Red));
        assert_eq!(SignalColour::from_sumo_char('x'), None);
    }

    #[test]
    fn frame_finds_vehicles_by_id() {
        let v = |id: &str| Vehicle {
            id: id.into(),
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
            speed: 0.0,
            accel: 0.0,
            length: 4.0,
            width: 1.8,
            lane: "N2C_1".into(),
            lane_pos: 0.0,
            movement: Some(Movement::Straight),
            flagged: false,
        };
        let f = Frame {
            step: 0,
            time: 0.0,
            vehicles: vec![v("a"), v("b"), v("c")],
            pedestrians: vec![],
            signals: BTreeMap::new(),
        };
        assert_eq!(f.vehicle("b").map(|v| v.id.as_str()), Some("b"));
        assert!(f.vehicle("d").is_none());
    }
}
