//! `maip serve`'s settings: every one a flag and a `MAIP_…` environment variable.

use std::net::IpAddr;
use std::path::PathBuf;
use std::time::Duration;

use burn::tensor::Device;

use super::backlog::QueueBudget;
use super::engine::EngineConfig;
use super::validate::Limits;
use super::worker::BatchConfig;
pub use crate::infer::Convolutions;

/// Where the network runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Backend {
    /// burn-ndarray on the CPU.
    Cpu,
    /// burn's flex CPU backend. Needs a build with `--features flex` (or `train`).
    Flex,
    /// burn-wgpu (WGSL shaders) on the best adapter wgpu finds: a GPU, or a software Vulkan
    /// such as Mesa's lavapipe. Needs a build with `--features wgpu`.
    Wgpu,
}

/// A gRPC answer's compression (`--grpc-answer-compression`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AnswerCompression {
    None,
    Gzip,
    Zstd,
}

impl AnswerCompression {
    /// tonic's encoding, none for `None`.
    pub fn encoding(self) -> Option<tonic::codec::CompressionEncoding> {
        match self {
            Self::None => None,
            Self::Gzip => Some(tonic::codec::CompressionEncoding::Gzip),
            Self::Zstd => Some(tonic::codec::CompressionEncoding::Zstd),
        }
    }
}

/// Why a backend's device could not be had.
#[derive(Debug, thiserror::Error)]
pub enum BackendError {
    #[error("this build has no {0} backend: build with `cargo build --release --features {0}`")]
    NotBuilt(&'static str),
    #[error("no wgpu adapter: {0}")]
    Wgpu(String),
}

impl Backend {
    pub fn name(self) -> &'static str {
        match self {
            Self::Cpu => "cpu",
            Self::Flex => "flex",
            Self::Wgpu => "wgpu",
        }
    }

    /// The backend's device. wgpu is initialised here (once per process), so that a machine
    /// without an adapter fails at start-up with wgpu's reason rather than at the first
    /// request.
    #[allow(deprecated)] // burn 0.22 deprecates NdArray in favour of flex; we serve and measure both
    pub fn device(self) -> Result<Device, BackendError> {
        match self {
            Self::Cpu => Ok(Device::ndarray()),
            #[cfg(feature = "flex")]
            Self::Flex => Ok(Device::flex()),
            #[cfg(not(feature = "flex"))]
            Self::Flex => Err(BackendError::NotBuilt("flex")),
            #[cfg(feature = "wgpu")]
            Self::Wgpu => {
                // burn registers the wgpu runtime once per process (a second `init` fails
                // with "Service already initialized"): later calls get the first's device.
                static WGPU: std::sync::OnceLock<Result<Device, String>> =
                    std::sync::OnceLock::new();
                WGPU.get_or_init(|| Device::wgpu_options().init().map_err(|e| e.to_string()))
                    .clone()
                    .map_err(BackendError::Wgpu)
            }
            #[cfg(not(feature = "wgpu"))]
            Self::Wgpu => Err(BackendError::NotBuilt("wgpu")),
        }
    }
}

