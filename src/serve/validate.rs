//! A request's scene, checked field by field and turned into the domain's frames. Every
//! refusal names the field (`frames[2].vehicles[0].speed`) and the rule.

use std::collections::{BTreeMap, HashMap, HashSet};

use maip_api::v1 as pb;

use super::error::{ServeError, quote};
use super::maps::MapEntry;
use super::response::Shape;
use crate::scene::{self, DT, SignalColour};

/// Frames must be DT apart within this tolerance, s.
pub const DT_TOLERANCE_S: f64 = 0.05;
/// Footprint defaults (SUMO's passenger car), m.
pub const DEFAULT_LENGTH_M: f64 = 5.0;
pub const DEFAULT_WIDTH_M: f64 = 1.8;

// What a road vehicle can be and do. Outside these bounds a value is a unit error, a broken
// tracker or an attack, and the network — trained on 0–20 m/s traffic — would answer it with
// numbers that mean nothing (a speed of 1e308 overflows the decoder to Infinity).
/// Footprint bounds, m: a bicycle to an articulated bus.
const LENGTH_M: (f64, f64) = (1.0, 30.0);
const WIDTH_M: (f64, f64) = (0.5, 5.0);
/// 250 km/h.
pub const MAX_SPEED_MPS: f64 = 70.0;
/// Harder than any braking or launch of a road vehicle, m/s².
pub const MAX_ACCELERATION_MPS2: f64 = 20.0;
/// Yaw may come in (-π, π] or [0, 2π), rad; further is not an angle a tracker reports.
const MAX_YAW_RAD: f64 = 2.0 * std::f64::consts::PI + 1e-9;
/// Positions more than this beyond the map's raster square cannot be at its intersection, m.
pub const AREA_MARGIN_M: f64 = 1000.0;
/// A vehicle seen in consecutive frames moves at most MAX_SPEED_MPS × gap plus this, m (its
/// centre can shift when a tracker revises its footprint).
pub const JUMP_SLACK_M: f64 = 5.0;
/// Timestamps, s: Unix time in seconds fits with room.
const MAX_TIMESTAMP_S: f64 = 1.0e11;
const MAX_ID_CHARS: usize = 128;

/// The map-dependent rules: its signal groups and the area a position may be in.
#[derive(Debug, Clone, Copy)]
pub struct MapRules<'a> {
    pub groups: &'a [String],
    /// x0, y0, x1, y1, m: the raster square widened by [`AREA_MARGIN_M`].
    pub area: [f64; 4],
    /// x0, y0, x1, y1, m: the raster square. A vehicle of the current frame outside it is not
    /// predicted ([`Scene::outside`]).
    pub square: [f64; 4],
}

impl<'a> MapRules<'a> {
    pub fn of(map: &'a MapEntry) -> Self {
        let g = &map.layout.grid;
        let size = g.resolution * g.cells as f64;
        Self {
            groups: &map.signal_groups,
            area: [
                g.x0 - AREA_MARGIN_M,
                g.y0 - AREA_MARGIN_M,
                g.x0 + size + AREA_MARGIN_M,
                g.y0 + size + AREA_MARGIN_M,
            ],
            square: [g.x0, g.y0, g.x0 + size, g.y0 + size],
        }
    }
}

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
    /// Vehicles to predict, in the order answered: inside the map's raster square.
    pub targets: Vec<String>,
    /// Vehicles of the current frame outside the raster square, not predicted: the network
    /// knows nothing of the roads there. Only when the request named no vehicles (naming one
    /// outside is refused).
    pub outside: Vec<String>,
    /// K.
    pub samples: usize,
    /// What the answer holds, and how.
    pub shape: Shape,
    pub seed: Option<u64>,
    /// The current frame's timestamp.
    pub timestamp: f64,
}

fn finite(field: impl Fn() -> String, v: f64) -> Result<f64, ServeError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ServeError::invalid(
            field(),
            format!("must be a finite number, got {v}"),
        ))
    }
}

fn within(
    field: impl Fn() -> String,
    v: f64,
    (lo, hi): (f64, f64),
    unit: &str,
) -> Result<f64, ServeError> {
    let v = finite(&field, v)?;
    if !(lo..=hi).contains(&v) {
        return Err(ServeError::invalid(
            field(),
            format!("must be in [{lo}, {hi}] {unit}, got {v}"),
        ));
    }
    Ok(v)
}

fn coordinate(field: impl Fn() -> String, v: f64, (lo, hi): (f64, f64)) -> Result<f64, ServeError> {
    let v = finite(&field, v)?;
    if !(lo..=hi).contains(&v) {
        return Err(ServeError::invalid(
            field(),
            format!(
                "{v} m is outside the map's area, [{lo}, {hi}] m (its raster square and {AREA_MARGIN_M} m around)"
            ),
        ));
    }
    Ok(v)
}

