//! `maip scenario init`: a scenario directory around a junction one has a map of — a SUMO net
//! or an OpenStreetMap extract — so traffic can be recorded there and a model scored before it
//! is trusted.
//!
//! Writes `<id>.net.xml` (the net as given, inflated if gzipped; or netconvert's from the extract,
//! which is kept as `<id>.osm` with `<id>.netccfg`), `<id>.rou.xml` (the
//! [`demand`] at the junction, with the family's vehicle and pedestrian types),
//! `<id>.sumocfg` (the family's simulation settings) and `scenario.toml` (`netccfg` only where
//! the net has sources). Everything is written into a temporary directory beside `out`, checked
//! — the scenario loads and its map builds as a server would build it — flushed to disk and
//! renamed into place, so a refusal or a crash leaves nothing half-written.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Read as _;

use std::path::{Path, PathBuf};

use super::demand::{self, Demand, DemandError};
use super::{Scenario, ScenarioError, Splits};
use crate::map::{self, MapError, Net, signal_names};
use crate::sim::{SimError, Sumo};

/// The family's vehicle and pedestrian types (`scripts/gen-scenarios.py`'s `CARS`, which a test
/// holds this to): the mix the shipped models were trained on.
pub const TYPES: &str = r#"    <vTypeDistribution id="cars">
        <vType id="compact"  probability="0.30" vClass="passenger" length="3.8" width="1.7" accel="2.9" decel="4.8" minGap="2.0" tau="1.0" speedFactor="normc(1.00,0.08,0.8,1.2)" impatience="0.2" jmTimegapMinor="3.0"/>
        <vType id="sedan"    probability="0.30" vClass="passenger" length="4.7" width="1.8" accel="2.6" decel="4.5" minGap="2.5" tau="1.1" speedFactor="normc(1.00,0.10,0.8,1.2)" impatience="0.1" jmTimegapMinor="3.5"/>
        <vType id="suv"      probability="0.15" vClass="passenger" length="5.0" width="2.0" accel="2.2" decel="4.2" minGap="2.5" tau="1.3" speedFactor="normc(0.95,0.08,0.8,1.2)" impatience="0.0" jmTimegapMinor="4.0"/>
        <vType id="sporty"   probability="0.10" vClass="passenger" length="4.4" width="1.8" accel="3.6" decel="5.5" minGap="1.5" tau="0.8" speedFactor="normc(1.10,0.08,0.9,1.3)" impatience="0.6" jmTimegapMinor="2.5"/>
        <vType id="cautious" probability="0.10" vClass="passenger" length="4.5" width="1.8" accel="1.8" decel="3.8" minGap="3.0" tau="1.6" speedFactor="normc(0.85,0.06,0.7,1.0)" impatience="0.0" jmTimegapMinor="5.0"/>
        <vType id="van"      probability="0.05" vClass="delivery"  length="6.5" width="2.1" accel="1.6" decel="4.0" minGap="2.5" tau="1.4" speedFactor="normc(0.90,0.06,0.75,1.05)" impatience="0.1" jmTimegapMinor="4.5"/>
    </vTypeDistribution>
    <vTypeDistribution id="walkers">
        <vType id="ped_slow"   probability="0.25" vClass="pedestrian" length="0.3" width="0.5" speed="0.9" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_normal" probability="0.55" vClass="pedestrian" length="0.3" width="0.5" speed="1.3" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_fast"   probability="0.20" vClass="pedestrian" length="0.3" width="0.5" speed="1.8" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
    </vTypeDistribution>
"#;

/// The family's bicycle types (`scripts/gen-scenarios.py`'s `BIKES`, which a test holds this
/// to), written where there are bicycle flows.
pub const BIKES: &str = r#"    <vTypeDistribution id="bikes">
        <vType id="bike_slow" probability="0.5" vClass="bicycle" length="1.7" width="0.65" maxSpeed="4.5" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="bike_fast" probability="0.5" vClass="bicycle" length="1.8" width="0.65" maxSpeed="6.5" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
    </vTypeDistribution>