#[derive(Debug, Clone, clap::Args)]
pub struct Settings {
    /// Address both ports listen on.
    #[arg(long, env = "MAIP_HOST", default_value = "0.0.0.0")]
    pub host: IpAddr,
    /// HTTP/JSON port (0: any free port).
    #[arg(long, env = "MAIP_HTTP_PORT", default_value_t = 8080)]
    pub http_port: u16,
    /// gRPC port (0: any free port).
    #[arg(long, env = "MAIP_GRPC_PORT", default_value_t = 50051)]
    pub grpc_port: u16,
    /// Model artifact directory.
    #[arg(long, env = "MAIP_MODEL", default_value = "models/maip-family")]
    pub model: PathBuf,
    /// Scenario directories whose maps are served, or directories of them (comma-separated in
    /// the variable); by default every shipped map.
    #[arg(
        long = "map",
        env = "MAIP_MAPS",
        value_delimiter = ',',
        default_value = "scenarios"
    )]
    pub maps: Vec<PathBuf>,
    #[arg(long, env = "MAIP_BACKEND", value_enum, default_value_t = Backend::Cpu)]
    pub backend: Backend,
    /// Most vehicles in one forward pass of the model worker (requests are batched up to
    /// it). The default host path runs each request's pass on its own rasterising thread and
    /// does not batch.
    #[arg(long, env = "MAIP_MAX_BATCH_VEHICLES", default_value_t = 128)]
    pub max_batch_vehicles: usize,
    /// How long the worker waits for more requests to batch, ms (0: only what is queued).
    #[arg(long, env = "MAIP_MAX_QUEUE_DELAY_MS", default_value_t = 0)]
    pub max_queue_delay_ms: u64,
    /// How CNN2's and CNN3's convolutions run: from the rasters' non-zero cells on the host
    /// (sparse), or burn's dense convolutions on the backend (dense).
    #[arg(long, env = "MAIP_CONVOLUTIONS", value_enum, default_value_t = Convolutions::Sparse)]
    pub convolutions: Convolutions,
    /// Requests admitted at once; more are refused with 429 / RESOURCE_EXHAUSTED.
    #[arg(long, env = "MAIP_MAX_CONCURRENT_REQUESTS", default_value_t = 64)]
    pub max_concurrent_requests: usize,
    /// Requests waiting for the model; more are refused with 429 / RESOURCE_EXHAUSTED.
    #[arg(long, env = "MAIP_QUEUE_CAPACITY", default_value_t = 64)]
    pub queue_capacity: usize,
    /// The longest a request may expect to wait behind those admitted before it, ms (the
    /// vehicles ahead at the measured drain rate); a request over it, or over its own
    /// deadline, is refused at once with 429 / RESOURCE_EXHAUSTED and a retry hint. 0: no
    /// budget (deadlines still hold).
    #[arg(long, env = "MAIP_MAX_QUEUE_MS", default_value_t = 50)]
    pub max_queue_ms: u64,
    /// The budget within `--standing-interval-ms` of a refusal by the budget, ms: once the
    /// backlog has outgrown `--max-queue-ms`, requests are held to this shorter wait until an
    /// interval passes without refusals, so that under sustained overload admitted requests
    /// stay fast while a burst at moderate load gets the whole `--max-queue-ms` (at most it).
    #[arg(long, env = "MAIP_STANDING_QUEUE_MS", default_value_t = 10)]
    pub standing_queue_ms: u64,
    /// How long the shorter budget holds after the last refusal by a budget, ms.
    #[arg(long, env = "MAIP_STANDING_INTERVAL_MS", default_value_t = 100)]
    pub standing_interval_ms: u64,
    /// Niceness added to the threads that rasterise and run the model (Linux), so that under
    /// overload the transports' threads — decoding, refusing, answering — run ahead of them.
    /// 0: the same priority as the rest.
    #[arg(long, env = "MAIP_COMPUTE_NICE", default_value_t = 19,
        value_parser = clap::value_parser!(u8).range(0..=19))]
    pub compute_nice: u8,
    /// K when a request gives none.
    #[arg(long, env = "MAIP_DEFAULT_SAMPLES", default_value_t = 20)]
    pub default_samples: u32,
    #[arg(long, env = "MAIP_MAX_SAMPLES", default_value_t = 100)]
    pub max_samples: u32,
    /// Vehicles plus pedestrians per frame.
    #[arg(long, env = "MAIP_MAX_ENTITIES", default_value_t = 256)]
    pub max_entities: usize,
    /// Open connections, both ports together; past it a new one is closed at once (keep it
    /// below the process's file limit, `ulimit -n`).
    #[arg(long, env = "MAIP_MAX_CONNECTIONS", default_value_t = 768)]
    pub max_connections: usize,
    /// A connection's first bytes, and each HTTP/1 request's head, must arrive within this,
    /// ms; else the connection is closed (an idle keep-alive connection too).
    #[arg(long, env = "MAIP_HEADER_TIMEOUT_MS", default_value_t = 5000)]
    pub header_timeout_ms: u64,
    /// An HTTP request's body must have arrived whole within this after its head, ms; else
    /// the answer is 408 and the connection is closed.
    #[arg(long, env = "MAIP_BODY_TIMEOUT_MS", default_value_t = 15000)]
    pub body_timeout_ms: u64,
    /// How gRPC answers are compressed for a client that accepts the encoding (none: never).
    /// Compressed requests are read either way. Off by default: grpcio and other clients
    /// accept gzip on every call without asking for it, and gzip costs more than the bytes it
    /// saves on a LAN — a 46-vehicle answer took a Python caller 51 ms gzipped, 12 ms
    /// plain, with the prediction itself 8 ms. Worth it on a slow link (zstd is the cheaper).
    #[arg(long, env = "MAIP_GRPC_ANSWER_COMPRESSION", value_enum,
        default_value_t = AnswerCompression::None)]
    pub grpc_answer_compression: AnswerCompression,
    /// Largest request body (HTTP) or message (gRPC), bytes.
    #[arg(long, env = "MAIP_MAX_BODY_BYTES", default_value_t = 4 << 20)]
    pub max_body_bytes: usize,
    /// After SIGTERM/SIGINT, how long the server goes on accepting with readiness already
    /// false, s: the time a load balancer's health checks need to notice and stop sending
    /// (Kubernetes' preStop hook does this job there: leave it 0).
    #[arg(long, env = "MAIP_DRAIN_DELAY_S", default_value_t = 0.0)]
    pub drain_delay_s: f64,
    /// After SIGTERM/SIGINT, how long in-flight requests get before the process exits, s.
    #[arg(long, env = "MAIP_GRACE_PERIOD_S", default_value_t = 10.0)]
    pub grace_period_s: f64,
    /// The token map administration needs (`authorization: Bearer <token>` on both ports);
    /// without one, RegisterMap / DeleteMap (PUT / DELETE /v1/maps/{id}) are refused. Prefer
    /// the variable to the flag: a flag shows in the process list.
    #[arg(long, env = "MAIP_ADMIN_TOKEN", hide_env_values = true)]
    pub admin_token: Option<String>,
    /// API keys prediction and the reads need (`authorization: Bearer <key>` on both ports;
    /// several: comma-separated in the variable, or the flag again); none: open. Health,
    /// metrics and reflection stay open; the admin token is a key too.
    #[arg(
        long = "api-key",
        env = "MAIP_API_KEY",
        value_delimiter = ',',
        hide_env_values = true
    )]
    pub api_keys: Vec<String>,
    /// Origins a browser may call the HTTP port from (CORS), comma-separated; `*` for any.
    /// None: no CORS headers, and a preflight is refused.
    #[arg(
        long = "cors-allow-origin",
        env = "MAIP_CORS_ALLOW_ORIGIN",
        value_delimiter = ','
    )]
    pub cors_allow_origins: Vec<String>,
    /// PEM certificate chain (leaf first) both ports serve TLS with; needs --tls-key.
    #[arg(long, env = "MAIP_TLS_CERT", requires = "tls_key")]
    pub tls_cert: Option<PathBuf>,
    /// PEM private key of --tls-cert.
    #[arg(long, env = "MAIP_TLS_KEY", requires = "tls_cert")]
    pub tls_key: Option<PathBuf>,
    /// Where registered maps are kept (one file each, written atomically) and read again at
    /// start-up; created when administration is on. Empty: registrations are not kept.
    #[arg(long, env = "MAIP_MAP_STORE", default_value = "map-store")]
    pub map_store: PathBuf,
    /// How often the map store is read again for entries other replicas sharing it wrote or
    /// removed, s (0: only at start-up).
    #[arg(long, env = "MAIP_MAP_STORE_RESCAN_S", default_value_t = 10.0)]
    pub map_store_rescan_s: f64,
    /// Maps whose static features (CNN1 → FC1) stay cached; past it the least recently used
    /// is evicted and rebuilt when next asked for.
    #[arg(long, env = "MAIP_MAX_CACHED_MAPS", default_value_t = 64)]
    pub max_cached_maps: usize,
    /// A registered net's size, uncompressed, bytes.
    #[arg(long, env = "MAIP_MAX_NET_BYTES", default_value_t = super::maps::register::DEFAULT_MAX_NET_BYTES)]
    pub max_net_bytes: usize,
    /// An OTLP/gRPC collector to send traces to (`http://collector:4317`): a span per request
    /// and per stage, the client's `traceparent` honoured. None: no traces.
    #[arg(long, env = "MAIP_OTLP_ENDPOINT")]
    pub otlp_endpoint: Option<String>,
    /// Logs as JSON lines (else human-readable).
    #[arg(long, env = "MAIP_LOG_JSON")]
    pub log_json: bool,
}

