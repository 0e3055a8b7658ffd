//! `maip scenario generate --seed N`: an intersection drawn at random — its geometry, its
//! control, its drivers and its traffic — written as SUMO plain-XML sources and built into a
//! scenario directory by [`init`]'s writers (the same demand, checks and atomic rename).
//!
//! What a seed draws ([`Design::draw`]):
//! - **Arms**: 3–5, at any angles at least 45° apart; each 140–220 m long, straight or bending
//!   up to ±50° over its length (curved approaches; arms that are not opposite give curved
//!   paths through the junction), 1–4 lanes in and 1–3 out, lanes 2.8–3.75 m wide, 30–70 km/h;
//!   some divided by a 1–6 m median (each carriageway its own edge); dedicated or shared turn
//!   lanes, right to left in the order of the movements.
//! - **Control**: a fixed-time signal (70 %) whose program netconvert builds from the lanes —
//!   opposite arms together or each arm alone, cycles of 60–120 s, yellow 3–4 s, all-red 0–2 s,
//!   protected lefts where the lefts run faster than a drawn speed — or a priority junction
//!   (main road through), right before left, or an all-way stop.
//! - **People**: sidewalks and crosswalks on most nets, bicycle lanes on some.
//! - **Drivers** ([`population`]): per map, five car types, each with its own car-following
//!   model (Krauss, IDM or EIDM) and parameters (σ, τ, acceleration, deceleration, speed factor
//!   and its spread, impatience, the junction and lane-change models' parameters), beside vans,
//!   trucks, buses and motorcycles in a drawn mix, and two bicycle types.
//! - **Density**: the `default` preset's scale, log-uniform 0.3–3.5 (an empty junction to
//!   queues on every arm).
//!
//! A draw netconvert or the map builder refuses (a program whose links disagree, arms too
//! close for their lanes) is drawn again from the next sub-seed, up to [`ATTEMPTS`] times, so a
//! seed always names the same scenario.

use std::fmt::Write as _;
use std::path::Path;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

use super::Splits;
use super::init::{self, InitError, Options, Population};
use crate::sim::Sumo;

/// Draws of one seed tried before giving up.
pub const ATTEMPTS: u64 = 8;

/// The net's junction id.
const JUNCTION: &str = "J";

#[derive(Debug, thiserror::Error)]
pub enum GenerateError {
    #[error("seed {seed}: no draw of {ATTEMPTS} built; the last: {last}")]
    NoDraw { seed: u64, last: Box<InitError> },
    #[error(transparent)]
    Init(#[from] InitError),
}

/// Which movements a lane allows, from the right: right, straight, left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Use {
    pub right: bool,
    pub straight: bool,
    pub left: bool,
}

impl Use {
    fn letters(self) -> String {
        [(self.right, 'r'), (self.straight, 's'), (self.left, 'l')]
            .iter()
            .filter(|(on, _)| *on)
            .map(|(_, c)| *c)
            .collect()
    }
}

/// One arm of the junction.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    pub name: String,
    /// Direction from the junction out along the arm at the junction, degrees counter-clockwise
    /// from east.
    pub angle_deg: f64,
    /// Heading change along the arm beyond its first [`STRAIGHT_M`], degrees (a curved approach).
    pub bend_deg: f64,
    pub length_m: f64,
    /// The incoming lanes' movements, rightmost lane first.
    pub lanes_in: Vec<Use>,
    pub lanes_out: usize,
    pub lane_width_m: f64,
    pub kmh: f64,
    /// 0: undivided; else the median between the carriageways, m.
    pub median_m: f64,
    pub crosswalk: bool,
    /// SUMO's edge priority (a priority junction's main road has the higher).
    pub priority: u32,
}

/// How the junction is controlled.
#[derive(Debug, Clone, PartialEq)]
pub enum Control {
    /// A fixed-time program netconvert builds.
    Signal {
        /// netconvert's `tls.layout`: `opposites` (opposite arms together) or `incoming` (each
        /// arm alone).
        layout: &'static str,
        cycle_s: u32,
        yellow_s: u32,
        all_red_s: u32,
        /// Lefts from lanes faster than this (m/s) get a protected phase (`tls.minor-left.max-speed`).
        protected_left_above_mps: f64,
    },
    /// SUMO node type: `priority`, `right_before_left` or `allway_stop`.
    Unsignalised(&'static str),
}

/// Everything one seed draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub seed: u64,
    /// The junction's position (a net far from its origin now and then).
    pub centre: [f64; 2],
    pub arms: Vec<Arm>,
    pub control: Control,
    /// Sidewalk width, m; 0: no sidewalks (and no crosswalks).
    pub sidewalk_m: f64,
    pub bike_lanes: bool,
    /// The `default` density preset's scale.
    pub density: f64,
    pub population: Population,
}