fn id<'a>(
    field: impl Fn() -> String,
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
    if id.chars().any(char::is_control) {
        return Err(ServeError::invalid(
            field(),
            format!("{} has a control character", quote(id)),
        ));
    }
    if !seen.insert(id) {
        return Err(ServeError::invalid(
            field(),
            format!("duplicate id {}", quote(id)),
        ));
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
fn vehicle(
    at: impl Fn() -> String,
    v: &pb::Vehicle,
    rules: &MapRules,
) -> Result<scene::Vehicle, ServeError> {
    let f = |name: &str| format!("{}.{name}", at());
    let speed = finite(|| f("speed"), v.speed)?;
    if speed < 0.0 {
        return Err(ServeError::invalid(
            f("speed"),
            format!("must be ≥ 0, got {speed}"),
        ));
    }
    let speed = within(|| f("speed"), speed, (0.0, MAX_SPEED_MPS), "m/s")?;
    let [x0, y0, x1, y1] = rules.area;
    Ok(scene::Vehicle {
        id: v.id.clone(),
        x: coordinate(|| f("x"), v.x, (x0, x1))?,
        y: coordinate(|| f("y"), v.y, (y0, y1))?,
        yaw: scene::wrap_angle(within(
            || f("yaw"),
            v.yaw,
            (-MAX_YAW_RAD, MAX_YAW_RAD),
            "rad",
        )?),
        speed,
        accel: within(
            || f("acceleration"),
            v.acceleration,
            (-MAX_ACCELERATION_MPS2, MAX_ACCELERATION_MPS2),
            "m/s²",
        )?,
        length: within(
            || f("length"),
            v.length.unwrap_or(DEFAULT_LENGTH_M),
            LENGTH_M,
            "m",
        )?,
        width: within(
            || f("width"),
            v.width.unwrap_or(DEFAULT_WIDTH_M),
            WIDTH_M,
            "m",
        )?,
        // Not observable by a client; the features map-match from x, y and yaw instead.
        lane: String::new(),
        lane_pos: 0.0,
        movement: None,
        flagged: false,
    })
}

/// One frame on its own, as every transport's frames are checked (a stream's included,
/// vehicles or not); `at()` names it in errors (`frames[2]`, `frame`). `step` numbers it.
pub fn frame(
    at: &dyn Fn() -> String,
    step: u32,
    f: &pb::Frame,
    rules: &MapRules,
    limits: &Limits,
) -> Result<scene::Frame, ServeError> {
    // Field paths are formatted only for an error: most requests are valid.
    let groups = rules.groups;
    within(
        || format!("{}.timestamp", at()),
        f.timestamp,
        (-MAX_TIMESTAMP_S, MAX_TIMESTAMP_S),
        "s",
    )?;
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
        vehicles.push(vehicle(vat, v, rules)?);
    }
    let mut seen = HashSet::with_capacity(f.pedestrians.len());
    let mut pedestrians = Vec::with_capacity(f.pedestrians.len());
    for (j, p) in f.pedestrians.iter().enumerate() {
        let pat = || format!("{}.pedestrians[{j}]", at());
        id(|| format!("{}.id", pat()), &p.id, &mut seen)?;
        let [x0, y0, x1, y1] = rules.area;
        pedestrians.push(scene::Pedestrian {
            id: p.id.clone(),
            x: coordinate(|| format!("{}.x", pat()), p.x, (x0, x1))?,
            y: coordinate(|| format!("{}.y", pat()), p.y, (y0, y1))?,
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
                    "{} is not a signal group of this map; groups: {}",
                    quote(&s.id),
                    groups.join(", ")
                ),
            ));
        }
        let c = colour(|| format!("{}.colour", sat()), s.colour)?;
        if signals.insert(s.id.clone(), c).is_some() {
            return Err(ServeError::invalid(
                format!("{}.id", sat()),
                format!("duplicate id {}", quote(&s.id)),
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
        step,
        time: f.timestamp,
        vehicles,
        pedestrians,
        signals,
    })
}

