use std::path::PathBuf;

use maip::dataset::format;
use maip::sim::{RecordSettings, record};

use super::SumoArgs;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    sumo: SumoArgs,
    /// SUMO's random seed: the same seed gives the same episode, byte for byte.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Recorded seconds (after the scenario's warm-up).
    #[arg(long, default_value_t = 300.0)]
    duration: f64,
    /// Density preset of the scenario (default ≈ 5 vehicles in the area, dense ≈ 29).
    #[arg(long, default_value = "default", conflicts_with = "scale")]
    preset: String,
    /// Demand scale instead of a preset (SUMO's --scale).
    #[arg(long)]
    scale: Option<f64>,
    /// Output base path: writes <out>.frames.ndjson.gz and <out>.meta.json.
    #[arg(long, default_value = "data/episode")]
    out: PathBuf,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let (sumo, scenario) = a.sumo.load()?;
    let scale = match a.scale {
        Some(s) => s,
        None => scenario.preset_scale(&a.preset)?,
    };
    let settings = RecordSettings {
        seed: a.seed,
        duration_s: a.duration,
        scale,
    };
    let started = std::time::Instant::now();
    let episode = record(&sumo, &scenario, &settings)?;
    format::write_episode(&a.out, &episode)?;
    let vehicles: f64 = episode
        .frames
        .iter()
        .map(|f| f.vehicles.len() as f64)
        .sum::<f64>()
        / episode.frames.len().max(1) as f64;
    tracing::info!(
        frames = episode.frames.len(),
        vehicles_in_area_mean = format!("{vehicles:.2}"),
        flagged = episode.meta.flagged_vehicles.len(),
        seconds = format!("{:.1}", started.elapsed().as_secs_f64()),
        out = %a.out.display(),
        "episode recorded"
    );
    Ok(())
}