/// Length of an arm kept straight beside the junction before it bends, m.
pub const STRAIGHT_M: f64 = 25.0;
/// Spacing of an arm's shape points, m.
const SHAPE_STEP_M: f64 = 10.0;

impl Design {
    /// The draw of `seed`'s `attempt`.
    pub fn draw(seed: u64, attempt: u64) -> Self {
        let mut rng = StdRng::seed_from_u64(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ attempt);
        let n = match rng.random::<f64>() {
            p if p < 0.3 => 3,
            p if p < 0.85 => 4,
            _ => 5,
        };
        let angles = arm_angles(&mut rng, n);
        let sidewalk_m = if rng.random::<f64>() < 0.8 {
            rng.random_range(1.5..3.0)
        } else {
            0.0
        };
        let mut arms: Vec<Arm> = angles
            .iter()
            .enumerate()
            .map(|(i, &a)| draw_arm(&mut rng, i, a, sidewalk_m > 0.0))
            .collect();
        let control = if rng.random::<f64>() < 0.7 {
            Control::Signal {
                layout: if rng.random::<f64>() < 0.65 {
                    "opposites"
                } else {
                    "incoming"
                },
                cycle_s: rng.random_range(60..=120),
                yellow_s: rng.random_range(3..=4),
                all_red_s: rng.random_range(0..=2),
                protected_left_above_mps: rng.random_range(6.0..20.0),
            }
        } else {
            Control::Unsignalised(match rng.random::<f64>() {
                p if p < 0.6 => "priority",
                p if p < 0.8 => "right_before_left",
                _ => "allway_stop",
            })
        };
        // The main road: the two arms closest to opposite, at a higher priority.
        let (a, b) = most_opposite(&arms);
        for (i, arm) in arms.iter_mut().enumerate() {
            arm.priority = if i == a || i == b { 3 } else { 1 };
        }
        for k in 0..arms.len() {
            let turns = turns(&arms, k);
            let lanes = arms[k].lanes_in.len();
            arms[k].lanes_in = lane_uses(&mut rng, lanes, turns.available());
        }
        let centre = if rng.random::<f64>() < 0.2 {
            [
                rng.random_range(-5000.0..5000.0),
                rng.random_range(-5000.0..5000.0),
            ]
        } else {
            [0.0, 0.0]
        };
        Self {
            seed,
            centre,
            arms,
            control,
            sidewalk_m,
            bike_lanes: sidewalk_m > 0.0 && rng.random::<f64>() < 0.2,
            density: (rng.random_range(0.3f64.ln()..3.5f64.ln())).exp(),
            population: population(&mut rng),
        }
    }

