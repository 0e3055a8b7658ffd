//! A request's scene, checked field by field and turned into the domain's frames. Every
//! refusal names the field (`frames[2].vehicles[0].speed`) and the rule.

use std::collections::{BTreeMap, HashSet};

use maip_api::v1 as pb;

use super::error::ServeError;
use crate::scene::{self, DT, SignalColour};

/// Frames must be DT apart within this tolerance, s.
pub const DT_TOLERANCE_S: f64 = 0.05;
/// Footprint defaults (SUMO's passenger car) and bounds, m.
pub const DEFAULT_LENGTH_M: f64 = 5.0;
pub const DEFAULT_WIDTH_M: f64 = 1.8;
const MAX_LENGTH_M: f64 = 30.0;
const MAX_WIDTH_M: f64 = 5.0;
/// Positions further than this from the map's origin cannot be on any map we serve, m.
const MAX_COORDINATE_M: f64 = 1.0e5;
const MAX_ID_CHARS: usize = 128;

/// What a server accepts.
#[derive(Debug, Clone)]
pub struct Limits {
    /// T_h: frames of history the model reads (more are refused).
    pub history: usize,
    /// Vehicles plus pedestrians per frame.
    pub max_entities: usize,
    pub default_samples: u32,
    pub max_samples: u32,
}

/// A checked scene, ready for the feature builder.
#[derive(Debug, Clone)]
pub struct Scene {
    pub frames: Vec<scene::Frame>,
    /// Vehicles to predict, in the order answered.
    pub targets: Vec<String>,
    /// K.
    pub samples: usize,
    pub seed: Option<u64>,
    /// The current frame's timestamp.
    pub timestamp: f64,
}

fn finite(field: impl FnOnce() -> String, v: f64) -> Result<f64, ServeError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ServeError::invalid(
            field(),
            format!("must be a finite number, got {v}"),
        ))
    }
}

fn coordinate(field: impl FnOnce() -> String, v: f64) -> Result<f64, ServeError> {
    if !v.is_finite() {
        return finite(field, v);
    }
    if v.abs() > MAX_COORDINATE_M {
        return Err(ServeError::invalid(
            field(),
            format!("{v} m is further than {MAX_COORDINATE_M} m from the map's origin"),
        ));
    }
    Ok(v)
}

fn id<'a>(
    field: impl FnOnce() -> String,
    id: &'a str,
    seen: &mut HashSet<&'a str>,
) -> Result<(), ServeError> {
    if id.is_empty() {
        return Err(ServeError::invalid(field(), "must not be empty"));
    }
    if id.chars().count() > MAX_ID_CHARS {
        return Err(ServeError::invalid(
            field(),
            format!("longer than {MAX_ID_CHARS} characters"),
        ));
    }
    if !seen.insert(id) {
        return Err(ServeError::invalid(field(), format!("duplicate id {id:?}")));
    }
    Ok(())
}

/// A signal's colour: the wire carries an enum's number, which may be one the proto does not
/// define (a newer client, or a hand-built message).
fn colour(field: impl Fn() -> String, v: i32) -> Result<SignalColour, ServeError> {
    match pb::SignalColour::try_from(v) {
        Ok(pb::SignalColour::Red) => Ok(SignalColour::Red),
        Ok(pb::SignalColour::Yellow) => Ok(SignalColour::Yellow),
        Ok(pb::SignalColour::Green) => Ok(SignalColour::Green),
        Ok(pb::SignalColour::Off) => Ok(SignalColour::Off),
        Ok(pb::SignalColour::Unspecified) => Err(ServeError::invalid(field(), "must be set")),
        Err(_) => Err(ServeError::invalid(
            field(),
            format!("unknown SignalColour value {v}"),
        )),
    }
}

/// `at()` names the vehicle in an error (built only then: most requests are valid).
fn vehicle(at: impl Fn() -> String, v: &pb::Vehicle) -> Result<scene::Vehicle, ServeError> {
    let f = |name: &str| format!("{}.{name}", at());
    let speed = finite(|| f("speed"), v.speed)?;
    if speed < 0.0 {
        return Err(ServeError::invalid(
            f("speed"),
            format!("must be ≥ 0, got {speed}"),
        ));
    }
    let size = |name: &str, v: Option<f64>, default: f64, max: f64| -> Result<f64, ServeError> {
        let v = finite(|| f(name), v.unwrap_or(default))?;
        if v <= 0.0 || v > max {
            return Err(ServeError::invalid(
                f(name),
                format!("must be in (0, {max}] m, got {v}"),
            ));
        }
        Ok(v)
    };
    Ok(scene::Vehicle {
        id: v.id.clone(),
        x: coordinate(|| f("x"), v.x)?,
        y: coordinate(|| f("y"), v.y)?,
        yaw: scene::wrap_angle(finite(|| f("yaw"), v.yaw)?),
        speed,
        accel: finite(|| f("acceleration"), v.acceleration)?,
        length: size("length", v.length, DEFAULT_LENGTH_M, MAX_LENGTH_M)?,
        width: size("width", v.width, DEFAULT_WIDTH_M, MAX_WIDTH_M)?,
        // Not observable by a client; the features map-match from x, y and yaw instead.
        lane: String::new(),
        lane_pos: 0.0,
        movement: scene::Movement::Straight,
        flagged: false,
    })
}

