//! `maip-load`: load-tests a MAIP server with scenes from recorded episodes.
//!
//! ```sh
//! # open loop, 20 scenes/s of ~6 vehicles over gRPC for 30 s
//! maip-load --transport grpc --rate 20 --duration-s 30 --episode data/default/test/seed-9001
//! # closed loop, 8 in flight, dense scenes, HTTP
//! maip-load --transport http --concurrency 8 --vehicles 29 --episode data/dense/seed-9101
//! # the highest rate with p99 ≤ 25 ms
//! maip-load --transport grpc --sweep-p99-ms 25 --episode data/default/test/seed-9001
//! # a chart of runs' JSON reports: latency and throughput against the offered rate
//! maip-load chart --load rate --series grpc=a.json,b.json --series http=c.json --out x.svg
//! ```
//!
//! It targets only `--addr`, runs for `--duration-s` (at most an hour) and writes a Markdown
//! and a JSON report with `--out`.
// A command-line tool: its answers and reports go to stdout, its errors to stderr.
#![allow(clippy::print_stdout, clippy::print_stderr)]

use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, bail};
use clap::Parser;
use maip_client::load::{self, LoadConfig, Mode, Transport, Workload};
use maip_client::{Client, Target, api, scenes};

#[derive(Debug, Parser)]
#[command(
    version,
    about = "Load-test a MAIP prediction server",
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
struct Args {
    #[command(subcommand)]
    command: Option<Command>,
    /// Server address, `host:port` (default: 127.0.0.1:50051 for gRPC, :8080 for HTTP).
    #[arg(long)]
    addr: Option<String>,
    #[arg(long, value_enum, default_value_t = Transport::Grpc)]
    transport: Transport,
    /// Open loop: requests (or stream frames) per second.
    #[arg(long, conflicts_with = "concurrency")]
    rate: Option<f64>,
    /// Closed loop: requests (or streams) in flight.
    #[arg(long)]
    concurrency: Option<usize>,
    /// Measured seconds.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Unmeasured seconds first.
    #[arg(long, default_value_t = 2.0)]
    warmup_s: f64,
    /// Stop after this many measured requests.
    #[arg(long)]
    max_requests: Option<u64>,
    /// Each request's deadline, ms.
    #[arg(long, default_value_t = 2000)]
    timeout_ms: u64,
    /// Open loop: most requests in flight.
    #[arg(long, default_value_t = 1024)]
    max_in_flight: usize,
    /// Connections the unary calls are spread over, round robin (as many clients would).
    #[arg(long, default_value_t = 1,
        value_parser = clap::value_parser!(u16).range(1..=1024))]
    connections: u16,
    /// Closed loop: send again at once when refused, not after the server's retry hint (a
    /// retry storm).
    #[arg(long)]
    ignore_retry_hints: bool,
    /// `grpc-stream` in open loop: how many streams share the rate (default: rate / 5, a
    /// vehicle's 5 Hz each).
    #[arg(long)]
    streams: Option<usize>,
    /// Recorded episodes to cut scenes from (each a base path or either of its files' paths,
    /// as `maip simulate` prints them; repeat the flag).
    #[arg(long = "episode", required = true)]
    episodes: Vec<PathBuf>,
    /// Vehicles per scene wanted (windows with about this many are used).
    #[arg(long, default_value_t = 6)]
    vehicles: usize,
    /// K.
    #[arg(long, default_value_t = 20)]
    samples: u32,
    /// Seed every request (reproducible sampling).
    #[arg(long)]
    seed: Option<u64>,
    #[command(flatten)]
    answer: maip_client::answer::AnswerArgs,
    /// Instead of one run: the highest open-loop rate whose p99 is at most this, ms.
    #[arg(long)]
    sweep_p99_ms: Option<f64>,
    #[arg(long, default_value_t = 10.0)]
    sweep_start: f64,
    #[arg(long, default_value_t = 5000.0)]
    sweep_max: f64,
    #[arg(long, default_value_t = 3)]
    sweep_bisections: usize,
    /// Writes `<out>.md` and `<out>.json`.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Draws runs' JSON reports (`--out`'s .json) as an SVG chart: client latency p50 and
    /// p99 and vehicles per second against the offered load, a line per series.
    Chart {
        /// `label=report.json,report.json,…`; repeat for each line.
        #[arg(long = "series", required = true)]
        series: Vec<String>,
        /// The x axis: open-loop runs' rate, closed-loop runs' requests in flight, or the
        /// runs' vehicles per scene.
        #[arg(long, value_enum)]
        load: load::chart::Load,
        #[arg(long, default_value = "")]
        title: String,
        #[arg(long)]
        out: PathBuf,
    },
}

