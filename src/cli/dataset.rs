// A subcommand whose statistics go to stdout.
#![allow(clippy::print_stdout)]
use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::Context;
use maip::dataset::family::build_family;
use maip::dataset::situations::Classifier;
use maip::dataset::stats::{SplitStats, markdown, split_stats};
use maip::dataset::{FamilyManifest, FamilySpec, Manifest, WindowSpec, build};
use maip::scenario::{Scenario, Split};

use super::SumoArgs;

#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Simulate every seed of the scenario's splits and write the data set, then its statistics.
    Build(BuildArgs),
    /// Print the statistics of a data set on disk.
    Stats(StatsArgs),
}

#[derive(Debug, clap::Args)]
pub struct WindowArgs {
    /// History T_h in frames (5 Hz).
    #[arg(long, default_value_t = WindowSpec::DEFAULT.history)]
    history: usize,
    /// Future T_p in frames (5 Hz), at most 15.
    #[arg(long, default_value_t = WindowSpec::DEFAULT.future)]
    future: usize,
}

#[derive(Debug, clap::Args)]
pub struct BuildArgs {
    #[command(flatten)]
    sumo: SumoArgs,
    /// Density preset of the scenario.
    #[arg(long, default_value = "default")]
    preset: String,
    /// Data set directory.
    #[arg(long, default_value = "data/default")]
    out: PathBuf,
    /// Build a family of maps instead of one scenario: a `family.toml` (map ids by group, the
    /// scenario directories beside it), each map into `<out>/<id>/`, with `family.json`.
    #[arg(long, conflicts_with = "scenario")]
    family: Option<PathBuf>,
    /// SUMO runs at a time.
    #[arg(long, default_value_t = std::thread::available_parallelism().map_or(1, |n| n.get()))]
    jobs: usize,
    #[command(flatten)]
    windows: WindowArgs,
}

#[derive(Debug, clap::Args)]
pub struct StatsArgs {
    /// Data set directory (a single map's, or a family's: then every map's statistics).
    #[arg(long, default_value = "data/default")]
    data: PathBuf,
    /// Scenario directory (for the map the situations are recognised on) of a one-map data
    /// set; by default the one it was built from (`scenarios/<its map>` where that is gone).
    /// Another map's is refused. A family's maps name their own.
    #[arg(long)]
    scenario: Option<PathBuf>,
    #[command(flatten)]
    windows: WindowArgs,
}

pub fn run(c: Command) -> anyhow::Result<()> {
    match c {
        Command::Build(a) if a.family.is_some() => {
            let spec =
                WindowSpec::new(a.windows.history, a.windows.future).map_err(anyhow::Error::msg)?;
            let path = a.family.as_deref().expect("matched");
            let family = FamilySpec::load(path)?;
            let sumo = maip::sim::Sumo::locate(a.sumo.sumo_home.as_deref())?;
            let scenarios = path.parent().unwrap_or(std::path::Path::new("."));
            let started = std::time::Instant::now();
            build_family(
                &sumo,
                &family,
                scenarios,
                &a.preset,
                &a.out,
                a.jobs,
                |map, split, seed, e| {
                    tracing::info!(
                        map,
                        split = split.name(),
                        seed,
                        frames = e.frames.len(),
                        "episode written"
                    );
                },
            )?;
            tracing::info!(
                seconds = format!("{:.1}", started.elapsed().as_secs_f64()),
                out = %a.out.display(),
                "family data set built"
            );
            report_family(&a.out, spec)
        }
        Command::Build(a) => {
            let spec =
                WindowSpec::new(a.windows.history, a.windows.future).map_err(anyhow::Error::msg)?;
            let (sumo, scenario) = a.sumo.load()?;
            let scale = scenario.preset_scale(&a.preset)?;
            let started = std::time::Instant::now();
            build(
                &sumo,
                &scenario,
                &a.preset,
                scale,
                &a.out,
                a.jobs,
                |split, seed, e| {
                    tracing::info!(
                        split = split.name(),
                        seed,
                        frames = e.frames.len(),
                        "episode written"
                    );
                },
            )?;
            tracing::info!(
                seconds = format!("{:.1}", started.elapsed().as_secs_f64()),
                out = %a.out.display(),
                "data set built"
            );
            report(&scenario, &a.out, spec)
        }
        Command::Stats(a) if FamilyManifest::exists(&a.data) => {
            let spec =
                WindowSpec::new(a.windows.history, a.windows.future).map_err(anyhow::Error::msg)?;
            report_family(&a.data, spec)
        }
        Command::Stats(a) => {
            let spec =
                WindowSpec::new(a.windows.history, a.windows.future).map_err(anyhow::Error::msg)?;
            let scenario = super::data_map::scenario_of(&a.data, a.scenario.as_deref())?;
            report(&scenario, &a.data, spec)
        }
    }
}

/// Every map's statistics (each written to its `stats.json`), with its group.
fn report_family(root: &std::path::Path, spec: WindowSpec) -> anyhow::Result<()> {
    let family = FamilyManifest::read(root)?;
    for m in &family.maps {
        println!("## {} ({} map)\n", m.id, m.group.name());
        let scenario = Scenario::load(std::path::Path::new(&m.scenario))?;
        report(&scenario, &root.join(&m.dir), spec)?;
    }
    Ok(())
}

/// Prints the statistics as Markdown and writes them to `<data>/stats.json`.
fn report(scenario: &Scenario, root: &std::path::Path, spec: WindowSpec) -> anyhow::Result<()> {
    let manifest = Manifest::read(root)?;
    let (net, groups, _) = maip::map::load(scenario, maip::map::DEFAULT_RESOLUTION)?;
    let classifier = Classifier::new(&net, &scenario.junction, groups);
    let mut all: BTreeMap<String, SplitStats> = BTreeMap::new();
    for split in Split::ALL {
        let episodes = manifest.load_split(root, split)?;
        if episodes.is_empty() {
            continue;
        }
        all.insert(
            split.name().to_owned(),
            split_stats(&episodes, spec, &classifier),
        );
    }
    let path = root.join("stats.json");
    std::fs::write(&path, serde_json::to_string_pretty(&all)? + "\n")
        .with_context(|| format!("writing {}", path.display()))?;
    println!(
        "Data set {} (preset {}, scale {}, T_h = {}, T_p = {} frames)\n\n{}",
        root.display(),
        manifest.preset,
        manifest.scale,
        spec.history,
        spec.future,
        markdown(&all)
    );
    Ok(())
}