    /// The plain-XML sources of scenario `id` (`(file name, text)`; the netconvert
    /// configuration is `<id>.netccfg`).
    pub fn sources(&self, id: &str) -> Vec<(String, String)> {
        let header = format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Written by `maip scenario generate` \
             from seed {}: src/scenario/generate.rs says what a seed draws. -->\n",
            self.seed
        );
        let (nodes, edges, connections) = self.network();
        vec![
            (
                format!("{id}.nod.xml"),
                format!("{header}<nodes>\n{nodes}</nodes>\n"),
            ),
            (
                format!("{id}.edg.xml"),
                format!("{header}<edges>\n{edges}</edges>\n"),
            ),
            (
                format!("{id}.con.xml"),
                format!("{header}<connections>\n{connections}</connections>\n"),
            ),
            (format!("{id}.netccfg"), self.netccfg(id)),
        ]
    }

    /// The nodes, edges and connections (with crossings) as XML elements.
    fn network(&self) -> (String, String, String) {
        let [cx, cy] = self.centre;
        let (mut nodes, mut edges, mut cons) = (String::new(), String::new(), String::new());
        let (kind, tl) = match &self.control {
            Control::Signal { .. } => ("traffic_light", format!(" tl=\"{JUNCTION}\"")),
            Control::Unsignalised(kind) => (*kind, String::new()),
        };
        let _ = writeln!(
            nodes,
            "    <node id=\"{JUNCTION}\" x=\"{cx:.2}\" y=\"{cy:.2}\" type=\"{kind}\"{tl}/>"
        );
        // Lane 0 is the sidewalk where there is one, then the bicycle lane.
        let offset = usize::from(self.sidewalk_m > 0.0) + usize::from(self.bike_lanes);
        for arm in &self.arms {
            let line = centreline(arm, self.centre);
            let half = arm.median_m / 2.0;
            // Each carriageway's shape lies half the median to the right of the centreline as
            // it drives (0 for an undivided road: both on it, spread to their right by SUMO).
            let inbound: Vec<[f64; 2]> = shifted(&line, -half).into_iter().rev().collect();
            let outbound = shifted(&line, half);
            let end = *line.last().expect("an arm has points");
            let (from, to) = if arm.median_m > 0.0 {
                let a = inbound[0];
                let b = *outbound.last().expect("an arm has points");
                let _ = writeln!(
                    nodes,
                    "    <node id=\"{0}_in\" x=\"{1:.2}\" y=\"{2:.2}\" type=\"dead_end\"/>\n    \
                     <node id=\"{0}_out\" x=\"{3:.2}\" y=\"{4:.2}\" type=\"dead_end\"/>",
                    arm.name, a[0], a[1], b[0], b[1]
                );
                (format!("{}_in", arm.name), format!("{}_out", arm.name))
            } else {
                let _ = writeln!(
                    nodes,
                    "    <node id=\"{}\" x=\"{:.2}\" y=\"{:.2}\" type=\"dead_end\"/>",
                    arm.name, end[0], end[1]
                );
                (arm.name.clone(), arm.name.clone())
            };
            let people = match (self.sidewalk_m > 0.0, self.bike_lanes) {
                (false, _) => String::new(),
                (true, false) => format!(" sidewalkWidth=\"{:.2}\"", self.sidewalk_m),
                (true, true) => format!(
                    " sidewalkWidth=\"{:.2}\" bikeLaneWidth=\"1.50\"",
                    self.sidewalk_m
                ),
            };
            let common = format!(
                "speed=\"{:.2}\" width=\"{:.2}\" priority=\"{}\"{people}",
                arm.kmh / 3.6,
                arm.lane_width_m,
                arm.priority
            );
            let _ = writeln!(
                edges,
                "    <edge id=\"{0}2J\" from=\"{from}\" to=\"{JUNCTION}\" numLanes=\"{1}\" {common} \
                 shape=\"{2}\"/>\n    <edge id=\"J2{0}\" from=\"{JUNCTION}\" to=\"{to}\" \
                 numLanes=\"{3}\" {common} shape=\"{4}\"/>",
                arm.name,
                arm.lanes_in.len(),
                shape(&inbound),
                arm.lanes_out,
                shape(&outbound)
            );
        }
        for (i, arm) in self.arms.iter().enumerate() {
            let t = turns(&self.arms, i);
            let uses: Vec<String> = arm.lanes_in.iter().map(|u| u.letters()).collect();
            let _ = writeln!(
                cons,
                "    <!-- {}: lanes from the right {} (r right, s straight, l left) -->",
                arm.name,
                uses.join(" ")
            );
            let straight_lanes: Vec<usize> = (0..arm.lanes_in.len())
                .filter(|&k| arm.lanes_in[k].straight)
                .collect();
            let lefts: Vec<usize> = (0..arm.lanes_in.len())
                .filter(|&k| arm.lanes_in[k].left)
                .collect();
            for (k, u) in arm.lanes_in.iter().enumerate() {
                let mut to = Vec::new();
                if u.right {
                    // Right turns keep to the exits' right lanes.
                    to.extend(
                        t.right
                            .iter()
                            .map(|&j| (j, k.min(self.arms[j].lanes_out - 1))),
                    );
                }
                if u.straight {
                    let rank = straight_lanes.iter().position(|&s| s == k).unwrap_or(0);
                    to.extend(t.straight.iter().map(|&j| {
                        let out = self.arms[j].lanes_out;
                        let spare = out.saturating_sub(straight_lanes.len()) / 2;
                        (j, (rank + spare).min(out - 1))
                    }));
                }
                if u.left {
                    // Left turns keep to the exits' left lanes, the leftmost lane to the
                    // leftmost.
                    let from_left =
                        lefts.len() - 1 - lefts.iter().position(|&l| l == k).unwrap_or(0);
                    to.extend(t.left.iter().map(|&j| {
                        let out = self.arms[j].lanes_out;
                        (j, out - 1 - from_left.min(out - 1))
                    }));
                }
                for (j, lane) in to {
                    let _ = writeln!(
                        cons,
                        "    <connection from=\"{}2J\" to=\"J2{}\" fromLane=\"{}\" toLane=\"{}\"/>",
                        arm.name,
                        self.arms[j].name,
                        offset + k,
                        offset + lane
                    );
                }
            }
            if self.bike_lanes {
                for &j in t.straight.iter().chain(&t.right).chain(&t.left) {
                    let _ = writeln!(
                        cons,
                        "    <connection from=\"{0}2J\" to=\"J2{1}\" fromLane=\"1\" toLane=\"1\"/>",
                        arm.name, self.arms[j].name
                    );
                }
            }
        }
        if self.sidewalk_m > 0.0 {
            for arm in self.arms.iter().filter(|a| a.crosswalk) {
                let _ = writeln!(
                    cons,
                    "    <crossing node=\"{JUNCTION}\" edges=\"{0}2J J2{0}\" width=\"{1:.1}\"/>",
                    arm.name,
                    3.0 + arm.lanes_in.len().max(arm.lanes_out) as f64 * 0.25
                );
            }
        }
        (nodes, edges, cons)
    }

    /// `<id>.netccfg`: the sources, and the signal program's settings.
    fn netccfg(&self, id: &str) -> String {
        let tls = match &self.control {
            Control::Signal {
                layout,
                cycle_s,
                yellow_s,
                all_red_s,
                protected_left_above_mps,
            } => format!(
                "        <tls.layout value=\"{layout}\"/>\n        \
                 <tls.cycle.time value=\"{cycle_s}\"/>\n        \
                 <tls.yellow.time value=\"{yellow_s}\"/>\n        \
                 <tls.allred.time value=\"{all_red_s}\"/>\n        \
                 <tls.minor-left.max-speed value=\"{protected_left_above_mps:.2}\"/>\n"
            ),
            Control::Unsignalised(_) => String::new(),
        };
        init::netccfg(
            &format!(
                "Written by `maip scenario generate` from seed {}: netconvert -c {id}.netccfg builds\n     \
                 {id}.net.xml from the plain XML sources.",
                self.seed
            ),
            &format!(
                "        <node-files value=\"{id}.nod.xml\"/>\n        \
                 <edge-files value=\"{id}.edg.xml\"/>\n        \
                 <connection-files value=\"{id}.con.xml\"/>\n"
            ),
            &format!("{id}.net.xml"),
            &format!(
                "    <processing>\n        <no-turnarounds value=\"true\"/>\n        \
                 <walkingareas value=\"true\"/>\n        \
                 <offset.disable-normalization value=\"true\"/>\n{tls}    </processing>\n    \
                 <report>\n        <no-warnings value=\"true\"/>\n    </report>\n"
            ),
        )
    }
}

