//! The `maip` command line.
#![deny(unsafe_code)]

mod cli;

use std::process::ExitCode;

use clap::Parser;

/// mimalloc rather than glibc's malloc: the engine allocates and frees many small buffers per
/// request on several threads (`Cargo.toml` gives the measurement).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// matrixmultiply (NdArray's sgemm) splits a product over a thread of its own once
/// m·k + k·n ≥ 2¹⁵ — FC2 over 36 or more vehicles, a sparse layer with many active cells —
/// and that thread spins while it waits. In the service every core is already busy
/// (rasterisers, the model worker), so the split cost a 36-vehicle pass 1.8 ms against 1.1 ms
/// without it. The crate reads this variable once, on its first product; a value the user
/// sets is kept.
fn one_thread_per_matmul() {
    if std::env::var_os("MATMUL_NUM_THREADS").is_none() {
        // SAFETY: the first statement of `main`: no other thread exists yet to read the
        // environment concurrently.
        #[allow(unsafe_code)]
        unsafe {
            std::env::set_var("MATMUL_NUM_THREADS", "1")
        };
    }
}

// mimalloc.h's `mi_option_e` (v3.3, which libmimalloc-sys 0.1.49 builds): not exported by
// libmimalloc-sys, for stability, so checked against their defaults before use.
const ARENA_EAGER_COMMIT: libmimalloc_sys::mi_option_t = 4;
const PURGE_DELAY: libmimalloc_sys::mi_option_t = 15;

/// mimalloc as a server wants it: freed memory back to the OS at once, arenas committed as
/// they are used. With mimalloc's defaults (a purge 1 s after a free, and only at some later
/// allocation; arenas committed up front on Linux) four refused 4 MB PredictStream frames left
/// the server at 64–66 MiB resident, from 37–38 MiB before them, for good; with these,
/// 22 → 31–34 → 23–24 MiB, and no measurable cost in speed (docs/service.md, "Memory goes back"). Where either
/// option is not at its default — the environment sets it (`MIMALLOC_PURGE_DELAY`,
/// `MIMALLOC_ARENA_EAGER_COMMIT`) to something else, or a mimalloc numbers its options
/// otherwise — both are left as they are.
///
/// It must run before the first allocation: that one reserves mimalloc's first arena, and
/// an arena committed up front stays resident however it is purged (set from `main`, after
/// std's start-up has allocated, the server started at 34 MiB instead of 21 and kept 41–48
/// after the same requests). So on Linux it is a constructor, run from `.init_array` before
/// std's start-up; it allocates nothing.
extern "C" fn allocator_returns_memory() {
    // SAFETY: mimalloc's option getters and setters take any option number, are safe to call
    // at any time (before its own initialisation too: a getter reads the environment itself)
    // and allocate nothing; this runs before any other thread exists.
    #[allow(unsafe_code)]
    unsafe {
        use libmimalloc_sys::{mi_option_get, mi_option_set};
        if mi_option_get(ARENA_EAGER_COMMIT) == 2 && mi_option_get(PURGE_DELAY) == 1000 {
            mi_option_set(ARENA_EAGER_COMMIT, 0);
            mi_option_set(PURGE_DELAY, 0);
            OPTIONS_SET.store(true, std::sync::atomic::Ordering::Relaxed);
        }
    }
}

/// Whether [`allocator_returns_memory`] set mimalloc's options.
static OPTIONS_SET: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// mimalloc's defaults back, for every command but `serve`: training and evaluation allocate
/// and free tensors of megabytes many times a second, and handing each back to the OS at
/// once made the kernel's page faults half of a training run's time (`perf`: 53 % of it in the
/// kernel; the family's training 86–93 samples/s, and 234 with `MIMALLOC_PURGE_DELAY=1001`,
/// which leaves mimalloc's defaults, the same losses batch for batch). Both options are read when they
/// apply (a purge's delay when it is scheduled, eager commit when an arena is reserved), so
/// setting them back here takes effect from now on.
fn allocator_keeps_memory() {
    if OPTIONS_SET.load(std::sync::atomic::Ordering::Relaxed) {
        // SAFETY: as in `allocator_returns_memory`; mimalloc's options are atomics, so
        // setting one while other threads allocate is sound.
        #[allow(unsafe_code)]
        unsafe {
            libmimalloc_sys::mi_option_set(ARENA_EAGER_COMMIT, 2);
            libmimalloc_sys::mi_option_set(PURGE_DELAY, 1000);
        }
    }
}

// SAFETY: a function in `.init_array` runs before `main` with the process single-threaded;
// this one touches only mimalloc's options (above).
#[cfg(target_os = "linux")]
#[allow(unsafe_code)]
#[used]
#[unsafe(link_section = ".init_array")]
static ALLOCATOR_OPTIONS: extern "C" fn() = allocator_returns_memory;

fn main() -> anyhow::Result<ExitCode> {
    one_thread_per_matmul();
    #[cfg(not(target_os = "linux"))]
    allocator_returns_memory();
    let args = cli::Cli::parse();
    if !args.serves() {
        allocator_keeps_memory();
    }
    use tracing_subscriber::layer::SubscriberExt;
    use tracing_subscriber::util::SubscriberInitExt;
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let (json, plain) = if args.log_json() {
        let json = tracing_subscriber::fmt::layer()
            .json()
            .with_current_span(true)
            .with_writer(std::io::stderr);
        (Some(json), None)
    } else {
        (
            None,
            Some(tracing_subscriber::fmt::layer().with_writer(std::io::stderr)),
        )
    };
    // Traces, where `serve` has a collector: kept until exit, when dropping it flushes them.
    let (otel, tracer) = match args.otlp_endpoint() {
        Some(endpoint) => {
            let (otel, tracer) = maip::serve::otel::start(endpoint)?;
            (Some(otel), Some(tracer))
        }
        None => (None, None),
    };
    tracing_subscriber::registry()
        .with(filter)
        .with(json)
        .with(plain)
        .with(tracer.map(|t| tracing_opentelemetry::layer().with_tracer(t)))
        .init();
    let ran = cli::run(args);
    drop(otel);
    Ok(match ran {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            // What went wrong and why, on one line: a user's mistake (a missing file, a bad
            // option) is not a crash, so no backtrace, whatever RUST_BACKTRACE says.
            #[allow(clippy::print_stderr)]
            {
                eprintln!("Error: {e:#}");
            }
            ExitCode::FAILURE
        }
    })
}
