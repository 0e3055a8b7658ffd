//! One simulation run → one [`Episode`]: SUMO is run with the recording outputs switched on,
//! then its files are read and merged into frames of the area of interest.

use std::collections::{BTreeMap, BTreeSet};
use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use super::fcd::{self, FcdStep};
use super::incidents::Incidents;
use super::routes::{self, Footprint};
use super::tls::{TlsStates, step_of};
use super::{SimError, Sumo};
use crate::map::{Net, SignalGroups};
use crate::scenario::Scenario;
use crate::scene::{
    DT, Episode, EpisodeMeta, Frame, Movement, Pedestrian, Vehicle, centre_from_front,
    yaw_from_sumo_angle,
};

/// What to simulate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordSettings {
    pub seed: u64,
    /// Recorded seconds, after the scenario's warm-up.
    pub duration_s: f64,
    /// Demand scale (SUMO's `--scale`).
    pub scale: f64,
}

/// Runs SUMO for `settings` on `scenario` and returns the recorded frames. SUMO writes into a
/// temporary directory that is removed afterwards.
pub fn record(
    sumo: &Sumo,
    scenario: &Scenario,
    settings: &RecordSettings,
) -> Result<Episode, SimError> {
    if !(settings.duration_s > 0.0 && settings.scale > 0.0) {
        return Err(SimError::Inconsistent(format!(
            "duration ({} s) and density scale ({}) must be positive",
            settings.duration_s, settings.scale
        )));
    }
    let net = Net::from_file(&scenario.net)?;
    let groups = SignalGroups::new(&net, &scenario.junction, &scenario.signal_groups)?;
    let work = tempfile::Builder::new()
        .prefix("maip-sim-")
        .tempdir()
        .map_err(SimError::io(Path::new("temporary directory")))?;
    let out = Outputs::new(work.path());
    run_sumo(sumo, scenario, settings, &out, groups.light())?;

    let vtypes = read_vtypes(scenario)?;
    let routes = routes::read_vehroutes("vehroute output", open(&out.routes)?)?;
    let mut incidents = Incidents::default();
    let log = std::fs::read_to_string(&out.log).map_err(SimError::io(&out.log))?;
    incidents.read_log(&log);
    incidents.read_collisions("collision output", open(&out.collisions)?, |id| {
        routes.contains_key(id)
    })?;
    let tls = match groups.is_empty() {
        true => None,
        false => Some(TlsStates::read(
            "tls output",
            open(&out.tls)?,
            groups.light().unwrap_or(&scenario.junction),
        )?),
    };

    let flagged = incidents.flagged();
    let junction = net.junctions.get(&scenario.junction).ok_or_else(|| {
        SimError::Inconsistent(format!("the net has no junction {}", scenario.junction))
    })?;
    let builder = FrameBuilder {
        scenario,
        aoi: (junction.x, junction.y, scenario.aoi_half_size_m),
        net: &net,
        groups: &groups,
        vtypes: &vtypes,
        routes: &routes,
        flagged: &flagged,
        tls: tls.as_ref(),
        movements: BTreeMap::new(),
    };
    let first = step_of(scenario.warmup_s);
    let count = (settings.duration_s / DT).round() as usize;
    let frames = builder.frames(&out.fcd, first, count)?;
    if frames.len() != count {
        return Err(SimError::Inconsistent(format!(
            "SUMO wrote {} recorded steps, expected {count}",
            frames.len()
        )));
    }
    // Only those that were ever inside the area matter to the episode.
    let mut flagged_vehicles: Vec<String> = flagged.into_iter().collect();
    flagged_vehicles.retain(|id| frames.iter().any(|f| f.vehicle(id).is_some()));
    Ok(Episode {
        meta: EpisodeMeta {
            scenario: scenario.id.clone(),
            seed: settings.seed,
            scale: settings.scale,
            warmup_s: scenario.warmup_s,
            duration_s: settings.duration_s,
            dt: DT,
            sumo_version: sumo.version().to_owned(),
            flagged_vehicles,
            teleports: incidents.teleported.len(),
            collisions: incidents.collisions,
        },
        frames,
    })
}

