//! The process's own series, under Prometheus' standard names (what its client libraries
//! export): CPU seconds, resident and virtual memory, open and allowed file descriptors,
//! threads and the start time, read from `/proc` at each scrape (Linux; elsewhere none).
//! A dashboard's memory and CPU panels and an alert on descriptors near the limit need them.

/// Sets the process gauges from `/proc/self` (nothing where it cannot be read).
pub fn record() {
    #[cfg(target_os = "linux")]
    if let Some(s) = linux::read() {
        metrics::gauge!("process_cpu_seconds_total").set(s.cpu_s);
        metrics::gauge!("process_resident_memory_bytes").set(s.rss_bytes);
        metrics::gauge!("process_virtual_memory_bytes").set(s.virtual_bytes);
        metrics::gauge!("process_open_fds").set(s.open_fds);
        metrics::gauge!("process_threads").set(s.threads);
        metrics::gauge!("process_start_time_seconds").set(s.start_s);
        if let Some(max) = s.max_fds {
            metrics::gauge!("process_max_fds").set(max);
        }
    }
}

/// HELP text of the process series.
pub fn describe() {
    use metrics::describe_gauge;
    describe_gauge!(
        "process_cpu_seconds_total",
        "User and system CPU time the process has used, s"
    );
    describe_gauge!("process_resident_memory_bytes", "Resident memory, bytes");
    describe_gauge!("process_virtual_memory_bytes", "Virtual memory, bytes");
    describe_gauge!("process_open_fds", "Open file descriptors");
    describe_gauge!("process_max_fds", "The file descriptor limit (ulimit -n)");
    describe_gauge!("process_threads", "Threads of the process");
    describe_gauge!(
        "process_start_time_seconds",
        "When the process started, s since the Unix epoch"
    );
}

#[cfg(target_os = "linux")]
mod linux {
    pub struct Sample {
        pub cpu_s: f64,
        pub rss_bytes: f64,
        pub virtual_bytes: f64,
        pub open_fds: f64,
        pub max_fds: Option<f64>,
        pub threads: f64,
        pub start_s: f64,
    }

    pub fn read() -> Option<Sample> {
        let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
        // Fields after the command's closing parenthesis (the command may hold spaces), from
        // field 3 (state) on: proc(5)'s field n is index n − 3.
        let fields: Vec<&str> = stat[stat.rfind(')')? + 1..].split_whitespace().collect();
        let field = |n: usize| -> Option<f64> { fields.get(n - 3)?.parse().ok() };
        let ticks = rustix::param::clock_ticks_per_second() as f64;
        let page = rustix::param::page_size() as f64;
        let boot: f64 = std::fs::read_to_string("/proc/stat")
            .ok()?
            .lines()
            .find_map(|l| l.strip_prefix("btime ")?.trim().parse().ok())?;
        // The directory's own descriptor, open while it is read, is not counted.
        let open = std::fs::read_dir("/proc/self/fd")
            .ok()?
            .count()
            .saturating_sub(1);
        let max = rustix::process::getrlimit(rustix::process::Resource::Nofile)
            .current
            .map(|m| m as f64);
        Some(Sample {
            cpu_s: (field(14)? + field(15)?) / ticks,
            rss_bytes: field(24)? * page,
            virtual_bytes: field(23)?,
            open_fds: open as f64,
            max_fds: max,
            threads: field(20)?,
            start_s: boot + field(22)? / ticks,
        })
    }

    #[cfg(test)]
    mod tests {
        /// The figures are this process's: some memory, a few descriptors, one thread at
        /// least, started in the last day, and CPU time that grows with work.
        #[test]
        fn the_process_reads_itself() {
            let a = super::read().unwrap();
            assert!(a.rss_bytes > 1e6 && a.virtual_bytes >= a.rss_bytes);
            assert!(a.open_fds >= 3.0 && a.threads >= 1.0);
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap()
                .as_secs_f64();
            assert!(a.start_s <= now + 1.0 && a.start_s > now - 86_400.0);
            let mut x = 0u64;
            let until = std::time::Instant::now() + std::time::Duration::from_millis(300);
            while std::time::Instant::now() < until {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
            }
            std::hint::black_box(x);
            assert!(super::read().unwrap().cpu_s > a.cpu_s);
        }
    }
}
