//! The compute threads' scheduling priority. Rasterising and the forward pass are CPU-bound
//! and batchable; decoding a request, refusing it and writing an answer are short and
//! latency-bound. At equal priority, under overload the kernel shares the cores evenly
//! among all runnable threads, so a refusal waits behind seconds of admitted work (3×
//! overload, the server on one core: refusals answered at a p50 of 2.7–4.0 s, against
//! 1.8–1.9 ms niced). With the compute threads niced
//! the transport's threads run first whenever they have work, and the compute threads take
//! every cycle left (docs/service.md, "Overload").

/// Lowers the calling thread's priority by `by` (its niceness + `by`, at most 19). On Linux a
/// thread's niceness is its own and the threads it starts inherit it; elsewhere this does
/// nothing (there `setpriority` would lower the whole process).
pub fn lower_this_thread(by: u8) {
    if by == 0 {
        return;
    }
    #[cfg(target_os = "linux")]
    {
        use rustix::process::{getpriority_process, setpriority_process};
        let tid = Some(rustix::thread::gettid());
        let set = getpriority_process(tid)
            .and_then(|now| setpriority_process(tid, (now + i32::from(by)).min(19)));
        if let Err(e) = set {
            tracing::warn!(error = %e, "compute thread's priority not lowered");
        }
    }
}