"#;

/// A net or an extract larger than this is refused (a district's net is a few MB; the
/// server's limit is 16 MiB).
pub const MAX_NET_BYTES: u64 = 256 << 20;

#[derive(Debug, thiserror::Error)]
pub enum InitError {
    #[error("scenario id {id:?} {why}")]
    Id { id: String, why: String },
    #[error("{0} exists: give a directory that does not")]
    Exists(PathBuf),
    #[error("cannot read {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("{path} is larger than {MAX_NET_BYTES} bytes (inflated)")]
    TooLarge { path: String },
    #[error("the net {path} is not UTF-8 text: {source}")]
    NotText {
        path: String,
        source: std::string::FromUtf8Error,
    },
    #[error("cannot write {path}: {source}")]
    Write {
        path: String,
        source: std::io::Error,
    },
    #[error(transparent)]
    Map(#[from] MapError),
    #[error(transparent)]
    Demand(#[from] DemandError),
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    #[error(transparent)]
    Sim(#[from] SimError),
}

/// What to write.
#[derive(Debug, Clone)]
pub struct Options {
    /// The scenario's id: its files' stem and the map id it is served under.
    pub id: String,
    /// The junction the area is centred on; `None`: [`demand::default_junction`].
    pub junction: Option<String>,
    /// Half the side of the area of interest, m.
    pub area_half_size_m: f64,
    /// The command line, for the files' headers.
    pub command: String,
    /// The vehicle, walker and bicycle types; `None`: the family's ([`TYPES`], [`BIKES`]).
    pub population: Option<Population>,
    /// The `default` density preset's scale (`dense` is three times it).
    pub density: f64,
    /// The seeds of each split and the recorded seconds per episode.
    pub seeds: Splits,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            id: String::new(),
            junction: None,
            area_half_size_m: 50.0,
            command: String::new(),
            population: None,
            density: 1.0,
            seeds: Splits::default(),
        }
    }
}

/// The `<vTypeDistribution>`s a scenario's demand draws from: `cars` and `walkers` in `types`,
/// `bikes` in `bikes` (written only where there are bicycle flows).
#[derive(Debug, Clone, PartialEq)]
pub struct Population {
    pub types: String,
    pub bikes: String,
}

/// What was written.
#[derive(Debug)]
pub struct Written {
    pub scenario: Scenario,
    pub demand: Demand,
    /// The map's signal groups, as `scenario.toml` names them (empty for an unsignalised
    /// junction).
    pub signal_groups: Vec<String>,
}

/// Where the net comes from.
#[derive(Debug, Clone, Copy)]
pub enum Source<'a> {
    /// A SUMO net as it is (`.net.xml`, or gzipped); copied in.
    Net(&'a Path),
    /// An OpenStreetMap extract (`.osm`, or gzipped), copied in with a netconvert
    /// configuration of [`OSM_OPTIONS`]; netconvert builds the net from them, so the scenario
    /// has sources (`maip build-net` rebuilds it).
    Osm { sumo: &'a Sumo, osm: &'a Path },
    /// SUMO plain-XML sources (`(file name, text)`, with the netconvert configuration
    /// `netccfg` among them), from which netconvert builds the net (`maip scenario generate`).
    Plain {
        sumo: &'a Sumo,
        files: &'a [(String, String)],
        netccfg: &'a str,
    },
}

/// Writes the scenario directory `out` (which must not exist) around the net of `source`.
pub fn write(source: Source<'_>, out: &Path, options: &Options) -> Result<Written, InitError> {
    map::check_id(&options.id).map_err(|why| InitError::Id {
        id: options.id.clone(),
        why,
    })?;
    if out.exists() {
        return Err(InitError::Exists(out.to_owned()));
    }
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_owned(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|source| write_error(&parent, source))?;
    // Dropped (and removed) on every early return below.
    let staging = tempfile::Builder::new()
        .prefix(".maip-scenario-")
        .tempdir_in(&parent)
        .map_err(|source| write_error(&parent, source))?;
    let id = &options.id;
    let net_file = staging.path().join(format!("{id}.net.xml"));
    let (text, netccfg, given) = match source {
        Source::Net(net) => {
            let text = read_net(net)?;
            put(&net_file, &text)?;
            (text, None, net)
        }
        Source::Osm { sumo, osm } => {
            let bytes = read_bounded(osm)?;
            // netconvert reads gzipped input as it is; the name says which it is.
            let name = if bytes.starts_with(&GZIP) {
                format!("{id}.osm.gz")
            } else {
                format!("{id}.osm")
            };
            put(&staging.path().join(&name), &bytes)?;
            let cfg = format!("{id}.netccfg");
            let netccfg = staging.path().join(&cfg);
            put(&netccfg, osm_netccfg(&name, &format!("{id}.net.xml")))?;
            sumo.build_net(&netccfg, &net_file)?;
            let text = read_net(&net_file)?;
            (text, Some(cfg), osm)
        }
        Source::Plain {
            sumo,
            files,
            netccfg,
        } => {
            for (name, body) in files {
                put(&staging.path().join(name), body.as_bytes())?;
            }
            sumo.build_net(&staging.path().join(netccfg), &net_file)?;
            let text = read_net(&net_file)?;
            (text, Some(netccfg.to_owned()), Path::new(netccfg))
        }
    };
    let parsed = Net::from_xml(&text).map_err(|e| {
        let named = match e {
            map::net::NetError::Xml { source, .. } => map::net::NetError::Xml {
                path: given.display().to_string(),
                source,
            },
            other => other,
        };
        InitError::Map(named.into())
    })?;
    let junction = match &options.junction {
        Some(j) => demand::find_junction(&parsed, j)?,
        None => demand::default_junction(&parsed)?,
    };
    let demand = demand::at_junction(&parsed, &junction, options.area_half_size_m)?;
    // The map as a server builds it: refuses an area without vehicle lanes, a program whose
    // links disagree, and the like, before anything is put in place.
    let (groups, _) = map::build(
        id,
        &parsed,
        &map::Source {
            junction: &junction,
            names: &Default::default(),
            area_half_size_m: options.area_half_size_m,
        },
        map::DEFAULT_RESOLUTION,
    )?;
    // Names a client can read (`N.slr+S.slr`, not an OSM net's way ids); checked to give the
    // same groups, else empty and the derived names stay.
    let names = signal_names::by_compass(&parsed, &junction, &groups);
    let files = [
        (
            format!("{id}.rou.xml"),
            routes(&demand, options.population.as_ref()),
        ),
        (format!("{id}.sumocfg"), sumocfg(id)),
        (
            "scenario.toml".to_owned(),
            scenario_toml(
                id,
                &junction,
                netccfg.as_deref(),
                !groups.is_empty(),
                &names,
                options,
                given,
            ),
        ),
    ];
    for (name, body) in &files {
        put(&staging.path().join(name), body.as_bytes())?;
    }
    // It loads as a scenario (its own checks) before it is put in place, and is on disk
    // before the rename makes it visible: a crash leaves no directory or a whole one.
    Scenario::load(staging.path())?;
    sync_dir(staging.path())?;
    let staged = staging.keep();
    if let Err(source) = std::fs::rename(&staged, out) {
        let _ = std::fs::remove_dir_all(&staged);
        return Err(write_error(out, source));
    }
    sync_dir(&parent)?;
    Ok(Written {
        scenario: Scenario::load(out)?,
        demand,
        signal_groups: match names.is_empty() {
            true => groups.ids().map(str::to_owned).collect(),
            false => names.into_keys().collect(),
        },
    })
}

const GZIP: [u8; 2] = [0x1f, 0x8b];

/// Writes a file and flushes it to disk.
fn put(path: &Path, body: impl AsRef<[u8]>) -> Result<(), InitError> {
    crate::durable::write_synced(path, body.as_ref()).map_err(|source| write_error(path, source))
}

/// Flushes a directory's entries to disk.
fn sync_dir(dir: &Path) -> Result<(), InitError> {
    crate::durable::sync_dir(dir).map_err(|source| write_error(dir, source))
}

fn write_error(path: &Path, source: std::io::Error) -> InitError {
    InitError::Write {
        path: path.display().to_string(),
        source,
    }
}

/// A file's bytes, at most [`MAX_NET_BYTES`].
fn read_bounded(path: &Path) -> Result<Vec<u8>, InitError> {
    let file = std::fs::File::open(path).map_err(|source| read_error(path, source))?;
    let mut bytes = Vec::new();
    file.take(MAX_NET_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|source| read_error(path, source))?;
    if bytes.len() as u64 > MAX_NET_BYTES {
        return Err(InitError::TooLarge {
            path: path.display().to_string(),
        });
    }
    Ok(bytes)
}

fn read_error(path: &Path, source: std::io::Error) -> InitError {
    InitError::Read {
        path: path.display().to_string(),
        source,
    }
}

/// A net file's text: gzip inflated (by its magic number), at most [`MAX_NET_BYTES`] either way.
pub fn read_net(path: &Path) -> Result<String, InitError> {
    net_text(read_bounded(path)?, path)
}

/// A net's text from its bytes as `path` held them: gzip inflated (by its magic number), at
/// most [`MAX_NET_BYTES`].
pub fn net_text(mut bytes: Vec<u8>, path: &Path) -> Result<String, InitError> {
    if bytes.starts_with(&GZIP) {
        let mut inflated = Vec::new();
        flate2::read::GzDecoder::new(bytes.as_slice())
            .take(MAX_NET_BYTES + 1)
            .read_to_end(&mut inflated)
            .map_err(|source| read_error(path, source))?;
        if inflated.len() as u64 > MAX_NET_BYTES {
            return Err(InitError::TooLarge {
                path: path.display().to_string(),
            });
        }
        bytes = inflated;
    }
    String::from_utf8(bytes).map_err(|source| InitError::NotText {
        path: path.display().to_string(),
        source,
    })
}

/// XML-escapes an attribute value (edge ids from OSM may hold anything but `"` and `<`).
fn attr(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `--` is not allowed inside an XML comment (`---` needs two passes).
fn comment(s: &str) -> String {
    let mut out = s.to_owned();
    while out.contains("--") {
        out = out.replace("--", "- -");
    }
    out
}

/// `<id>.rou.xml`: one flow per movement (the junction's, then the side streets'), one per
/// bicycle movement, two walker flows per crosswalk.
fn routes(d: &Demand, population: Option<&Population>) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<!-- Written by `maip scenario init` (its command in scenario.toml): Poisson demand over\n     \
         every movement at junction {} (cars, and bicycles where they may ride) and over its\n     \
         crosswalks, and over the movements of the area's other junctions that no flow through\n     \
         it takes\n     \
         (src/scenario/demand.rs gives the rates; maip simulate's density scale multiplies\n     \
         them). Flows are named approach__exit (bicycles' bike_approach__exit). -->",
        comment(&d.junction)
    );
    out.push_str("<routes>\n");
    out.push_str(population.map_or(TYPES, |p| &p.types));
    if !d.bicycles.is_empty() {
        out.push_str(population.map_or(BIKES, |p| &p.bikes));
    }
    for f in &d.flows {
        let at = if f.junction == d.junction {
            String::new()
        } else {
            format!(" at junction {}", comment(&f.junction))
        };
        let about = format!("{}{at}, {:.1} veh/h", f.turn.name(), f.per_hour);
        flow(&mut out, f, &about, "", "cars", " departPos=\"base\"");
    }
    for f in &d.bicycles {
        let about = format!("bicycles {}, {:.1} /h", f.turn.name(), f.per_hour);
        flow(&mut out, f, &about, "bike_", "bikes", "");
    }
    for (i, w) in d.walks.iter().enumerate() {
        let _ = writeln!(
            out,
            "    <personFlow id=\"walk{i}_{}\" type=\"walkers\" begin=\"0\" end=\"1e6\" \
             period=\"exp({:.6})\" departPos=\"{:.2}\"><walk from=\"{}\" to=\"{}\" \
             arrivalPos=\"{:.2}\"/></personFlow>",
            attr(&w.crossing.replace(':', "").replace('+', "-")),
            w.per_hour / 3600.0,
            w.from_pos,
            attr(&w.from),
            attr(&w.to),
            w.to_pos
        );
    }
    out.push_str("</routes>\n");
    out
}