/// The files SUMO writes for one run.
struct Outputs {
    fcd: std::path::PathBuf,
    routes: std::path::PathBuf,
    collisions: std::path::PathBuf,
    tls: std::path::PathBuf,
    additional: std::path::PathBuf,
    log: std::path::PathBuf,
}

impl Outputs {
    fn new(dir: &Path) -> Self {
        Self {
            fcd: dir.join("fcd.xml"),
            routes: dir.join("vehroutes.xml"),
            collisions: dir.join("collisions.xml"),
            tls: dir.join("tls.xml"),
            additional: dir.join("record.add.xml"),
            log: dir.join("sumo.log"),
        }
    }
}

fn open(path: &Path) -> Result<BufReader<File>, SimError> {
    Ok(BufReader::with_capacity(
        1 << 16,
        File::open(path).map_err(SimError::io(path))?,
    ))
}

fn run_sumo(
    sumo: &Sumo,
    scenario: &Scenario,
    settings: &RecordSettings,
    out: &Outputs,
    light: Option<&str>,
) -> Result<(), SimError> {
    // Per-step signal states come from an additional file; SUMO has no option for them.
    let dest = out.tls.display().to_string();
    let event = match light {
        Some(tl) => format!(
            "    <timedEvent type=\"SaveTLSStates\" source=\"{}\" dest=\"{}\"/>\n",
            quick_xml::escape::escape(tl),
            quick_xml::escape::escape(dest.as_str())
        ),
        None => String::new(),
    };
    let additional = format!("<additional>\n{event}</additional>\n");
    std::fs::write(&out.additional, additional).map_err(SimError::io(&out.additional))?;
    let end = scenario.warmup_s + settings.duration_s + DT;
    let mut cmd = sumo.command("sumo");
    cmd.current_dir(&scenario.dir)
        .arg("-c")
        .arg(&scenario.sumocfg)
        .args(["--seed", &settings.seed.to_string()])
        .args(["--begin", "0", "--end", &format!("{end:.1}")])
        .args(["--step-length", &DT.to_string()])
        .args(["--scale", &settings.scale.to_string()])
        .arg("--fcd-output")
        .arg(&out.fcd)
        .args(["--fcd-output.acceleration", "true"])
        .arg("--vehroute-output")
        .arg(&out.routes)
        .args(["--vehroute-output.write-unfinished", "true"])
        .arg("--collision-output")
        .arg(&out.collisions)
        .arg("--additional-files")
        .arg(&out.additional)
        .arg("--log")
        .arg(&out.log)
        .args(["--precision", "3"]);
    sumo.run("sumo", &mut cmd)
}

fn read_vtypes(scenario: &Scenario) -> Result<BTreeMap<String, Option<Footprint>>, SimError> {
    let files = routes::sumocfg_route_files("sumocfg", open(&scenario.sumocfg)?)?;
    let mut all = BTreeMap::new();
    for f in files {
        let path = scenario.dir.join(&f);
        all.extend(routes::read_vtypes(&f, open(&path)?)?);
    }
    Ok(all)
}

struct FrameBuilder<'a> {
    scenario: &'a Scenario,
    /// Centre and half-size of the area of interest, m.
    aoi: (f64, f64, f64),
    net: &'a Net,
    groups: &'a SignalGroups,
    vtypes: &'a BTreeMap<String, Option<Footprint>>,
    routes: &'a BTreeMap<String, Vec<String>>,
    flagged: &'a BTreeSet<String>,
    /// Per-step signal states; `None` for an unsignalised junction.
    tls: Option<&'a TlsStates>,
    /// Movement per vehicle, computed once from its route.
    movements: BTreeMap<String, Option<Movement>>,
}

