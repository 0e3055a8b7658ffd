//! `maip scenario`: scenario directories of one's own.

use std::path::PathBuf;

use maip::scenario::demand::Turn;
use maip::scenario::init;

#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Write a scenario directory around a junction one has a map of — a SUMO net (a city's
    /// own, an import) or an OpenStreetMap extract, which netconvert turns into one: demand over
    /// every movement at the junction (cars, and bicycles on their lanes or sharing the car
    /// lanes), over its crosswalks, and into and out of the side streets of the area's other
    /// junctions, the simulation settings and scenario.toml with the signal groups named by
    /// compass (`N.slr+S.slr`), ready for `maip simulate`, `dataset build`, `eval` and
    /// `serve --map`.
    Init(InitArgs),
    /// Write a scenario directory of an intersection drawn at random from a seed: 3–5 arms at
    /// any angles, curved and divided approaches, 1–4 lanes of 2.8–3.75 m with dedicated and
    /// shared turn lanes, a fixed-time signal or a priority, right-before-left or all-way-stop
    /// junction, drivers of drawn car-following models and parameters in a drawn vehicle mix,
    /// a drawn density (src/scenario/generate.rs says what a seed draws). The same seed
    /// always writes the same scenario.
    Generate(GenerateArgs),
}

#[derive(Debug, clap::Args)]
pub struct GenerateArgs {
    /// The seed.
    #[arg(long)]
    seed: u64,
    /// The directory to write; must not exist.
    #[arg(long)]
    out: PathBuf,
    /// The scenario's id; by default `gen-<seed>`.
    #[arg(long)]
    id: Option<String>,
    /// Training seeds of the scenario (its episodes' simulation seeds).
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    train_seeds: Vec<u64>,
    /// Validation seeds.
    #[arg(long, value_delimiter = ',', default_value = "101")]
    validation_seeds: Vec<u64>,
    /// Test seeds.
    #[arg(long, value_delimiter = ',', default_value = "9001")]
    test_seeds: Vec<u64>,
    /// Recorded seconds per episode.
    #[arg(long, default_value_t = 600.0)]
    episode_s: f64,
    /// SUMO installation directory (netconvert); defaults to $SUMO_HOME.
    #[arg(long, env = "SUMO_HOME")]
    sumo_home: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("map").required(true).args(["net", "osm"])))]
pub struct InitArgs {
    /// A SUMO net (.net.xml, or gzipped); copied into the directory.
    #[arg(long)]
    net: Option<PathBuf>,
    /// An OpenStreetMap extract (.osm XML, or gzipped; openstreetmap.org's export, JOSM,
    /// Overpass); copied in with a netconvert configuration (the options docs/service.md
    /// gives), from which netconvert builds the net.
    #[arg(long)]
    osm: Option<PathBuf>,
    /// The junction the area is centred on: a net's junction id, or an OSM node id (also one
    /// that netconvert joined into a cluster); by default the net's one signalised junction
    /// (else its one junction of three or more approaches).
    #[arg(long)]
    junction: Option<String>,
    /// The directory to write; must not exist.
    #[arg(long)]
    out: PathBuf,
    /// The scenario's id (its files' names and the map id it is served under); by default the
    /// directory's name.
    #[arg(long)]
    id: Option<String>,
    /// Half the side of the area of interest, m (the shipped models' grid: 50).
    #[arg(long, default_value_t = 50.0)]
    area_half_size_m: f64,
    /// SUMO installation directory (for --osm: netconvert); defaults to $SUMO_HOME.
    #[arg(long, env = "SUMO_HOME")]
    sumo_home: Option<PathBuf>,
}

pub fn run(c: Command) -> anyhow::Result<()> {
    match c {
        Command::Init(a) => run_init(a),
        Command::Generate(a) => run_generate(a),
    }
}