/// How `next` may follow `prev`, `gap` s later (DT apart, as a scene's frames are): every
/// vehicle in both moves at most [`MAX_SPEED_MPS`] × gap + [`JUMP_SLACK_M`]. `at()` names
/// `next`.
pub fn follows(
    at: &dyn Fn() -> String,
    prev: &pb::Frame,
    next: &pb::Frame,
) -> Result<(), ServeError> {
    let gap = next.timestamp - prev.timestamp;
    let reach = MAX_SPEED_MPS * gap + JUMP_SLACK_M;
    let before: HashMap<&str, (f64, f64)> = prev
        .vehicles
        .iter()
        .map(|v| (v.id.as_str(), (v.x, v.y)))
        .collect();
    for (j, v) in next.vehicles.iter().enumerate() {
        if let Some(&(x, y)) = before.get(v.id.as_str()) {
            let moved = (v.x - x).hypot(v.y - y);
            if moved > reach {
                return Err(ServeError::invalid(
                    format!("{}.vehicles[{j}]", at()),
                    format!(
                        "vehicle {} moved {moved:.1} m in {gap:.2} s since the previous frame; at most {reach:.1} m ({MAX_SPEED_MPS} m/s)",
                        quote(&v.id)
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// The options on their own (a stream takes them before any scene): gives K and the answer's
/// shape.
pub fn options(o: &pb::PredictOptions, limits: &Limits) -> Result<(usize, Shape), ServeError> {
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
    let mut seen = HashSet::new();
    for (j, t) in o.vehicle_ids.iter().enumerate() {
        id(|| format!("options.vehicleIds[{j}]"), t, &mut seen)?;
    }
    Ok((samples, shape(o)?))
}

/// The answer's layout and what it leaves out.
fn shape(o: &pb::PredictOptions) -> Result<Shape, ServeError> {
    let packed = match pb::AnswerLayout::try_from(o.layout) {
        Ok(pb::AnswerLayout::Unspecified | pb::AnswerLayout::Points) => false,
        Ok(pb::AnswerLayout::Packed) => true,
        Err(_) => {
            return Err(ServeError::invalid(
                "options.layout",
                format!(
                    "{} is no layout; ANSWER_LAYOUT_POINTS (1) or ANSWER_LAYOUT_PACKED (2)",
                    o.layout
                ),
            ));
        }
    };
    if o.omit_samples && o.omit_stats {
        return Err(ServeError::invalid(
            "options.omitStats",
            "with omitSamples the answer would hold nothing; leave out one of the two",
        ));
    }
    if o.omit_positions && !packed {
        return Err(ServeError::invalid(
            "options.omitPositions",
            "only with layout ANSWER_LAYOUT_PACKED (a point always has its position)",
        ));
    }
    Ok(Shape {
        packed,
        samples: !o.omit_samples,
        stats: !o.omit_stats,
        positions: !o.omit_positions,
    })
}

/// Checks `req` against `limits` and the map's `rules`.
pub fn scene(
    req: &pb::PredictRequest,
    rules: &MapRules,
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
        within(
            || format!("frames[{i}].timestamp"),
            f.timestamp,
            (-MAX_TIMESTAMP_S, MAX_TIMESTAMP_S),
            "s",
        )?;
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
        .map(|(i, f)| frame(&|| format!("frames[{i}]"), i as u32, f, rules, limits))
        .collect::<Result<Vec<_>, _>>()?;
    for (i, pair) in req.frames.windows(2).enumerate() {
        follows(&|| format!("frames[{}]", i + 1), &pair[0], &pair[1])?;
    }
    let current = frames.last().expect("n > 0");
    if current.vehicles.is_empty() {
        return Err(ServeError::invalid(
            format!("frames[{}].vehicles", n - 1),
            "the current (last) frame has no vehicle to predict",
        ));
    }
    let no_options = pb::PredictOptions::default();
    let o = req.options.as_ref().unwrap_or(&no_options);
    let (samples, shape) = options(o, limits)?;
    let [x0, y0, x1, y1] = rules.square;
    let inside = |v: &pb::Vehicle| (x0..x1).contains(&v.x) && (y0..y1).contains(&v.y);
    let (targets, outside) = if o.vehicle_ids.is_empty() {
        // In the order the client listed them.
        let (inside, outside): (Vec<&pb::Vehicle>, Vec<&pb::Vehicle>) =
            req.frames[n - 1].vehicles.iter().partition(|v| inside(v));
        let ids = |vs: Vec<&pb::Vehicle>| vs.into_iter().map(|v| v.id.clone()).collect();
        (ids(inside), ids(outside))
    } else {
        for (j, t) in o.vehicle_ids.iter().enumerate() {
            let field = || format!("options.vehicleIds[{j}]");
            let Some(v) = req.frames[n - 1].vehicles.iter().find(|v| v.id == *t) else {
                return Err(ServeError::invalid(
                    field(),
                    format!("vehicle {} is not in the current (last) frame", quote(t)),
                ));
            };
            if !inside(v) {
                return Err(ServeError::invalid(
                    field(),
                    format!(
                        "vehicle {} at ({}, {}) m is outside the map's raster square \
                         [{x0}, {x1}] × [{y0}, {y1}] m, where nothing can be predicted",
                        quote(t),
                        v.x,
                        v.y
                    ),
                ));
            }
        }
        (o.vehicle_ids.clone(), Vec::new())
    };
    Ok(Scene {
        timestamp: req.frames[n - 1].timestamp,
        frames,
        targets,
        outside,
        samples,
        shape,
        seed: o.seed,
    })
}
