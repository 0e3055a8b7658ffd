//! `maip-client`: call a MAIP server from the command line.
//!
//!     maip-client predict --scene docs/examples/scene.json            # gRPC, JSON out
//!     maip-client --http 127.0.0.1:8080 predict --scene s.json --format table
//!     maip-client replay --episode data/default/test/seed-9001 --from 300 --frames 50 --out out/replay
//!     maip-client health                                             # exit 0 when ready
//!     MAIP_ADMIN_TOKEN=… maip-client map register --scenario scenarios/t-junction --id district-7
// A command-line tool: its answers and reports go to stdout, its errors to stderr.
#![allow(clippy::print_stdout, clippy::print_stderr)]

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::Context;
use clap::{Parser, Subcommand, ValueEnum};
use maip_client::answer::AnswerArgs;
use maip_client::{Client, GrpcClient, Target, api, maps, replay, scenes};

#[derive(Debug, Parser)]
#[command(
    version,
    about = "Call a MAIP prediction server (gRPC by default, or HTTP/JSON)"
)]
struct Cli {
    /// The server's gRPC port.
    #[arg(long, env = "MAIP_CLIENT_GRPC", default_value = maip_client::DEFAULT_GRPC_ADDR, conflicts_with = "http")]
    grpc: String,
    /// Use the HTTP/JSON port at this address instead.
    #[arg(long, env = "MAIP_CLIENT_HTTP")]
    http: Option<String>,
    /// The server's API key (`authorization: Bearer`), where it has any.
    #[arg(long, env = "MAIP_API_KEY", hide_env_values = true)]
    api_key: Option<String>,
    /// A CA certificate (PEM) to trust, beside the system's, for an `https://` address (either port).
    #[arg(long, env = "MAIP_CLIENT_CA_CERT")]
    ca_cert: Option<std::path::PathBuf>,
    /// Tries per call in all: refusals for now (429 / RESOURCE_EXHAUSTED, UNAVAILABLE) and
    /// failed connects are retried with backoff, after the server's hint where it gives one.
    #[arg(long, default_value_t = 3)]
    tries: u32,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Format {
    /// The response as the HTTP API's JSON.
    Json,
    /// One line per vehicle: the K samples' mean and spread at the last step.
    Table,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Predicts one scene read from a JSON file (the HTTP API's request schema).
    Predict {
        #[arg(long)]
        scene: PathBuf,
        /// K, replacing the file's.
        #[arg(long)]
        samples: Option<u32>,
        /// Seed, replacing the file's.
        #[arg(long)]
        seed: Option<u64>,
        #[command(flatten)]
        answer: AnswerArgs,
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
        /// Deadline sent with the request, ms.
        #[arg(long, default_value_t = 5000)]
        timeout_ms: u64,
    },
    /// Streams a recorded episode through PredictStream (gRPC) and draws the predictions.
    Replay {
        /// The episode: its base path, or either file's (`<base>.frames.ndjson.gz`,
        /// `<base>.meta.json`).
        #[arg(long)]
        episode: PathBuf,
        /// The scenario directory of the episode's map, for drawing.
        #[arg(long, default_value = "scenarios/intersection")]
        scenario: PathBuf,
        #[arg(long, default_value_t = 0)]
        from: usize,
        #[arg(long, default_value_t = 50)]
        frames: usize,
        /// Frames per second (5: real time; 0: as fast as the answers come).
        #[arg(long, default_value_t = 5.0)]
        rate_hz: f64,
        #[arg(long, default_value_t = 20)]
        samples: u32,
        #[arg(long)]
        seed: Option<u64>,
        /// A picture every this many frames (0: none).
        #[arg(long, default_value_t = 5)]
        every: usize,
        #[arg(long, default_value = "out/replay")]
        out: PathBuf,
    },
    /// Exits 0 when the server is ready to predict, 1 when it is not or cannot be reached.
    Health {
        /// Keep asking for up to this long, s.
        #[arg(long, default_value_t = 0.0)]
        wait_s: f64,
    },
    /// The maps the server serves.
    Maps,
    /// Registers, deletes or lists maps on a running server.
    Map {
        #[command(subcommand)]
        command: MapCommand,
    },
    /// The served model.
    Model,
}

#[derive(Debug, Subcommand)]
enum MapCommand {
    /// Registers a map, or replaces the registered map of that id.
    Register {
        /// The map's id (1..64 of [A-Za-z0-9._-]); by default the scenario's.
        #[arg(long)]
        id: Option<String>,
        /// A scenario directory: its net, junction, area and signal-group names.
        #[arg(long, conflicts_with_all = ["net", "junction"], required_unless_present = "net")]
        scenario: Option<PathBuf>,
        /// A SUMO net (.net.xml, or gzipped), with --junction and --id.
        #[arg(long, requires_all = ["junction", "id"])]
        net: Option<PathBuf>,
        #[arg(long)]
        junction: Option<String>,
        /// Half the area's side, m (0: the model's).
        #[arg(long, default_value_t = 0.0)]
        area_half_size_m: f64,
        /// How a net's signal groups are named (a scenario's are as its scenario.toml says).
        #[arg(long, value_enum, default_value_t, requires = "net")]
        group_names: maps::GroupNames,
        #[command(flatten)]
        token: Token,
    },
    /// Deletes a registered map.
    Delete {
        id: String,
        #[command(flatten)]
        token: Token,
    },
    /// The served maps (as `maps`).
    List,
}

#[derive(Debug, clap::Args)]
struct Token {
    /// The server's admin token (prefer the variable: a flag shows in the process list).
    #[arg(long = "admin-token", env = "MAIP_ADMIN_TOKEN", hide_env_values = true)]
    admin_token: String,
}

#[tokio::main]
async fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "info".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    match run(Cli::parse()).await {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

async fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    let target = match &cli.http {
        Some(h) => Target::Http(h.clone()),
        None => Target::Grpc(cli.grpc.clone()),
    };
    let calls = maip_client::Options {
        api_key: cli.api_key.clone(),
        ca_pem: match &cli.ca_cert {
            Some(p) => Some(
                std::fs::read_to_string(p)
                    .with_context(|| format!("reading the CA certificate {}", p.display()))?,
            ),
            None => None,
        },
        timeout: None,
        retry: maip_client::Retry {
            attempts: cli.tries.max(1),
            ..Default::default()
        },
    };
    match cli.command {
        Command::Predict {
            scene,
            samples,
            seed,
            answer,
            format,
            timeout_ms,
        } => {
            let mut req = scenes::from_json_file(&scene)?;
            let options = req.options.get_or_insert_default();
            if let Some(k) = samples {
                options.samples = k;
            }
            if seed.is_some() {
                options.seed = seed;
            }
            answer.apply(options);
            let client = Client::connect_with(&target, &calls).await?;
            let answer = client
                .predict(&req, Some(Duration::from_millis(timeout_ms)))
                .await?;
            match format {
                Format::Json => println!("{}", serde_json::to_string_pretty(&answer)?),
                Format::Table => print!("{}", table(&answer)),
            }
        }
        Command::Replay {
            episode,
            scenario,
            from,
            frames,
            rate_hz,
            samples,
            seed,
            every,
            out,
        } => {
            let Target::Grpc(addr) = &target else {
                anyhow::bail!("replay streams over gRPC: drop --http");
            };
            let client = GrpcClient::connect_with(addr, &calls).await?;
            let ep = scenes::episode(&episode)?;
            let map_id = ep.meta.scenario.clone();
            let maps = client.list_maps().await?;
            let map = maps
                .maps
                .iter()
                .find(|m| m.id == map_id)
                .with_context(|| format!("the server does not serve map {map_id:?}"))?;
            let sc = maip::scenario::Scenario::load(&scenario)?;
            let (_, _, layout) = maip::map::load(&sc, map.resolution_m)?;
            let cfg = replay::ReplayConfig {
                from,
                frames,
                rate_hz,
                options: api::PredictOptions {
                    samples,
                    seed,
                    // Drawn without the statistics; packed is a third of the bytes.
                    layout: api::AnswerLayout::Packed as i32,
                    omit_stats: true,
                    ..Default::default()
                },
                every,
                out,
            };
            let s = replay::replay(&client, &map_id, &layout, &ep, &cfg).await?;
            let mut ms = s.server_ms.clone();
            ms.sort_by(f64::total_cmp);
            tracing::info!(
                frames = s.frames,
                vehicles = s.vehicles,
                pictures = s.pictures.len(),
                server_p50_ms = ms.get(ms.len() / 2).copied().unwrap_or(0.0),
                out = %cfg.out.display(),
                "replayed"
            );
            println!("{}", serde_json::to_string_pretty(&s)?);
        }
        Command::Health { wait_s } => {
            let until = std::time::Instant::now() + Duration::from_secs_f64(wait_s.max(0.0));
            loop {
                let ready = match Client::connect_with(&target, &calls).await {
                    Ok(c) => c.ready().await.unwrap_or(false),
                    Err(_) => false,
                };
                if ready {
                    println!("ready");
                    return Ok(ExitCode::SUCCESS);
                }
                if std::time::Instant::now() >= until {
                    println!("not ready");
                    return Ok(ExitCode::FAILURE);
                }
                tokio::time::sleep(Duration::from_millis(200)).await;
            }
        }
        Command::Maps => {
            let m = Client::connect_with(&target, &calls)
                .await?
                .list_maps()
                .await?;
            println!("{}", serde_json::to_string_pretty(&m)?);
        }
        Command::Map { command } => {
            let client = Client::connect_with(&target, &calls).await?;
            match command {
                MapCommand::Register {
                    id,
                    scenario,
                    net,
                    junction,
                    area_half_size_m,
                    group_names,
                    token,
                } => {
                    let req = match (scenario, net) {
                        (Some(dir), _) => maps::from_scenario(&dir, id.as_deref())?,
                        (None, Some(net)) => maps::from_net(
                            &net,
                            id.as_deref().unwrap_or_default(),
                            junction.as_deref().unwrap_or_default(),
                            area_half_size_m,
                            group_names,
                        )?,
                        (None, None) => anyhow::bail!("give --scenario, or --net with --junction"),
                    };
                    let r = client.register_map(&req, &token.admin_token).await?;
                    println!("{}", serde_json::to_string_pretty(&r)?);
                }
                MapCommand::Delete { id, token } => {
                    let r = client.delete_map(&id, &token.admin_token).await?;
                    println!("{}", serde_json::to_string_pretty(&r)?);
                }
                MapCommand::List => {
                    println!(
                        "{}",
                        serde_json::to_string_pretty(&client.list_maps().await?)?
                    );
                }
            }
        }
        Command::Model => {
            let m = Client::connect_with(&target, &calls)
                .await?
                .model_info()
                .await?;
            println!("{}", serde_json::to_string_pretty(&m)?);
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// One line per vehicle: at the last step, the samples' mean speed and yaw with their
/// spread, and the mean end point.
fn table(r: &api::PredictResponse) -> String {
    let mut s = format!(
        "{:<16} {:>4} {:>16} {:>16} {:>20}\n",
        "vehicle", "hist", "speed m/s", "yaw deg", "end point x, y (m)"
    );
    for v in &r.vehicles {
        // Either layout; without positions (or samples) the end point is NaN.
        let Some(last) = v.step_stats().last().cloned() else {
            continue;
        };
        let f = v.futures();
        let end = |values: &[f64]| {
            let ends = (0..f.samples).filter_map(|k| f.sample(values, k).last());
            let (n, sum) = ends.fold((0, 0.0), |(n, s), x| (n + 1, s + x));
            if n == 0 { f64::NAN } else { sum / n as f64 }
        };
        s.push_str(&format!(
            "{:<16} {:>4} {:>8.2} ± {:<5.2} {:>8.1} ± {:<5.1} {:>9.1}, {:<9.1}\n",
            v.vehicle_id,
            v.history_frames,
            last.speed_mean,
            last.speed_std,
            last.yaw_mean.to_degrees(),
            last.yaw_std.to_degrees(),
            end(&f.x),
            end(&f.y),
        ));
    }
    let t = r.timings.unwrap_or_default();
    s.push_str(&format!(
        "{} vehicles, t = +{:.1} s, server {:.1} ms (queue {:.1}, inference {:.1})\n",
        r.vehicles.len(),
        r.vehicles
            .first()
            .and_then(|v| v.step_stats().last().map(|s| s.t))
            .unwrap_or(0.0),
        t.total_ms,
        t.queue_ms,
        t.inference_ms
    ));
    s
}