fn frame(
    i: usize,
    f: &pb::Frame,
    groups: &[String],
    limits: &Limits,
) -> Result<scene::Frame, ServeError> {
    // Field paths are formatted only for an error: most requests are valid.
    let at = || format!("frames[{i}]");
    let entities = f.vehicles.len() + f.pedestrians.len();
    if entities > limits.max_entities {
        return Err(ServeError::invalid(
            format!("{}.vehicles", at()),
            format!(
                "{entities} vehicles and pedestrians; at most {} per frame",
                limits.max_entities
            ),
        ));
    }
    let mut seen = HashSet::with_capacity(f.vehicles.len());
    let mut vehicles = Vec::with_capacity(f.vehicles.len());
    for (j, v) in f.vehicles.iter().enumerate() {
        let vat = || format!("{}.vehicles[{j}]", at());
        id(|| format!("{}.id", vat()), &v.id, &mut seen)?;
        vehicles.push(vehicle(vat, v)?);
    }
    let mut seen = HashSet::with_capacity(f.pedestrians.len());
    let mut pedestrians = Vec::with_capacity(f.pedestrians.len());
    for (j, p) in f.pedestrians.iter().enumerate() {
        let pat = || format!("{}.pedestrians[{j}]", at());
        id(|| format!("{}.id", pat()), &p.id, &mut seen)?;
        pedestrians.push(scene::Pedestrian {
            id: p.id.clone(),
            x: coordinate(|| format!("{}.x", pat()), p.x)?,
            y: coordinate(|| format!("{}.y", pat()), p.y)?,
            edge: String::new(),
        });
    }
    let mut signals = BTreeMap::new();
    for (j, s) in f.signals.iter().enumerate() {
        let sat = || format!("{}.signals[{j}]", at());
        if !groups.contains(&s.id) {
            return Err(ServeError::invalid(
                format!("{}.id", sat()),
                format!(
                    "{:?} is not a signal group of this map; groups: {}",
                    s.id,
                    groups.join(", ")
                ),
            ));
        }
        let c = colour(|| format!("{}.colour", sat()), s.colour)?;
        if signals.insert(s.id.clone(), c).is_some() {
            return Err(ServeError::invalid(
                format!("{}.id", sat()),
                format!("duplicate id {:?}", s.id),
            ));
        }
    }
    // Unlisted groups are off, as documented in the proto.
    for g in groups {
        signals.entry(g.clone()).or_insert(SignalColour::Off);
    }
    // The feature builder looks entities up by id; sorted, as recorded frames are.
    vehicles.sort_by(|a, b| a.id.cmp(&b.id));
    pedestrians.sort_by(|a, b| a.id.cmp(&b.id));
    Ok(scene::Frame {
        step: i as u32,
        time: f.timestamp,
        vehicles,
        pedestrians,
        signals,
    })
}

/// Checks `req` against `limits` and the map's signal `groups`.
pub fn scene(
    req: &pb::PredictRequest,
    groups: &[String],
    limits: &Limits,
) -> Result<Scene, ServeError> {
    let n = req.frames.len();
    if n == 0 {
        return Err(ServeError::invalid(
            "frames",
            "a scene needs at least one frame",
        ));
    }
    if n > limits.history {
        return Err(ServeError::invalid(
            "frames",
            format!("{n} frames; at most {} (T_h), oldest first", limits.history),
        ));
    }
    for (i, f) in req.frames.iter().enumerate() {
        finite(|| format!("frames[{i}].timestamp"), f.timestamp)?;
        if i > 0 {
            let gap = f.timestamp - req.frames[i - 1].timestamp;
            if gap <= 0.0 {
                return Err(ServeError::invalid(
                    format!("frames[{i}].timestamp"),
                    format!(
                        "{} is not after the previous frame's {}; frames go oldest first",
                        f.timestamp,
                        req.frames[i - 1].timestamp
                    ),
                ));
            }
            if (gap - DT).abs() > DT_TOLERANCE_S {
                return Err(ServeError::invalid(
                    format!("frames[{i}].timestamp"),
                    format!(
                        "{gap:.3} s after the previous frame; frames must be {DT} s ± {DT_TOLERANCE_S} s apart, oldest first"
                    ),
                ));
            }
        }
    }
    let frames = req
        .frames
        .iter()
        .enumerate()
        .map(|(i, f)| frame(i, f, groups, limits))
        .collect::<Result<Vec<_>, _>>()?;
    let current = frames.last().expect("n > 0");
    if current.vehicles.is_empty() {
        return Err(ServeError::invalid(
            format!("frames[{}].vehicles", n - 1),
            "the current (last) frame has no vehicle to predict",
        ));
    }
    let no_options = pb::PredictOptions::default();
    let o = req.options.as_ref().unwrap_or(&no_options);
    let samples = match o.samples {
        0 => limits.default_samples,
        k if k > limits.max_samples => {
            return Err(ServeError::invalid(
                "options.samples",
                format!("{k}; at most {}", limits.max_samples),
            ));
        }
        k => k,
    } as usize;
    let targets = if o.vehicle_ids.is_empty() {
        // In the order the client listed them.
        req.frames[n - 1]
            .vehicles
            .iter()
            .map(|v| v.id.clone())
            .collect()
    } else {
        let mut seen = HashSet::new();
        for (j, t) in o.vehicle_ids.iter().enumerate() {
            let field = || format!("options.vehicleIds[{j}]");
            id(field, t, &mut seen)?;
            if current.vehicle(t).is_none() {
                return Err(ServeError::invalid(
                    field(),
                    format!("vehicle {t:?} is not in the current (last) frame"),
                ));
            }
        }
        o.vehicle_ids.clone()
    };
    Ok(Scene {
        timestamp: req.frames[n - 1].timestamp,
        frames,
        targets,
        samples,
        seed: o.seed,
    })
}