/// One `<flow>` of `types` over `f`'s route, named `<prefix>approach__exit`, after a comment.
fn flow(out: &mut String, f: &demand::Flow, about: &str, prefix: &str, types: &str, depart: &str) {
    let _ = writeln!(
        out,
        "    <!-- {about} -->\n    <flow id=\"{}\" type=\"{types}\" begin=\"0\" end=\"1e6\" \
         period=\"exp({:.6})\" departLane=\"best\" departSpeed=\"max\"{depart}>\
         <route edges=\"{}\"/></flow>",
        attr(&format!("{prefix}{}__{}", f.approach, f.exit)),
        f.per_hour / 3600.0,
        attr(&f.route.join(" "))
    );
}

/// `<id>.sumocfg`: the family's settings (`scripts/gen-scenarios.py`'s, which a test holds
/// this to).
pub(crate) fn sumocfg(id: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- The scenario's simulation settings. `maip simulate` adds the seed, duration, density scale
     and the output files on the command line. -->
<configuration>
    <input>
        <net-file value="{id}.net.xml"/>
        <route-files value="{id}.rou.xml"/>
    </input>
    <time>
        <step-length value="0.2"/>
    </time>
    <processing>
        <collision.check-junctions value="true"/>
        <collision.action value="warn"/>
        <time-to-teleport value="120"/>
        <pedestrian.model value="striping"/>
    </processing>
    <report>
        <no-step-log value="true"/>
        <duration-log.disable value="true"/>
    </report>
</configuration>
"#
    )
}