fn run_generate(a: GenerateArgs) -> anyhow::Result<()> {
    let sumo = maip::sim::Sumo::locate(a.sumo_home.as_deref())?;
    let id = a.id.clone().unwrap_or_else(|| format!("gen-{}", a.seed));
    let seeds = maip::scenario::Splits {
        episode_s: a.episode_s,
        train: a.train_seeds.clone(),
        validation: a.validation_seeds.clone(),
        test: a.test_seeds.clone(),
    };
    let command: Vec<String> = std::env::args().collect();
    let (design, w) =
        maip::scenario::generate::write(&sumo, a.seed, &a.out, &id, seeds, &command.join(" "))?;
    tracing::info!(
        dir = %a.out.display(),
        id = %w.scenario.id,
        arms = design.arms.len(),
        control = ?design.control,
        density = format!("{:.2}", design.density),
        signal_groups = %w.signal_groups.join(", "),
        movements = w.demand.flows.len(),
        "scenario written"
    );
    Ok(())
}

fn run_init(a: InitArgs) -> anyhow::Result<()> {
    let id = match &a.id {
        Some(id) => id.clone(),
        None => a
            .out
            .file_name()
            .and_then(|n| n.to_str())
            .map(str::to_owned)
            .ok_or_else(|| {
                anyhow::anyhow!(
                    "--out {} has no name to use as the id: give --id",
                    a.out.display()
                )
            })?,
    };
    let command: Vec<String> = std::env::args().collect();
    let options = init::Options {
        id,
        junction: a.junction.clone(),
        area_half_size_m: a.area_half_size_m,
        command: command.join(" "),
        ..Default::default()
    };
    let sumo;
    let source = match (&a.net, &a.osm) {
        (Some(net), _) => init::Source::Net(net),
        (None, Some(osm)) => {
            sumo = maip::sim::Sumo::locate(a.sumo_home.as_deref())?;
            init::Source::Osm { sumo: &sumo, osm }
        }
        (None, None) => unreachable!("clap requires --net or --osm"),
    };
    let w = init::write(source, &a.out, &options)?;
    let centre = |f: &&maip::scenario::demand::Flow| f.junction == w.scenario.junction;
    let per_hour = |turn: Turn| -> f64 {
        w.demand
            .flows
            .iter()
            .filter(centre)
            .filter(|f| f.turn == turn)
            .map(|f| f.per_hour)
            .fold(0.0, |a, b| a + b)
    };
    let side: Vec<_> = w.demand.flows.iter().filter(|f| !centre(f)).collect();
    tracing::info!(
        dir = %a.out.display(),
        id = %w.scenario.id,
        junction = %w.scenario.junction,
        signal_groups = %w.signal_groups.join(", "),
        movements = w.demand.flows.len() - side.len(),
        straight_veh_h = format!("{:.0}", per_hour(Turn::Straight)),
        left_veh_h = format!("{:.0}", per_hour(Turn::Left)),
        right_veh_h = format!("{:.0}", per_hour(Turn::Right)),
        uturn_veh_h = format!("{:.0}", per_hour(Turn::UTurn)),
        side_street_movements = side.len(),
        side_street_veh_h = format!("{:.0}", side.iter().map(|f| f.per_hour).fold(0.0, |a, b| a + b)),
        bicycle_flows = w.demand.bicycles.len(),
        walker_flows = w.demand.walks.len(),
        "scenario written"
    );
    if !w.demand.skipped_crossings.is_empty() {
        tracing::warn!(
            crossings = %w.demand.skipped_crossings.join(", "),
            "no walkers over these crosswalks: a one-way road's with no crosswalk over another \
             carriageway near it, or one between edges without sidewalks"
        );
    }
    tracing::info!(
        "next: maip dataset build --scenario {0} --out data/{1} --future 15; maip eval --data \
         data/{1} --horizon 15 --frame-stride 5 --model models/maip-family",
        a.out.display(),
        w.scenario.id,
    );
    Ok(())
}
