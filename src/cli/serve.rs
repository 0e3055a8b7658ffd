use std::cell::Cell;
use std::time::{Duration, Instant};

use anyhow::Context;
use maip::serve::{Settings, server};

pub fn run(settings: Settings) -> anyhow::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("maip-io")
        .on_thread_park(collect_freed_memory)
        .build()
        .context("starting the async runtime")?;
    runtime.block_on(async {
        let running = server::start(&settings).await?;
        running.serve_until(server::signal()).await;
        Ok(())
    })
}

/// Least time between two collections on one async thread.
const COLLECT_EVERY: Duration = Duration::from_millis(100);

/// Has mimalloc take back what other threads freed of this thread's memory and return what
/// is then empty to the OS, when the thread runs out of work (at most every
/// [`COLLECT_EVERY`]). A request body's buffers are allocated on the thread that reads the
/// connection and freed on the one that ran the handler; mimalloc queues such a free for the
/// owning thread, which takes it only when it next allocates, so an async thread that then
/// slept kept it resident: after four refused 3.9 MB JSON bodies (scripts/hostile-bodies.py)
/// 25–35 MiB against 24 before, over 20 % more in 8 of 11 runs; collected here, 26–28 against
/// 26 in 6 of 6. Forced (`true`): unforced, 26–31. At most every 100 ms, not less often: a
/// thread that skips its collection (too soon after the last) and then sleeps keeps what it
/// holds — every 1 s, 33 MiB in one run of four. Its cost under overload: docs/service.md,
/// "Overload".
fn collect_freed_memory() {
    thread_local! {
        static LAST: Cell<Option<Instant>> = const { Cell::new(None) };
    }
    let now = Instant::now();
    if LAST.get().is_some_and(|t| now - t < COLLECT_EVERY) {
        return;
    }
    LAST.set(Some(now));
    // SAFETY: mimalloc's collection of the calling thread's heap takes no arguments but
    // whether to force it, and is safe to call from any thread at any time.
    #[allow(unsafe_code)]
    unsafe {
        libmimalloc_sys::mi_collect(true)
    };
}