/// TOML's basic string.
fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

fn scenario_toml(
    id: &str,
    junction: &str,
    netccfg: Option<&str>,
    signalised: bool,
    names: &BTreeMap<String, Vec<String>>,
    options: &Options,
    given: &Path,
) -> String {
    let (about_groups, groups) = if !signalised {
        (
            "# The junction has no traffic light, so the map has no signal groups.",
            String::new(),
        )
    } else if names.is_empty() {
        (
            "# Signal groups are derived from the program (src/map/signals.rs); name them in a\n\
             # [signal_groups] table.",
            String::new(),
        )
    } else {
        let mut table = String::from("\n[signal_groups]\n");
        for (name, entries) in names {
            let entries: Vec<String> = entries.iter().map(|e| toml_string(e)).collect();
            let _ = writeln!(table, "{} = [{}]", toml_string(name), entries.join(", "));
        }
        (
            "# Signal groups are derived from the program (src/map/signals.rs), named below by the\n\
             # compass points their approaches come from and their movements (\"N.sl\": from the\n\
             # north, straight and left; src/map/signal_names.rs). Rename them at will: a name\n\
             # lists the group's incoming edges, or `edge:s|l|r` where the edge has others.",
            table,
        )
    };
    let sources = match netccfg {
        Some(cfg) => format!(
            "# `maip build-net --scenario <this directory>` rebuilds the net from the extract.\n\
             netccfg = {}\n",
            toml_string(cfg)
        ),
        None => String::new(),
    };
    format!(
        "# Written by `{command}`, from {given}.\n\
         {about_groups}\n\
         # Seeds: every split needs one; the test seeds are what `maip eval` scores.\n\
         id = {id}\n\
         sumocfg = {sumocfg}\n\
         {sources}\
         net = {netfile}\n\
         junction = {junction}\n\
         aoi_half_size_m = {area:?}\n\
         warmup_s = 120.0\n\
         \n\
         [density]\n\
         default = {default:?}\n\
         dense = {dense:?}\n\
         \n\
         [splits]\n\
         episode_s = {episode:?}\n\
         train = {train:?}\n\
         validation = {validation:?}\n\
         test = {test:?}\n\
         {groups}",
        command = options.command.replace('\n', " "),
        given = given.display().to_string().replace('\n', " "),
        id = toml_string(id),
        sumocfg = toml_string(&format!("{id}.sumocfg")),
        netfile = toml_string(&format!("{id}.net.xml")),
        junction = toml_string(junction),
        area = options.area_half_size_m,
        default = options.density,
        dense = options.density * 3.0,
        episode = options.seeds.episode_s,
        train = options.seeds.train,
        validation = options.seeds.validation,
        test = options.seeds.test,
    )
}

