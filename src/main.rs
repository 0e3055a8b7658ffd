//! The `maip` command line.
#![forbid(unsafe_code)]

mod cli;

use std::process::ExitCode;

use clap::Parser;

/// mimalloc rather than glibc's malloc: the engine allocates and frees many small buffers per
/// request on several threads (`Cargo.toml` gives the measurement).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> anyhow::Result<ExitCode> {
    let args = cli::Cli::parse();
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let logs = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr);
    if args.log_json() {
        logs.json().with_current_span(true).init();
    } else {
        logs.init();
    }
    Ok(if cli::run(args)? {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