fn chart(
    series: &[String],
    load: load::chart::Load,
    title: &str,
    out: &PathBuf,
) -> anyhow::Result<()> {
    let mut lines = Vec::new();
    for s in series {
        let (label, files) = s
            .split_once('=')
            .with_context(|| format!("--series {s:?}: give label=file.json,file.json"))?;
        let runs = files
            .split(',')
            .map(|f| -> anyhow::Result<load::Report> {
                let text = std::fs::read_to_string(f).with_context(|| format!("reading {f}"))?;
                serde_json::from_str(&text).with_context(|| format!("{f}: not a maip-load report"))
            })
            .collect::<anyhow::Result<_>>()?;
        lines.push(load::chart::Series {
            label: label.to_owned(),
            runs,
        });
    }
    let svg = load::chart::latency_svg(&lines, load, title)?;
    std::fs::write(out, svg).with_context(|| format!("writing {}", out.display()))?;
    tracing::info!(out = %out.display(), "wrote the chart");
    Ok(())
}

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "info".into()),
        )
        .with_writer(std::io::stderr)
        .init();
    let a = Args::parse();
    if let Some(Command::Chart {
        series,
        load,
        title,
        out,
    }) = &a.command
    {
        return chart(series, *load, title, out);
    }
    let duration_ok = a.duration_s > 0.0 && a.duration_s <= 3600.0;
    if !duration_ok || !(0.0..=600.0).contains(&a.warmup_s) {
        bail!("--duration-s must be in (0, 3600] and --warmup-s in [0, 600]");
    }
    let addr = a.addr.clone().unwrap_or_else(|| {
        match a.transport {
            Transport::Http => maip_client::DEFAULT_HTTP_ADDR,
            _ => maip_client::DEFAULT_GRPC_ADDR,
        }
        .to_owned()
    });
    let target = match a.transport {
        Transport::Http => Target::Http(addr.clone()),
        _ => Target::Grpc(addr.clone()),
    };
    let info = Client::connect(&target)
        .await?
        .model_info()
        .await
        .with_context(|| format!("asking {addr} for its model"))?;
    let mut options = api::PredictOptions {
        samples: a.samples,
        seed: a.seed,
        ..Default::default()
    };
    a.answer.apply(&mut options);
    let mut episodes = Vec::new();
    for p in &a.episodes {
        episodes.push((p.display().to_string(), scenes::episode(p)?));
    }
    let map_id = episodes[0].1.meta.scenario.clone();
    let history = info.history_frames as usize;
    let workload = Workload {
        scenes: scenes::at_density(&episodes, &map_id, history, a.vehicles, &options)?,
        episodes: episodes
            .iter()
            .map(|(_, e)| e.frames.iter().map(maip::scene::Frame::to_wire).collect())
            .collect(),
        map_id,
        options,
    };
    let rate_streams = |rate: f64| a.streams.unwrap_or(((rate / 5.0).ceil() as usize).max(1));
    let mut cfg = LoadConfig {
        addr,
        transport: a.transport,
        mode: Mode::Closed { concurrency: 1 },
        duration: Duration::from_secs_f64(a.duration_s),
        warmup: Duration::from_secs_f64(a.warmup_s),
        max_requests: a.max_requests,
        timeout: Duration::from_millis(a.timeout_ms),
        max_in_flight: a.max_in_flight,
        streams: 1,
        connections: a.connections.into(),
        retry_hints: !a.ignore_retry_hints,
    };
    let (markdown, json) = if let Some(bound) = a.sweep_p99_ms {
        cfg.streams = rate_streams(a.sweep_start);
        let r = load::sweep(
            &cfg,
            &workload,
            bound,
            a.sweep_start,
            a.sweep_max,
            a.sweep_bisections,
        )
        .await?;
        (r.markdown(), serde_json::to_string_pretty(&r)?)
    } else {
        cfg.mode = match (a.rate, a.concurrency) {
            (Some(rate), _) if rate > 0.0 && rate.is_finite() => {
                cfg.streams = rate_streams(rate);
                Mode::Open { rate }
            }
            (Some(_), _) => bail!("--rate must be a positive number"),
            (None, Some(c)) if c > 0 => Mode::Closed { concurrency: c },
            (None, Some(_)) => bail!("--concurrency must be positive"),
            (None, None) => {
                bail!("give --rate (open loop), --concurrency (closed loop) or --sweep-p99-ms")
            }
        };
        let r = load::run(&cfg, &workload).await?;
        (r.markdown(), serde_json::to_string_pretty(&r)?)
    };
    print!("{markdown}");
    if let Some(out) = &a.out {
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(out.with_extension("md"), &markdown)?;
        std::fs::write(out.with_extension("json"), json + "\n")?;
        tracing::info!(out = %out.display(), "wrote .md and .json");
    }
    Ok(())
}