/// Writes the scenario directory `out` (which must not exist) of `seed`: the first of its
/// draws that netconvert and the map builder accept.
pub fn write(
    sumo: &Sumo,
    seed: u64,
    out: &Path,
    id: &str,
    seeds: Splits,
    command: &str,
) -> Result<(Design, init::Written), GenerateError> {
    let mut last = None;
    for attempt in 0..ATTEMPTS {
        let design = Design::draw(seed, attempt);
        let files = design.sources(id);
        let netccfg = format!("{id}.netccfg");
        let options = Options {
            id: id.to_owned(),
            junction: Some(JUNCTION.to_owned()),
            command: command.to_owned(),
            population: Some(design.population.clone()),
            density: design.density,
            seeds: seeds.clone(),
            ..Options::default()
        };
        let source = init::Source::Plain {
            sumo,
            files: &files,
            netccfg: &netccfg,
        };
        match init::write(source, out, &options) {
            Ok(w) => return Ok((design, w)),
            // The directory is there: not a draw's fault.
            Err(e @ (InitError::Exists(_) | InitError::Id { .. })) => return Err(e.into()),
            Err(e) => {
                tracing::debug!(seed, attempt, error = %e, "draw refused; drawing again");
                last = Some(e);
            }
        }
    }
    Err(GenerateError::NoDraw {
        seed,
        last: Box::new(last.expect("at least one attempt")),
    })
}

