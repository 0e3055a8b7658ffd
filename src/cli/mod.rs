//! Subcommands: each parses its own settings and calls into the library.

mod chart;
mod data_map;
mod dataset;
mod eval;
mod health;
mod net;
mod render;
mod scenario;
mod serve;
mod simulate;
#[cfg(feature = "train")]
mod train;
#[cfg(not(feature = "train"))]
mod train_missing;
#[cfg(not(feature = "train"))]
use train_missing as train;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(
    name = "maip",
    version,
    about = "MAIP: multi-agent interactive prediction at urban intersections"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run SUMO on a scenario for one seed and record an episode of 5 Hz frames.
    Simulate(simulate::Args),
    /// Build a data set (every split's seeds) or print the statistics of one.
    #[command(subcommand)]
    Dataset(dataset::Command),
    /// Rebuild a scenario's SUMO network from its plain-XML sources with netconvert.
    BuildNet(net::Args),
    /// Scenario directories of one's own: `init` writes one around a net one has.
    #[command(subcommand)]
    Scenario(scenario::Command),
    /// Draw a recorded frame: X1, X2, X2 with one vehicle's mask, X3 and a scene view (PNG).
    Render(render::Args),
    /// Train a model (MAIP or a comparison variant) on a data set and write its artifact.
    Train(train::Args),
    /// Score constant velocity, CTRA, IDM and trained models on a split (Table I, displacement,
    /// likelihood; per map group and motion for a family data set).
    Eval(eval::Args),
    /// Draw charts (SVG) from what training and evaluation wrote.
    #[command(subcommand)]
    Chart(chart::Command),
    /// Run the prediction service: HTTP/JSON and gRPC over the shipped model and every shipped map.
    Serve(maip::serve::Settings),
    /// Ask a running server whether it is ready (gRPC health); exit status 0 when SERVING.
    Health(health::Args),
}

/// Options every SUMO-running command takes.
#[derive(Debug, clap::Args)]
pub struct SumoArgs {
    /// SUMO installation directory; defaults to $SUMO_HOME.
    #[arg(long, env = "SUMO_HOME")]
    sumo_home: Option<PathBuf>,
    /// Scenario directory.
    #[arg(long, default_value = "scenarios/intersection")]
    scenario: PathBuf,
}

impl SumoArgs {
    fn load(&self) -> anyhow::Result<(maip::sim::Sumo, maip::scenario::Scenario)> {
        let sumo = maip::sim::Sumo::locate(self.sumo_home.as_deref())?;
        let scenario = maip::scenario::Scenario::load(&self.scenario)?;
        Ok((sumo, scenario))
    }
}

impl Cli {
    /// Whether logs should be JSON lines (`maip serve --log-json`).
    pub fn log_json(&self) -> bool {
        matches!(&self.command, Command::Serve(s) if s.log_json)
    }

    /// Whether the command is `serve` (which wants freed memory back at once).
    pub fn serves(&self) -> bool {
        matches!(self.command, Command::Serve(_))
    }

    /// Where `serve` sends its traces, if anywhere.
    pub fn otlp_endpoint(&self) -> Option<&str> {
        match &self.command {
            Command::Serve(s) => s.otlp_endpoint.as_deref().filter(|e| !e.is_empty()),
            _ => None,
        }
    }
}

/// Runs the command; `false` when it ran but the answer is a failure (the exit status).
pub fn run(cli: Cli) -> anyhow::Result<bool> {
    match cli.command {
        Command::Simulate(a) => simulate::run(a).map(|()| true),
        Command::Dataset(c) => dataset::run(c).map(|()| true),
        Command::BuildNet(a) => net::run(a).map(|()| true),
        Command::Scenario(c) => scenario::run(c).map(|()| true),
        Command::Render(a) => render::run(a).map(|()| true),
        Command::Train(a) => train::run(a).map(|()| true),
        Command::Eval(a) => eval::run(a).map(|()| true),
        Command::Chart(c) => chart::run(c).map(|()| true),
        Command::Serve(s) => serve::run(s).map(|()| true),
        Command::Health(a) => health::run(a),
    }
}
