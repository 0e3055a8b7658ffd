//! The ports' accept loop: hyper's connection builder driven directly (axum::serve sets no
//! timeouts), so that a client cannot hold the server's sockets for nothing.
//!
//! - **A cap on open connections**, both ports together ([`Connections::new`]'s `max`), below
//!   the file limit (often 1024), so the process can still open files and accept. At the cap a new
//!   connection takes the slot of the oldest connection that has not yet had a request served
//!   (one that sent nothing, or half a request head), which is closed — so idle and half-open
//!   connections can never lock good clients out; when every open connection has had a
//!   request served the new one is closed at once, before anything is read.
//! - **The first bytes within the `header_timeout`** of [`Connections::new`]: a connection that
//!   sends nothing is closed then (hyper's protocol detection would wait for ever).
//! - **HTTP/1: the request head within the same timeout**, for every request of a keep-alive
//!   connection — which is also its idle timeout.
//! - **HTTP/2: keep-alive pings** (every 20 s, 10 s to answer) close dead peers; at most 256
//!   concurrent streams and 32 KiB of headers per request, past which that call alone is
//!   refused (a 431-like stream reset) and the connection goes on — up to h2's abuse limit,
//!   4 × the list size (128 KiB), over which h2 ends the connection (GOAWAY
//!   ENHANCE_YOUR_CALM: it will not decode more); an HTTP/1 head must fit 64 KiB. The body and message size limits are the
//!   transports' own (413 / OUT_OF_RANGE).
//! - **TLS** where configured ([`super::tls`]): the handshake must finish within the same
//!   header timeout; a failed one is counted (`maip_tls_handshake_failures_total`) and closed.
//! - **Graceful shutdown**: on `stop` the listener closes, HTTP/1 connections finish their
//!   request, HTTP/2 ones get GOAWAY and finish their streams.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, Weak};
use std::time::Duration;

use axum::extract::Request;
use hyper::body::Incoming;
use hyper_util::rt::{TokioExecutor, TokioIo, TokioTimer};
use hyper_util::server::conn::auto::Builder;
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use tokio::net::TcpListener;
use tokio::sync::{Notify, Semaphore, watch};
use tokio_rustls::TlsAcceptor;
use tower::ServiceExt;

/// HTTP/2 streams a connection may have open at once.
pub const MAX_CONCURRENT_STREAMS: u32 = 256;
/// HTTP/2's header list per request, bytes. Not smaller: h2 refuses a call over it but closes
/// the connection over 4 × it, and 16 KiB put 100 KB of gRPC metadata (a client's bug, or a
/// large trace context) over that line, taking the connection's other calls down with it.
pub const MAX_HEADER_BYTES: usize = 32 << 10;
/// HTTP/1's read buffer, which bounds a request head (and is what a body is read through: not
/// so small that a 4 MB body takes thousands of reads), bytes.
const HTTP1_BUFFER_BYTES: usize = 64 << 10;
const KEEP_ALIVE_INTERVAL: Duration = Duration::from_secs(20);
const KEEP_ALIVE_TIMEOUT: Duration = Duration::from_secs(10);

/// How long the accept loop waits for an evicted connection to give its slot back.
const EVICTION_WAIT: Duration = Duration::from_millis(200);

/// What both ports allow their clients, shared between them.
#[derive(Debug, Clone)]
pub struct Connections {
    permits: Arc<Semaphore>,
    max: usize,
    header_timeout: Duration,
    /// Open connections that have not had a request served yet, oldest first.
    unproven: Arc<Mutex<VecDeque<Weak<Standing>>>>,
}

/// A connection's standing: proven once a request of it reaches the service; until then the
/// accept loop may tell it to go.
#[derive(Debug, Default)]
struct Standing {
    proven: AtomicBool,
    evict: Notify,
}

impl Connections {
    pub fn new(max: usize, header_timeout: Duration) -> Self {
        Self {
            permits: Arc::new(Semaphore::new(max)),
            max,
            header_timeout,
            unproven: Arc::default(),
        }
    }