/// `n` arm angles (degrees, ascending from a random start), at least 45° apart.
fn arm_angles(rng: &mut StdRng, n: usize) -> Vec<f64> {
    let spread: f64 = rng.random_range(0.0..1.0);
    loop {
        let gaps: Vec<f64> = (0..n)
            .map(|_| 1.0 + spread * rng.random_range(-0.6..0.6))
            .collect();
        let sum: f64 = gaps.iter().sum();
        let gaps: Vec<f64> = gaps.iter().map(|g| g / sum * 360.0).collect();
        if gaps.iter().all(|&g| g >= 45.0) {
            let start: f64 = rng.random_range(0.0..360.0);
            let mut a = start;
            return gaps
                .iter()
                .map(|g| {
                    let here = a % 360.0;
                    a += g;
                    here
                })
                .collect();
        }
    }
}

fn draw_arm(rng: &mut StdRng, i: usize, angle_deg: f64, sidewalks: bool) -> Arm {
    let lanes_in = match rng.random::<f64>() {
        p if p < 0.35 => 1,
        p if p < 0.7 => 2,
        p if p < 0.9 => 3,
        _ => 4,
    };
    let lanes_out = rng.random_range(1..=lanes_in.clamp(1, 3));
    let kmh = [30.0, 40.0, 50.0, 50.0, 60.0, 70.0][rng.random_range(0..6)];
    Arm {
        name: ["A", "B", "C", "D", "E"][i].to_owned(),
        angle_deg,
        bend_deg: if rng.random::<f64>() < 0.4 {
            rng.random_range(-50.0..50.0)
        } else {
            0.0
        },
        length_m: rng.random_range(140.0..220.0),
        lanes_in: vec![Use::default(); lanes_in],
        lanes_out,
        lane_width_m: rng.random_range(2.8..3.75),
        kmh,
        median_m: if lanes_in + lanes_out >= 3 && rng.random::<f64>() < 0.25 {
            rng.random_range(1.0..6.0)
        } else {
            0.0
        },
        crosswalk: sidewalks && rng.random::<f64>() < 0.85,
        priority: 1,
    }
}

/// The other arms arm `i` reaches, by movement.
#[derive(Debug, Default)]
struct Turns {
    right: Vec<usize>,
    straight: Vec<usize>,
    left: Vec<usize>,
}

impl Turns {
    fn available(&self) -> Use {
        Use {
            right: !self.right.is_empty(),
            straight: !self.straight.is_empty(),
            left: !self.left.is_empty(),
        }
    }
}

/// Degrees into (-180, 180].
fn wrap_deg(a: f64) -> f64 {
    let a = a.rem_euclid(360.0);
    if a > 180.0 { a - 360.0 } else { a }
}

/// Arm `i`'s movements: an exit within 35° of straight on is straight, else left or right by
/// the side it turns to.
fn turns(arms: &[Arm], i: usize) -> Turns {
    let heading = arms[i].angle_deg + 180.0;
    let mut t = Turns::default();
    for (j, b) in arms.iter().enumerate().filter(|(j, _)| *j != i) {
        let turn = wrap_deg(b.angle_deg - heading);
        if turn.abs() <= 35.0 {
            t.straight.push(j);
        } else if turn > 0.0 {
            t.left.push(j);
        } else {
            t.right.push(j);
        }
    }
    t
}

/// The pair of arms whose directions are closest to opposite.
fn most_opposite(arms: &[Arm]) -> (usize, usize) {
    let mut best = (0, 1, f64::MAX);
    for i in 0..arms.len() {
        for j in i + 1..arms.len() {
            let off = (wrap_deg(arms[i].angle_deg - arms[j].angle_deg).abs() - 180.0).abs();
            if off < best.2 {
                best = (i, j, off);
            }
        }
    }
    (best.0, best.1)
}

