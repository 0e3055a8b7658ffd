//! Both transports in one process over one engine, and their orderly end: readiness goes
//! false, listeners stop accepting, admitted requests are answered, and after the grace
//! period whatever is left is dropped.

use std::future::Future;
use std::net::SocketAddr;

use std::time::Duration;

use tokio::net::TcpListener;
use tokio::sync::watch;
use tokio::task::JoinHandle;

use super::engine::Engine;
use super::listen::{self, Connections};
use super::maps::{MapLoadError, MapRegistry};
use super::settings::Settings;
use crate::model::{Artifact, ArtifactError};

#[derive(Debug, thiserror::Error)]
pub enum StartError {
    #[error("settings: {0}")]
    Settings(String),
    #[error("loading the model {path}: {source}")]
    Model { path: String, source: ArtifactError },
    #[error("loading the maps: {0}")]
    Maps(#[from] MapLoadError),
    #[error("binding {what} on {addr}: {source}")]
    Bind {
        what: &'static str,
        addr: SocketAddr,
        source: std::io::Error,
    },
    #[error("TLS: {0}")]
    Tls(#[from] super::tls::TlsError),
    #[error("the backend: {0}")]
    Backend(#[from] super::settings::BackendError),
    #[error("starting the model worker: {0}")]
    Worker(std::io::Error),
}

/// A started server.
pub struct Running {
    pub http_addr: SocketAddr,
    pub grpc_addr: SocketAddr,
    pub engine: Engine,
    stop: watch::Sender<bool>,
    http: JoinHandle<std::io::Result<()>>,
    grpc: JoinHandle<std::io::Result<()>>,
    grace: std::time::Duration,
    drain_delay: std::time::Duration,
}

/// Loads the model and maps, starts the engine and binds both ports. Returns at once; the
/// engine turns ready once the model worker has cached every map's static features.
pub async fn start(settings: &Settings) -> Result<Running, StartError> {
    settings.check().map_err(StartError::Settings)?;
    let _ = super::telemetry::prometheus();
    let device = settings.backend.device()?;
    let artifact =
        Artifact::load(&settings.model, &device).map_err(|source| StartError::Model {
            path: settings.model.display().to_string(),
            source,
        })?;
    let maps = MapRegistry::load(&settings.maps, &artifact.meta)?;
    super::telemetry::build_info(artifact.meta.model.kind.name(), &artifact.meta.version);
    tracing::info!(
        model = %artifact.meta.model.kind,
        version = %artifact.meta.version,
        commit = super::telemetry::COMMIT,
        backend = settings.backend.name(),
        host_simd = crate::model::simd::Simd::selected().name(),
        maps = ?maps.ids(),
        "model loaded"
    );
    let engine =
        Engine::start(artifact, device, maps, settings.engine()).map_err(StartError::Worker)?;
    // gRPC messages are counted against these before they are decoded.
    maip_api::prescan::set_limits(engine.limits().history, settings.max_entities);
    let bind = |what: &'static str, port: u16| async move {
        let addr = SocketAddr::new(settings.host, port);
        TcpListener::bind(addr)
            .await
            .map_err(|source| StartError::Bind { what, addr, source })
    };
    let http_listener = bind("HTTP", settings.http_port).await?;
    let grpc_listener = bind("gRPC", settings.grpc_port).await?;
    let local = |l: &TcpListener, what, addr| {
        l.local_addr()
            .map_err(|source| StartError::Bind { what, addr, source })
    };
    let http_addr = local(
        &http_listener,
        "HTTP",
        SocketAddr::new(settings.host, settings.http_port),
    )?;
    let grpc_addr = local(
        &grpc_listener,
        "gRPC",
        SocketAddr::new(settings.host, settings.grpc_port),
    )?;
    let (stop, stopped) = watch::channel(false);
    let connections = Connections::new(
        settings.max_connections,
        Duration::from_millis(settings.header_timeout_ms),
    );
    let tls = match (&settings.tls_cert, &settings.tls_key) {
        (Some(cert), Some(key)) => Some(tokio_rustls::TlsAcceptor::from(
            super::tls::server_config(cert, key)?,
        )),
        _ => None,
    };
    let router = super::http::router(
        engine.clone(),
        super::http::HttpOptions {
            limits: super::http::BodyLimits::new(settings.max_body_bytes, settings.max_net_bytes),
            body_timeout: Duration::from_millis(settings.body_timeout_ms),
            keys: settings.api_keys(),
            cors_allow_origins: settings.cors_allow_origins.clone(),
        },
    );
    let http = tokio::spawn(listen::serve(
        "http",
        http_listener,
        router,
        connections.clone(),
        tls.clone(),
        stopped.clone(),
    ));
    // gRPC on its own port, served by hyper through axum (HTTP/2 without TLS) rather than
    // tonic's transport: tonic's server answers an expired `grpc-timeout` with CANCELLED on
    // its own timer, racing the engine's deadline, which answers DEADLINE_EXCEEDED as gRPC
    // defines.
    let routes = super::grpc::routes(
        engine.clone(),
        settings.api_keys(),
        settings.max_body_bytes,
        settings.max_net_bytes,
        settings.grpc_answer_compression,
    )
    .await;
    let grpc = tokio::spawn(listen::serve(
        "grpc",
        grpc_listener,
        super::grpc::router(routes),
        connections.clone(),
        tls.clone(),
        stopped,
    ));
    if settings.map_store_rescan_s > 0.0 {
        tokio::spawn(rescan_store(
            engine.clone(),
            Duration::from_secs_f64(settings.map_store_rescan_s),
        ));
    }
    tracing::info!(
        http = %http_addr,
        grpc = %grpc_addr,
        tls = tls.is_some(),
        api_keys = settings.api_keys().required(),
        "listening"
    );
    Ok(Running {
        http_addr,
        grpc_addr,
        engine,
        stop,
        http,
        grpc,
        grace: settings.grace_period(),
        drain_delay: Duration::from_secs_f64(settings.drain_delay_s),
    })
}

impl Running {
    /// Runs until `signal` resolves, then shuts down in order.
    pub async fn serve_until(self, signal: impl Future<Output = ()>) {
        signal.await;
        self.shutdown().await;
    }

    /// Readiness false, go on accepting for the drain delay (load balancers notice), stop
    /// accepting, answer what was admitted (at most the grace period).
    pub async fn shutdown(self) {
        self.engine.begin_shutdown();
        if !self.drain_delay.is_zero() {
            tracing::info!(
                delay_s = self.drain_delay.as_secs_f64(),
                "readiness is false; still accepting while load balancers notice"
            );
            tokio::time::sleep(self.drain_delay).await;
        }
        tracing::info!(in_flight = self.engine.in_flight(), "shutting down");
        let _ = self.stop.send(true);
        let both = async {
            let (h, g) = tokio::join!(self.http, self.grpc);
            if let Ok(Err(e)) = h {
                tracing::error!(error = %e, "HTTP server");
            }
            if let Ok(Err(e)) = g {
                tracing::error!(error = %e, "gRPC server");
            }
        };
        if tokio::time::timeout(self.grace, both).await.is_err() {
            tracing::warn!(
                grace_s = self.grace.as_secs_f64(),
                "grace period over; dropping what is left"
            );
        } else {
            tracing::info!("drained");
        }
    }
}

/// Reads the map store again every `every` until shutdown begins.
async fn rescan_store(engine: Engine, every: Duration) {
    let mut tick = tokio::time::interval(every);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    tick.tick().await;
    loop {
        tokio::select! {
            _ = tick.tick() => {}
            () = engine.stopping() => return,
        }
        match engine.rescan_store().await {
            Ok(s) if s.added + s.replaced + s.removed > 0 => tracing::info!(
                added = s.added,
                replaced = s.replaced,
                removed = s.removed,
                "map store changed"
            ),
            Ok(_) => {}
            Err(e) => tracing::warn!(error = %e, "cannot read the map store"),
        }
    }
}

/// Resolves on SIGTERM or SIGINT, logging which.
pub async fn signal() {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{SignalKind, signal};
        match (
            signal(SignalKind::terminate()),
            signal(SignalKind::interrupt()),
        ) {
            (Ok(mut term), Ok(mut int)) => {
                tokio::select! {
                    _ = term.recv() => tracing::info!(signal = "SIGTERM", "signal received"),
                    _ = int.recv() => tracing::info!(signal = "SIGINT", "signal received"),
                }
                return;
            }
            (Err(e), _) | (_, Err(e)) => {
                tracing::warn!(error = %e, "cannot watch signals; Ctrl-C only")
            }
        }
    }
    let _ = tokio::signal::ctrl_c().await;
    tracing::info!(signal = "SIGINT", "signal received");
}