impl FrameBuilder<'_> {
    fn frames(
        mut self,
        fcd_path: &Path,
        first: usize,
        count: usize,
    ) -> Result<Vec<Frame>, SimError> {
        let mut frames = Vec::with_capacity(count);
        fcd::read("fcd output", open(fcd_path)?, |step| {
            let s = step_of(step.time);
            if s >= first && s < first + count {
                frames.push(self.frame(s, step)?);
            }
            Ok(())
        })?;
        Ok(frames)
    }

    fn frame(&mut self, step: usize, raw: FcdStep) -> Result<Frame, SimError> {
        let (cx, cy, half) = self.aoi;
        let inside = |x: f64, y: f64| (x - cx).abs() <= half && (y - cy).abs() <= half;

        let mut vehicles = Vec::new();
        let mut cyclists = Vec::new();
        for v in raw.vehicles {
            let fp = self
                .vtypes
                .get(&v.type_id)
                .copied()
                .flatten()
                .ok_or_else(|| {
                    SimError::Inconsistent(format!(
                        "vehicle type {:?} has no length and width in the demand",
                        v.type_id
                    ))
                })?;
            let yaw = yaw_from_sumo_angle(v.angle);
            let (x, y) = centre_from_front(v.x, v.y, yaw, fp.length);
            if !inside(x, y) {
                continue;
            }
            if fp.bicycle {
                let edge = v.lane.rsplit_once('_').map_or(v.lane.as_str(), |(e, _)| e);
                cyclists.push(Pedestrian {
                    edge: edge.to_owned(),
                    id: v.id,
                    x: round(x, 1e4),
                    y: round(y, 1e4),
                });
                continue;
            }
            let movement = self.movement(&v.id)?;
            vehicles.push(Vehicle {
                flagged: self.flagged.contains(&v.id),
                id: v.id,
                x: round(x, 1e4),
                y: round(y, 1e4),
                yaw: round_yaw(yaw),
                speed: v.speed,
                accel: v.accel,
                length: fp.length,
                width: fp.width,
                lane: v.lane,
                lane_pos: v.pos,
                movement,
            });
        }
        vehicles.sort_by(|a, b| a.id.cmp(&b.id));
        let mut pedestrians: Vec<Pedestrian> = raw
            .persons
            .into_iter()
            .filter(|p| inside(p.x, p.y))
            .map(|p| Pedestrian {
                id: p.id,
                x: p.x,
                y: p.y,
                edge: p.edge,
            })
            .chain(cyclists)
            .collect();
        pedestrians.sort_by(|a, b| a.id.cmp(&b.id));
        let signals = match self.tls {
            None => BTreeMap::new(),
            Some(tls) => {
                let state = tls.at(step).ok_or_else(|| {
                    SimError::Inconsistent(format!("no traffic-light state for step {step}"))
                })?;
                self.groups.colours(state)?
            }
        };
        Ok(Frame {
            step: step as u32,
            time: round(step as f64 * DT, 1e3),
            vehicles,
            pedestrians,
            signals,
        })
    }

    /// The movement of the vehicle's route through the scenario's junction: `None` where the
    /// route does not pass through it (traffic of a side road or a driveway in the area, a trip
    /// that ends before the junction) or turns back there (a U-turn).
    fn movement(&mut self, id: &str) -> Result<Option<Movement>, SimError> {
        if let Some(m) = self.movements.get(id) {
            return Ok(*m);
        }
        let route = self.routes.get(id).ok_or_else(|| {
            SimError::Inconsistent(format!("vehicle {id} is missing from the route output"))
        })?;
        let m = route
            .windows(2)
            .find(|w| {
                self.net.edges.get(&w[0]).and_then(|e| e.to.as_deref())
                    == Some(self.scenario.junction.as_str())
            })
            .and_then(|w| self.net.movement(&w[0], &w[1]));
        self.movements.insert(id.to_owned(), m);
        Ok(m)
    }
}

fn round(v: f64, scale: f64) -> f64 {
    (v * scale).round() / scale
}

/// Yaw rounded to 1e-6 rad, still in (-π, π] (rounding can push it just past π).
fn round_yaw(yaw: f64) -> f64 {
    let r = round(yaw, 1e6);
    if r > std::f64::consts::PI {
        round(r - 2.0 * std::f64::consts::PI, 1e6)
    } else {
        r
    }
}