/// The movements of `n` lanes, rightmost first, covering every movement in `avail`: each
/// movement its own lanes in order (right, straight, left) where there are enough, extra lanes
/// going straight on, and now and then a shared lane at a boundary.
fn lane_uses(rng: &mut StdRng, n: usize, avail: Use) -> Vec<Use> {
    let order: Vec<u8> = [(avail.right, 0u8), (avail.straight, 1), (avail.left, 2)]
        .iter()
        .filter(|(on, _)| *on)
        .map(|(_, m)| *m)
        .collect();
    let set = |u: &mut Use, m: u8| match m {
        0 => u.right = true,
        1 => u.straight = true,
        _ => u.left = true,
    };
    let mut lanes = vec![Use::default(); n];
    if n < order.len() {
        // Fewer lanes than movements: every lane goes straight on where it can, the outer
        // lanes also turn.
        for (k, lane) in lanes.iter_mut().enumerate() {
            for &m in &order {
                let fits = match m {
                    0 => k == 0,
                    2 => k == n - 1,
                    _ => true,
                };
                if fits {
                    set(lane, m);
                }
            }
        }
        return lanes;
    }
    // Lanes per movement: one each, the rest straight on (else to a random turn).
    let mut counts = vec![1usize; order.len()];
    for _ in order.len()..n {
        let m = match order.iter().position(|&m| m == 1) {
            Some(s) if rng.random::<f64>() < 0.75 => s,
            _ => rng.random_range(0..order.len()),
        };
        counts[m] += 1;
    }
    let mut k = 0;
    for (m, c) in order.iter().zip(&counts) {
        for _ in 0..*c {
            set(&mut lanes[k], *m);
            k += 1;
        }
    }
    // Shared lanes at the boundaries now and then: a straight lane that also turns.
    for k in 0..n.saturating_sub(1) {
        let (a, b) = (lanes[k], lanes[k + 1]);
        if a.right && !a.straight && b.straight && rng.random::<f64>() < 0.4 {
            lanes[k + 1].right = true;
        }
        if a.straight && b.left && !b.straight && rng.random::<f64>() < 0.35 {
            lanes[k].left = true;
        }
    }
    lanes
}

/// An arm's centreline from the junction out: straight for [`STRAIGHT_M`], then bending
/// evenly by its `bend_deg`.
fn centreline(arm: &Arm, [cx, cy]: [f64; 2]) -> Vec<[f64; 2]> {
    let steps = (arm.length_m / SHAPE_STEP_M).ceil() as usize;
    let ds = arm.length_m / steps as f64;
    let bend = arm.bend_deg.to_radians();
    let mut heading = arm.angle_deg.to_radians();
    let (mut x, mut y) = (cx, cy);
    let mut out = vec![[x, y]];
    for k in 0..steps {
        let s = k as f64 * ds;
        if s >= STRAIGHT_M {
            heading += bend * ds / (arm.length_m - STRAIGHT_M);
        }
        x += ds * heading.cos();
        y += ds * heading.sin();
        out.push([x, y]);
    }
    out
}

/// `line` moved `d` m to its right (negative: left), point by point along its local direction.
fn shifted(line: &[[f64; 2]], d: f64) -> Vec<[f64; 2]> {
    if d == 0.0 {
        return line.to_vec();
    }
    (0..line.len())
        .map(|k| {
            let (a, b) = (line[k.saturating_sub(1)], line[(k + 1).min(line.len() - 1)]);
            let h = (b[1] - a[1]).atan2(b[0] - a[0]);
            [line[k][0] + d * h.sin(), line[k][1] - d * h.cos()]
        })
        .collect()
}