    /// A slot for a new connection: a free one, or the slot of the oldest unproven
    /// connection, told to close. `None`: every open connection is proven.
    async fn slot(&self) -> Option<tokio::sync::OwnedSemaphorePermit> {
        if let Ok(p) = self.permits.clone().try_acquire_owned() {
            return Some(p);
        }
        let victim = {
            let mut q = self.unproven.lock().expect("unproven lock");
            loop {
                match q.pop_front() {
                    Some(w) => match w.upgrade() {
                        Some(s) if !s.proven.load(Ordering::Acquire) => break Some(s),
                        _ => continue,
                    },
                    None => break None,
                }
            }
        }?;
        victim.evict.notify_one();
        tokio::time::timeout(EVICTION_WAIT, self.permits.clone().acquire_owned())
            .await
            .ok()?
            .ok()
    }

    fn register(&self) -> Arc<Standing> {
        let s = Arc::new(Standing::default());
        let mut q = self.unproven.lock().expect("unproven lock");
        // Drop the entries of connections gone or proven, so the queue stays as long as the
        // unproven connections are many.
        if q.len() >= self.max {
            q.retain(|w| {
                w.upgrade()
                    .is_some_and(|s| !s.proven.load(Ordering::Acquire))
            });
        }
        q.push_back(Arc::downgrade(&s));
        s
    }
}

/// A connection's slot under the cap, and its place in `maip_connections_open`, for as long as
/// it lives.
struct Open {
    port: &'static str,
    _permit: tokio::sync::OwnedSemaphorePermit,
}

impl Drop for Open {
    fn drop(&mut self) {
        metrics::gauge!("maip_connections_open", "port" => self.port).decrement(1.0);
    }
}

fn builder(header_timeout: Duration) -> Builder<TokioExecutor> {
    let mut b = Builder::new(TokioExecutor::new());
    b.http1()
        .timer(TokioTimer::new())
        .header_read_timeout(header_timeout)
        .max_buf_size(HTTP1_BUFFER_BYTES);
    b.http2()
        .timer(TokioTimer::new())
        .keep_alive_interval(KEEP_ALIVE_INTERVAL)
        .keep_alive_timeout(KEEP_ALIVE_TIMEOUT)
        .max_concurrent_streams(MAX_CONCURRENT_STREAMS)
        .max_header_list_size(MAX_HEADER_BYTES as u32);
    b
}