impl Settings {
    /// Every default, as `maip serve` with no flags has them.
    pub fn defaults() -> Self {
        #[derive(clap::Parser)]
        struct P {
            #[command(flatten)]
            s: Settings,
        }
        <P as clap::Parser>::parse_from(["serve"]).s
    }

    /// The defaults on 127.0.0.1 with ports the OS picks, serving the model and map shipped
    /// under `root` (a checkout): what tests and embedders start.
    pub fn local(root: &std::path::Path) -> Self {
        let mut s = Self::defaults();
        s.host = IpAddr::from([127, 0, 0, 1]);
        s.http_port = 0;
        s.grpc_port = 0;
        s.model = root.join("models/maip-family");
        s.maps = vec![root.join("scenarios/intersection")];
        s.map_store = PathBuf::new();
        s
    }

    pub fn check(&self) -> Result<(), String> {
        let positive = [
            ("max-batch-vehicles", self.max_batch_vehicles),
            ("max-concurrent-requests", self.max_concurrent_requests),
            ("queue-capacity", self.queue_capacity),
            ("max-entities", self.max_entities),
            ("max-body-bytes", self.max_body_bytes),
            ("max-connections", self.max_connections),
            ("header-timeout-ms", self.header_timeout_ms as usize),
            ("body-timeout-ms", self.body_timeout_ms as usize),
            ("max-samples", self.max_samples as usize),
            ("max-cached-maps", self.max_cached_maps),
            ("max-net-bytes", self.max_net_bytes),
            ("default-samples", self.default_samples as usize),
        ];
        for (name, v) in positive {
            if v == 0 {
                return Err(format!("--{name} must be positive"));
            }
        }
        if self.default_samples > self.max_samples {
            return Err(format!(
                "--default-samples {} is over --max-samples {}",
                self.default_samples, self.max_samples
            ));
        }
        if !(self.grace_period_s.is_finite() && self.grace_period_s >= 0.0) {
            return Err("--grace-period-s must be a non-negative number".into());
        }
        if !(self.drain_delay_s.is_finite() && (0.0..=3600.0).contains(&self.drain_delay_s)) {
            return Err("--drain-delay-s must be a number of seconds in [0, 3600]".into());
        }
        if self.tls_cert.is_some() != self.tls_key.is_some() {
            return Err("--tls-cert and --tls-key go together".into());
        }
        for origin in &self.cors_allow_origins {
            if origin != "*" && axum::http::HeaderValue::from_str(origin).is_err() {
                return Err(format!(
                    "--cors-allow-origin {origin:?} is not a header value"
                ));
            }
        }
        if self.maps.is_empty() {
            return Err("give at least one --map".into());
        }
        if !(self.map_store_rescan_s.is_finite()
            && (0.0..=86400.0).contains(&self.map_store_rescan_s))
        {
            return Err("--map-store-rescan-s must be a number of seconds in [0, 86400]".into());
        }
        Ok(())
    }