/// netconvert's options for an OpenStreetMap extract (docs/service.md, "A map from
/// OpenStreetMap", says what each is for; `docs/examples/osm/osm.netccfg` is this, and a test
/// holds the two equal).
pub const OSM_OPTIONS: &str = r#"    <processing>
        <geometry.remove value="true"/>
        <!-- The projected frame (UTM) kept: scenes in the coordinates a city's GIS gives. -->
        <offset.disable-normalization value="true"/>
    </processing>
    <tls_building>
        <tls.guess-signals value="true"/>
    </tls_building>
    <junctions>
        <junctions.join value="true"/>
    </junctions>
    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>
"#;

/// A netconvert configuration building `net` from the extract `osm` with [`OSM_OPTIONS`].
fn osm_netccfg(osm: &str, net: &str) -> String {
    let (osm, net) = (attr(osm), attr(net));
    netccfg(
        &format!(
            "Written by `maip scenario init`: netconvert -c this file builds {net} from the\n     \
             OpenStreetMap extract {osm}."
        ),
        &format!("        <osm-files value=\"{osm}\"/>\n"),
        &net,
        OSM_OPTIONS,
    )
}

/// A netconvert configuration: the header comment's text `about`, the `<input>` elements
/// (indented, one per line), the net it writes, and the option sections after them.
pub(super) fn netccfg(about: &str, input: &str, net: &str, options: &str) -> String {
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- {about} -->\n<netconvertConfiguration>\n    \
         <input>\n{input}    </input>\n    \
         <output>\n        <output-file value=\"{net}\"/>\n    </output>\n\
         {options}</netconvertConfiguration>\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name)
            .join(format!("{name}.net.xml"))
    }

    fn options(id: &str) -> Options {
        Options {
            id: id.into(),
            junction: None,
            area_half_size_m: 50.0,
            command: "maip scenario init --test".into(),
            ..Options::default()
        }
    }

    #[test]
    fn writes_a_scenario_that_loads_with_the_same_map() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("mine");
        let w = write(Source::Net(&shipped("t-junction")), &out, &options("mine")).unwrap();
        assert_eq!(w.scenario.id, "mine");
        assert_eq!(w.scenario.junction, "J");
        assert!(w.scenario.netccfg.is_none());
        assert_eq!(
            std::fs::read(&w.scenario.net).unwrap(),
            std::fs::read(shipped("t-junction")).unwrap()
        );
        // The same map as the shipped scenario's: the same groups — named by compass, where
        // the shipped net's edge ids name the arms by hand (`E2J` comes from the east) — and X1.
        let (_, groups, layout) = map::load(&w.scenario, 1.0).unwrap();
        let theirs = Scenario::load(shipped("t-junction").parent().unwrap()).unwrap();
        let (_, their_groups, their_layout) = map::load(&theirs, 1.0).unwrap();
        assert_eq!(w.signal_groups, ["E.sl+W.sr", "S.lr"]);
        assert!(groups.ids().eq(w.signal_groups.iter().map(String::as_str)));
        for (ours, theirs) in groups.ids().zip(their_groups.ids()) {
            assert_eq!(ours, theirs.replace("2J", ""));
            assert_eq!(groups.links_of(ours), their_groups.links_of(theirs));
        }
        assert_eq!(layout.x1, their_layout.x1);
        // A T-junction's stem has no straight movement: four flows are turns, two straight.
        let straight = w
            .demand
            .flows
            .iter()
            .filter(|f| f.turn == demand::Turn::Straight)
            .count();
        assert_eq!(straight, 2, "{:?}", w.demand.flows);
        let routes = std::fs::read_to_string(out.join("mine.rou.xml")).unwrap();
        assert_eq!(
            routes.matches("<flow ").count(),
            w.demand.flows.len() + w.demand.bicycles.len()
        );
        assert_eq!(routes.matches("<personFlow ").count(), w.demand.walks.len());
        // Nothing left beside it.
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(left.len(), 1);
    }

    #[test]
    fn the_side_streets_flows_are_written_and_named_by_their_junction() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("side");
        let w = write(Source::Net(&shipped("side-road")), &out, &options("side")).unwrap();
        let routes = std::fs::read_to_string(out.join("side.rou.xml")).unwrap();
        // Side road D at junction K, 32 m east of J: four flows, each commented with K.
        assert_eq!(routes.matches(" at junction K, 30.0 veh/h -->").count(), 4);
        for f in w.demand.flows.iter().filter(|f| f.junction == "K") {
            let id = format!("<flow id=\"{}__{}\"", f.approach, f.exit);
            assert!(routes.contains(&id), "{id}");
        }
        assert_eq!(
            routes.matches("<flow ").count(),
            w.demand.flows.len() + w.demand.bicycles.len()
        );
    }

    #[test]
    fn bicycles_ride_the_bicycle_lanes_or_share_the_car_lanes() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("bikes");
        let w = write(Source::Net(&shipped("bike-lanes")), &out, &options("bikes")).unwrap();
        let routes = std::fs::read_to_string(out.join("bikes.rou.xml")).unwrap();
        assert!(routes.contains(BIKES));
        assert_eq!(
            routes.matches("type=\"bikes\"").count(),
            w.demand.bicycles.len()
        );
        // A map without bicycle lanes: they share the car lanes, named apart from the cars.
        let out = dir.path().join("shared");
        let w = write(
            Source::Net(&shipped("intersection")),
            &out,
            &options("shared"),
        )
        .unwrap();
        assert!(!w.demand.bicycles.is_empty());
        let routes = std::fs::read_to_string(out.join("shared.rou.xml")).unwrap();
        assert!(routes.contains(BIKES));
        assert_eq!(
            routes.matches("<flow id=\"bike_").count(),
            w.demand.bicycles.len()
        );
        // Nowhere to ride: a net whose every road lane disallows bicycles has none.
        let text = std::fs::read_to_string(shipped("intersection"))
            .unwrap()
            .replace("disallow=\"pedestrian\"", "disallow=\"pedestrian bicycle\"");
        let net = dir.path().join("nobikes.net.xml");
        std::fs::write(&net, text).unwrap();
        let out = dir.path().join("none");
        let w = write(Source::Net(&net), &out, &options("none")).unwrap();
        assert!(w.demand.bicycles.is_empty());
        let routes = std::fs::read_to_string(out.join("none.rou.xml")).unwrap();
        assert!(!routes.contains("bikes"));
    }

    #[test]
    fn refuses_without_writing() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("x");
        let mut o = options("x");
        o.junction = Some("nowhere".into());
        let err = write(Source::Net(&shipped("intersection")), &out, &o)
            .unwrap_err()
            .to_string();
        assert!(err.contains("no junction \"nowhere\""), "{err}");
        let err = write(Source::Net(&shipped("intersection")), &out, &options("a/b"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("'/' is not allowed"), "{err}");
        let not_a_net = dir.path().join("n.xml");
        std::fs::write(&not_a_net, "<routes/>").unwrap();
        assert!(write(Source::Net(&not_a_net), &out, &options("x")).is_err());
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "only n.xml"
        );
        std::fs::create_dir(&out).unwrap();
        let err = write(Source::Net(&shipped("intersection")), &out, &options("x"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("exists"), "{err}");
    }

    #[test]
    fn the_osm_options_are_the_documented_example_s() {
        let example = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/examples/osm/osm.netccfg"),
        )
        .unwrap();
        let body = |text: &str| text[text.find("<netconvertConfiguration>").unwrap()..].to_owned();
        assert_eq!(
            body(&osm_netccfg("junction.osm", "osm.net.xml")),
            body(&example)
        );
    }

    #[test]
    fn ids_are_escaped_in_attributes_and_comments() {
        assert_eq!(attr(r#"a"<b>&c"#), "a&quot;&lt;b&gt;&amp;c");
        for id in ["J--1", "J---1", "----"] {
            assert!(!comment(id).contains("--"), "{id}: {}", comment(id));
        }
    }

    /// An OpenStreetMap net's edges are way ids: the groups are named by where their
    /// approaches come from, in a table `scenario.toml` holds and a user may rename.
    #[test]
    fn names_an_osm_net_s_groups_by_compass() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("osm");
        let net = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/examples/osm/osm.net.xml");
        let w = write(Source::Net(&net), &out, &options("osm")).unwrap();
        assert_eq!(w.signal_groups, ["E.slr+W.slr", "N.slr+S.slr"]);
        let toml = std::fs::read_to_string(out.join("scenario.toml")).unwrap();
        assert!(
            toml.contains("[signal_groups]\n\"E.slr+W.slr\" = [\"-11\", \"10#1\"]\n"),
            "{toml}"
        );
        assert_eq!(w.scenario.signal_groups["N.slr+S.slr"], ["12", "-13"]);
        // Served under those names; the derived ones are the way ids'.
        let (_, groups, _) = map::load(&w.scenario, 1.0).unwrap();
        assert!(groups.ids().eq(["E.slr+W.slr", "N.slr+S.slr"]));
        let derived = map::SignalGroups::new(
            &Net::from_xml(&read_net(&net).unwrap()).unwrap(),
            "1",
            &Default::default(),
        );
        let derived = derived.unwrap();
        assert!(derived.ids().eq(["-11.slr+10#1.slr", "-13.slr+12.slr"]));
        assert_eq!(
            groups.links_of("E.slr+W.slr"),
            derived.links_of("-11.slr+10#1.slr")
        );
    }

    #[test]
    fn an_unsignalised_junction_gets_no_group_table() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("prio");
        let w = write(Source::Net(&shipped("priority")), &out, &options("prio")).unwrap();
        assert!(w.signal_groups.is_empty());
        let toml = std::fs::read_to_string(out.join("scenario.toml")).unwrap();
        assert!(!toml.contains("[signal_groups]"), "{toml}");
        assert!(toml.contains("has no traffic light"), "{toml}");
    }

    #[test]
    fn reads_a_gzipped_net() {
        let dir = tempfile::tempdir().unwrap();
        let gz = dir.path().join("net.xml.gz");
        let text = std::fs::read(shipped("intersection")).unwrap();
        let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
        std::io::Write::write_all(&mut enc, &text).unwrap();
        std::fs::write(&gz, enc.finish().unwrap()).unwrap();
        assert_eq!(read_net(&gz).unwrap().as_bytes(), text.as_slice());
    }
}