/// Serves `router` on `listener` until `stop` turns true, then drains its connections.
/// `port` names it in logs and metrics ("http", "grpc"); with `tls`, every connection is TLS.
pub async fn serve(
    port: &'static str,
    listener: TcpListener,
    router: axum::Router,
    connections: Connections,
    tls: Option<TlsAcceptor>,
    mut stop: watch::Receiver<bool>,
) -> std::io::Result<()> {
    let builder = Arc::new(builder(connections.header_timeout));
    let graceful = GracefulShutdown::new();
    loop {
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(a) => a,
                Err(e) => {
                    // Out of file descriptors, or a connection reset before it was accepted:
                    // wait a moment rather than spin.
                    tracing::warn!(port, error = %e, "accept failed");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            _ = async { stop.wait_for(|s| *s).await.map(|_| ()) } => break,
        };
        let had_room = connections.permits.available_permits() > 0;
        let Some(permit) = connections.slot().await else {
            metrics::counter!("maip_connections_refused_total", "port" => port).increment(1);
            tracing::debug!(port, %peer, max = connections.max, "over the connection limit: closed");
            drop(stream);
            continue;
        };
        if !had_room {
            metrics::counter!("maip_connections_evicted_total", "port" => port).increment(1);
        }
        let standing = connections.register();
        // No Nagle: an answer goes out in several writes (HTTP/2: headers, data, trailers),
        // and holding the last one back until the client's delayed ACK costs ~40 ms per call.
        if let Err(e) = stream.set_nodelay(true) {
            tracing::warn!(error = %e, "TCP_NODELAY not set");
        }
        let proof = standing.clone();
        let service =
            TowerToHyperService::new(router.clone().map_request(move |r: Request<Incoming>| {
                proof.proven.store(true, Ordering::Release);
                r.map(axum::body::Body::new)
            }));
        let builder = builder.clone();
        let timeout = connections.header_timeout;
        let watcher = graceful.watcher();
        let tls = tls.clone();
        metrics::gauge!("maip_connections_open", "port" => port).increment(1.0);
        tokio::spawn(async move {
            // Released, and counted out, however the connection ends.
            let _open = Open {
                port,
                _permit: permit,
            };
            // The first bytes, or nothing is served (hyper's protocol detection has no timer).
            let mut first = [0u8; 1];
            let peeked = tokio::select! {
                p = tokio::time::timeout(timeout, stream.peek(&mut first)) => p,
                _ = standing.evict.notified() => {
                    tracing::debug!(port, %peer, "silent at the connection cap: evicted");
                    return;
                }
            };
            match peeked {
                Ok(Ok(n)) if n > 0 => {}
                _ => {
                    tracing::debug!(port, %peer, "nothing sent in time: closed");
                    return;
                }
            }
            let Some(tls) = tls else {
                drive(port, peer, stream, service, &builder, watcher, &standing).await;
                return;
            };
            let handshake = tokio::select! {
                h = tokio::time::timeout(timeout, tls.accept(stream)) => h,
                _ = standing.evict.notified() => {
                    tracing::debug!(port, %peer, "in the TLS handshake at the connection cap: evicted");
                    return;
                }
            };
            match handshake {
                Ok(Ok(stream)) => {
                    drive(port, peer, stream, service, &builder, watcher, &standing).await
                }
                Ok(Err(e)) => {
                    metrics::counter!("maip_tls_handshake_failures_total", "port" => port)
                        .increment(1);
                    tracing::debug!(port, %peer, error = %e, "TLS handshake failed");
                }
                Err(_) => {
                    metrics::counter!("maip_tls_handshake_failures_total", "port" => port)
                        .increment(1);
                    tracing::debug!(port, %peer, "TLS handshake not finished in time: closed");
                }
            }
        });
    }
    drop(listener);
    graceful.shutdown().await;
    Ok(())
}

/// Serves one connection (plain or TLS) until it ends, the server drains it, or — while none of
/// its requests has been served — the accept loop evicts it.
async fn drive<I, S>(
    port: &'static str,
    peer: std::net::SocketAddr,
    io: I,
    service: S,
    builder: &Builder<TokioExecutor>,
    watcher: hyper_util::server::graceful::Watcher,
    standing: &Standing,
) where
    I: tokio::io::AsyncRead + tokio::io::AsyncWrite + Unpin + Send + 'static,
    S: hyper::service::Service<Request<Incoming>, Response = axum::response::Response>
        + Clone
        + Send
        + 'static,
    S::Future: Send + 'static,
    S::Error: Into<Box<dyn std::error::Error + Send + Sync>>,
{
    let conn = builder.serve_connection_with_upgrades(TokioIo::new(io), service);
    let conn = watcher.watch(conn.into_owned());
    tokio::pin!(conn);
    loop {
        tokio::select! {
            ended = &mut conn => {
                if let Err(e) = ended {
                    tracing::debug!(port, %peer, error = %e, "connection ended");
                }
                break;
            }
            // Told to go while no request of it has been served: dropping the connection
            // closes it.
            _ = standing.evict.notified(), if !standing.proven.load(Ordering::Acquire) => {
                if !standing.proven.load(Ordering::Acquire) {
                    tracing::debug!(port, %peer, "no request yet at the connection cap: evicted");
                    break;
                }
            }
        }
    }
}
