//! TLS for both ports (rustls, ring): a certificate chain and its private key from PEM files.
//! ALPN offers HTTP/2 and HTTP/1.1, so gRPC clients get h2 and curl either; a port serves TLS
//! only, never both (a plaintext request to a TLS port fails its handshake and is closed).
//!
//! **Rotation without a restart**: a handshake at least [`RECHECK`] after the last look
//! checks the files' modification times; when they changed (cert-manager renewing a
//! Secret, an operator replacing the files) the pair is read again and, if it loads and the
//! key matches the certificate, serves every later handshake. A pair that does not load (half
//! written, mismatched) is logged and the previous one kept; connections already open keep
//! theirs.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime};

use rustls::crypto::CryptoProvider;
use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer};
use rustls::server::{ClientHello, ResolvesServerCert};
use rustls::sign::CertifiedKey;

/// How often, at most, a handshake looks at the files again.
pub const RECHECK: Duration = Duration::from_secs(1);

#[derive(Debug, thiserror::Error)]
pub enum TlsError {
    #[error("reading the TLS certificate {path}: {message}")]
    Certificate { path: PathBuf, message: String },
    #[error("reading the TLS private key {path}: {message}")]
    Key { path: PathBuf, message: String },
    #[error("the TLS certificate and key do not make a server configuration: {0}")]
    Config(String),
}

/// ring, not rustls's default aws-lc-rs: no C library to build beside it. rustls 0.23.48
/// deprecates it for lacking post-quantum key exchange (X25519MLKEM768); classical ECDHE is
/// what clients get here.
#[allow(deprecated)]
pub fn provider() -> Arc<CryptoProvider> {
    Arc::new(rustls::crypto::ring::default_provider())
}

/// The pair read from the files, with their modification times.
fn load(
    cert: &Path,
    key: &Path,
    provider: &CryptoProvider,
) -> Result<(Arc<CertifiedKey>, Stamps), TlsError> {
    let stamps = Stamps::of(cert, key);
    let chain: Vec<CertificateDer<'static>> = CertificateDer::pem_file_iter(cert)
        .and_then(|it| it.collect::<Result<_, _>>())
        .map_err(|e| TlsError::Certificate {
            path: cert.to_owned(),
            message: e.to_string(),
        })?;
    if chain.is_empty() {
        return Err(TlsError::Certificate {
            path: cert.to_owned(),
            message: "no CERTIFICATE block in it".into(),
        });
    }
    let der = PrivateKeyDer::from_pem_file(key).map_err(|e| TlsError::Key {
        path: key.to_owned(),
        message: e.to_string(),
    })?;
    let certified = CertifiedKey::from_der(chain, der, provider)
        .map_err(|e| TlsError::Config(e.to_string()))?;
    Ok((Arc::new(certified), stamps))
}

/// The files' modification times (`None` where one cannot be read).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Stamps(Option<SystemTime>, Option<SystemTime>);

impl Stamps {
    fn of(cert: &Path, key: &Path) -> Self {
        let m = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
        Self(m(cert), m(key))
    }
}

#[derive(Debug)]
struct Current {
    key: Arc<CertifiedKey>,
    stamps: Stamps,
    checked: Instant,
}

/// The certificate every handshake gets, read again when its files change.
#[derive(Debug)]
pub struct Reloading {
    cert: PathBuf,
    key: PathBuf,
    provider: Arc<CryptoProvider>,
    current: Mutex<Current>,
}

impl Reloading {
    /// The pair now, or why it does not load.
    pub fn new(cert: &Path, key: &Path) -> Result<Self, TlsError> {
        let provider = provider();
        let (loaded, stamps) = load(cert, key, &provider)?;
        Ok(Self {
            cert: cert.to_owned(),
            key: key.to_owned(),
            provider,
            current: Mutex::new(Current {
                key: loaded,
                stamps,
                checked: Instant::now(),
            }),
        })
    }

    /// The pair to serve, looking at the files first when [`RECHECK`] has passed.
    fn get(&self) -> Arc<CertifiedKey> {
        let mut cur = self.current.lock().expect("the TLS lock");
        if cur.checked.elapsed() >= RECHECK {
            cur.checked = Instant::now();
            let now = Stamps::of(&self.cert, &self.key);
            if now != cur.stamps {
                match load(&self.cert, &self.key, &self.provider) {
                    Ok((key, stamps)) => {
                        cur.key = key;
                        cur.stamps = stamps;
                        metrics::counter!("maip_tls_reloads_total").increment(1);
                        tracing::info!(cert = %self.cert.display(), "TLS certificate reloaded");
                    }
                    Err(e) => {
                        // Retried at the next look: a file written in two steps loads then.
                        tracing::warn!(error = %e, "the changed TLS files do not load; serving the previous pair");
                    }
                }
            }
        }
        cur.key.clone()
    }
}

impl ResolvesServerCert for Reloading {
    fn resolve(&self, _: ClientHello<'_>) -> Option<Arc<CertifiedKey>> {
        Some(self.get())
    }
}

/// The server's TLS configuration from `cert` (PEM: the leaf first, then its intermediates)
/// and `key` (PEM: PKCS#8, PKCS#1 or SEC1), reloaded as the module says.
pub fn server_config(cert: &Path, key: &Path) -> Result<Arc<rustls::ServerConfig>, TlsError> {
    let resolver = Reloading::new(cert, key)?;
    let mut config = rustls::ServerConfig::builder_with_provider(resolver.provider.clone())
        .with_safe_default_protocol_versions()
        .map_err(|e| TlsError::Config(e.to_string()))?
        .with_no_client_auth()
        .with_cert_resolver(Arc::new(resolver));
    config.alpn_protocols = vec![b"h2".to_vec(), b"http/1.1".to_vec()];
    Ok(Arc::new(config))
}