    /// The keys prediction needs (with the admin token among them).
    pub fn api_keys(&self) -> super::access::ApiKeys {
        let admin = self.admin_token();
        super::access::ApiKeys::new(self.api_keys.iter().map(String::as_str), admin.as_deref())
    }

    /// The admin token; an empty one is none (administration off).
    fn admin_token(&self) -> Option<String> {
        self.admin_token.clone().filter(|t| !t.is_empty())
    }

    pub fn grace_period(&self) -> Duration {
        Duration::from_secs_f64(self.grace_period_s)
    }

    pub fn engine(&self) -> EngineConfig {
        EngineConfig {
            limits: Limits {
                // The model's T_h replaces this when the engine starts.
                history: 0,
                max_entities: self.max_entities,
                default_samples: self.default_samples,
                max_samples: self.max_samples,
            },
            max_concurrent_requests: self.max_concurrent_requests,
            queue_capacity: self.queue_capacity,
            queue_budget: (self.max_queue_ms > 0).then(|| QueueBudget {
                burst: Duration::from_millis(self.max_queue_ms),
                standing: Duration::from_millis(self.standing_queue_ms),
                interval: Duration::from_millis(self.standing_interval_ms),
            }),
            compute_nice: self.compute_nice,
            batch: BatchConfig {
                max_batch_vehicles: self.max_batch_vehicles,
                max_queue_delay: Duration::from_millis(self.max_queue_delay_ms),
            },
            convolutions: self.convolutions,
            backend: self.backend.name().to_owned(),
            max_cached_maps: std::num::NonZeroUsize::new(self.max_cached_maps)
                .unwrap_or(std::num::NonZeroUsize::MIN),
            admin_token: self.admin_token(),
            // A store is read where one exists, and made only where maps can be registered.
            map_store: (!self.map_store.as_os_str().is_empty()
                && (self.map_store.exists() || self.admin_token().is_some()))
            .then(|| self.map_store.clone()),
            max_net_bytes: self.max_net_bytes,
        }
    }
}