fn shape(points: &[[f64; 2]]) -> String {
    points
        .iter()
        .map(|[x, y]| format!("{x:.2},{y:.2}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// One vehicle type's body and limits, before its driver is drawn.
struct Kind {
    id: String,
    class: &'static str,
    share: f64,
    length: f64,
    width: f64,
    accel: f64,
    decel: f64,
    max_speed: f64,
}

/// The vehicle, walker and bicycle types of one map: five car types of drawn car-following
/// models and parameters, vans, trucks, buses and motorcycles in a drawn mix.
pub fn population(rng: &mut StdRng) -> Population {
    let mut cars = String::from("    <vTypeDistribution id=\"cars\">\n");
    let heavy: f64 = rng.random_range(0.05..0.3);
    let shares = {
        let w: Vec<f64> = (0..4).map(|_| rng.random_range(0.1..1.0)).collect();
        let s: f64 = w.iter().sum();
        w.into_iter().map(|x| x / s * heavy).collect::<Vec<_>>()
    };
    let mut kinds: Vec<Kind> = (0..5)
        .map(|c| Kind {
            id: format!("car{c}"),
            class: "passenger",
            share: (1.0 - heavy) / 5.0,
            length: rng.random_range(3.6..5.2),
            width: rng.random_range(1.6..2.0),
            accel: rng.random_range(1.8..3.8),
            decel: rng.random_range(3.5..5.5),
            max_speed: 55.0,
        })
        .collect();
    // (id, class, length, width, accel, decel ranges, max speed m/s)
    let heavies = [
        (
            "van",
            "delivery",
            [5.5, 7.0],
            [2.0, 2.3],
            [1.4, 2.4],
            [3.5, 4.5],
            40.0,
        ),
        (
            "truck",
            "truck",
            [8.0, 12.0],
            [2.5, 2.5],
            [0.9, 1.5],
            [3.0, 4.0],
            25.0,
        ),
        (
            "bus",
            "bus",
            [11.0, 13.5],
            [2.55, 2.55],
            [1.0, 1.4],
            [3.0, 4.0],
            25.0,
        ),
        (
            "moto",
            "motorcycle",
            [1.9, 2.4],
            [0.8, 0.8],
            [3.0, 5.0],
            [5.0, 7.0],
            50.0,
        ),
    ];
    let mut range = |r: [f64; 2]| {
        if r[0] < r[1] {
            rng.random_range(r[0]..r[1])
        } else {
            r[0]
        }
    };
    for ((id, class, length, width, accel, decel, max_speed), share) in
        heavies.into_iter().zip(shares)
    {
        kinds.push(Kind {
            id: id.to_owned(),
            class,
            share,
            length: range(length),
            width: range(width),
            accel: range(accel),
            decel: range(decel),
            max_speed,
        });
    }
    for Kind {
        id,
        class,
        share,
        length,
        width,
        accel,
        decel,
        max_speed,
    } in kinds
    {
        let model = ["Krauss", "IDM", "EIDM"][rng.random_range(0..3)];
        let mean: f64 = rng.random_range(0.85..1.15);
        let dev: f64 = rng.random_range(0.03..0.15);
        let _ = writeln!(
            cars,
            "        <vType id=\"{id}\" probability=\"{share:.4}\" vClass=\"{class}\" \
             carFollowModel=\"{model}\" length=\"{length:.2}\" width=\"{width:.2}\" \
             maxSpeed=\"{max_speed:.1}\" accel=\"{accel:.2}\" decel=\"{decel:.2}\" \
             sigma=\"{sigma:.2}\" tau=\"{tau:.2}\" minGap=\"{gap:.2}\" \
             speedFactor=\"normc({mean:.2},{dev:.2},0.6,1.5)\" impatience=\"{imp:.2}\" \
             jmIgnoreFoeProb=\"{foe:.3}\" jmIgnoreFoeSpeed=\"{foe_speed:.1}\" \
             jmTimegapMinor=\"{gap_minor:.2}\" lcAssertive=\"{assertive:.2}\" \
             lcSpeedGain=\"{speed_gain:.2}\" lcCooperative=\"{coop:.2}\"/>",
            sigma = rng.random_range(0.0..0.7),
            tau = rng.random_range(0.7..1.8),
            gap = rng.random_range(1.2..3.5),
            imp = rng.random_range(0.0..0.8),
            foe = rng.random_range(0.0..0.08),
            foe_speed = rng.random_range(1.0..5.0),
            gap_minor = rng.random_range(1.0..5.0),
            assertive = rng.random_range(0.5..2.0),
            speed_gain = rng.random_range(0.5..2.0),
            coop = rng.random_range(0.5..1.0),
        );
    }
    cars.push_str("    </vTypeDistribution>\n");
    let walk = |rng: &mut StdRng| rng.random_range(0.8..1.0);
    let types = format!(
        "{cars}    <vTypeDistribution id=\"walkers\">\n        \
         <vType id=\"ped_slow\" probability=\"0.25\" vClass=\"pedestrian\" length=\"0.3\" \
         width=\"0.5\" speed=\"{:.2}\" speedFactor=\"normc(1.0,0.10,0.7,1.3)\"/>\n        \
         <vType id=\"ped_normal\" probability=\"0.55\" vClass=\"pedestrian\" length=\"0.3\" \
         width=\"0.5\" speed=\"{:.2}\" speedFactor=\"normc(1.0,0.10,0.7,1.3)\"/>\n        \
         <vType id=\"ped_fast\" probability=\"0.20\" vClass=\"pedestrian\" length=\"0.3\" \
         width=\"0.5\" speed=\"{:.2}\" speedFactor=\"normc(1.0,0.10,0.7,1.3)\"/>\n    \
         </vTypeDistribution>\n",
        walk(rng),
        walk(rng) + 0.4,
        walk(rng) + 0.9,
    );
    let bikes = format!(
        "    <vTypeDistribution id=\"bikes\">\n        \
         <vType id=\"bike_slow\" probability=\"0.5\" vClass=\"bicycle\" length=\"1.7\" \
         width=\"0.65\" maxSpeed=\"{:.2}\" speedFactor=\"normc(1.0,0.10,0.7,1.3)\"/>\n        \
         <vType id=\"bike_fast\" probability=\"0.5\" vClass=\"bicycle\" length=\"1.8\" \
         width=\"0.65\" maxSpeed=\"{:.2}\" speedFactor=\"normc(1.0,0.10,0.7,1.3)\"/>\n    \
         </vTypeDistribution>\n",
        rng.random_range(3.5..5.0),
        rng.random_range(5.5..7.5),
    );
    Population { types, bikes }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_seed_names_one_design_and_seeds_differ() {
        assert_eq!(Design::draw(7, 0), Design::draw(7, 0));
        assert_ne!(Design::draw(7, 0), Design::draw(8, 0));
        assert_ne!(Design::draw(7, 0), Design::draw(7, 1));
    }

    /// Over many seeds the draws cover what the module promises: 3 to 5 arms at least 45°
    /// apart, lanes 1–4 of 2.8–3.75 m, curved and divided arms, every control, and every
    /// incoming lane with a movement and every movement with a lane.
    #[test]
    fn draws_cover_the_promised_variety() {
        let designs: Vec<Design> = (0..300).map(|s| Design::draw(s, 0)).collect();
        let arms: Vec<&Arm> = designs.iter().flat_map(|d| &d.arms).collect();
        for n in 3..=5 {
            assert!(designs.iter().any(|d| d.arms.len() == n), "{n} arms");
        }
        for lanes in 1..=4 {
            assert!(
                arms.iter().any(|a| a.lanes_in.len() == lanes),
                "{lanes} lanes"
            );
        }
        assert!(arms.iter().any(|a| a.bend_deg.abs() > 20.0));
        assert!(arms.iter().any(|a| a.median_m > 0.0));
        assert!(arms.iter().all(|a| (2.8..3.75).contains(&a.lane_width_m)));
        let controls: std::collections::BTreeSet<String> = designs
            .iter()
            .map(|d| match &d.control {
                Control::Signal { layout, .. } => format!("signal {layout}"),
                Control::Unsignalised(k) => (*k).to_owned(),
            })
            .collect();
        assert_eq!(controls.len(), 5, "{controls:?}");
        for d in &designs {
            let mut angles: Vec<f64> = d.arms.iter().map(|a| a.angle_deg).collect();
            angles.sort_by(f64::total_cmp);
            for k in 0..angles.len() {
                let next = angles[(k + 1) % angles.len()]
                    + if k + 1 == angles.len() { 360.0 } else { 0.0 };
                assert!(next - angles[k] >= 44.9, "seed {}: {angles:?}", d.seed);
            }
            for (i, arm) in d.arms.iter().enumerate() {
                let avail = turns(&d.arms, i).available();
                let mut covered = Use::default();
                for u in &arm.lanes_in {
                    assert_ne!(
                        *u,
                        Use::default(),
                        "seed {}: a lane with no movement",
                        d.seed
                    );
                    covered.right |= u.right;
                    covered.straight |= u.straight;
                    covered.left |= u.left;
                    assert!(!u.right || avail.right, "seed {}", d.seed);
                    assert!(!u.straight || avail.straight, "seed {}", d.seed);
                    assert!(!u.left || avail.left, "seed {}", d.seed);
                }
                assert_eq!(
                    covered,
                    avail,
                    "seed {} arm {}: {:?}",
                    d.seed,
                    arm.name,
                    arm.lanes_in.iter().map(|u| u.letters()).collect::<Vec<_>>()
                );
            }
        }
    }
}
