//! `maip health`: asks a running server's `grpc.health.v1` whether it is SERVING, and exits
//! 0 if so, 1 if not — the container's HEALTHCHECK, which needs no curl in the image. It
//! follows the server's own settings where it runs beside it: the port of `MAIP_GRPC_PORT`,
//! and TLS where `MAIP_TLS_CERT` is set (the certificate not verified, as a kubelet's probe
//! does not: the check asks the server on this host whether it is up, not who it is).
// A subcommand whose answer goes to stdout.
#![allow(clippy::print_stdout)]

use std::time::Duration;

use tonic_health::pb::health_check_response::ServingStatus;
use tonic_health::pb::{HealthCheckRequest, health_client::HealthClient};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The server's gRPC address; by default 127.0.0.1 at `MAIP_GRPC_PORT` (else 50051).
    #[arg(long, env = "MAIP_HEALTH_ADDR")]
    addr: Option<String>,
    /// Speak TLS; by default when `MAIP_TLS_CERT` is set (the server's TLS setting).
    #[arg(long)]
    tls: bool,
    /// Give up after this long, s.
    #[arg(long, default_value_t = 3.0)]
    timeout_s: f64,
}

/// The address and whether to speak TLS, from the arguments and the server's variables.
fn target(a: &Args, grpc_port: Option<&str>, tls_cert: Option<&str>) -> (String, bool) {
    let addr = a.addr.clone().unwrap_or_else(|| {
        let port = grpc_port
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .unwrap_or("50051");
        format!("127.0.0.1:{port}")
    });
    (
        addr,
        a.tls || tls_cert.is_some_and(|c| !c.trim().is_empty()),
    )
}

/// Whether the server answered SERVING in time.
pub fn run(a: Args) -> anyhow::Result<bool> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let limit = Duration::from_secs_f64(a.timeout_s.max(0.1));
    let (addr, tls) = target(
        &a,
        std::env::var("MAIP_GRPC_PORT").ok().as_deref(),
        std::env::var("MAIP_TLS_CERT").ok().as_deref(),
    );
    let serving = runtime.block_on(async {
        let check = async {
            let endpoint = tonic::transport::Endpoint::from_shared(format!("http://{addr}"))?;
            let channel = match tls {
                false => endpoint.connect().await?,
                true => {
                    let config = unverified_tls();
                    let to = addr.clone();
                    endpoint
                        .connect_with_connector(tower::service_fn(
                            move |_: tonic::transport::Uri| {
                                let (config, to) = (config.clone(), to.clone());
                                async move {
                                    let tcp = tokio::net::TcpStream::connect(&to).await?;
                                    let name = rustls::pki_types::ServerName::try_from("localhost")
                                        .expect("a valid name")
                                        .to_owned();
                                    let tls = tokio_rustls::TlsConnector::from(config)
                                        .connect(name, tcp)
                                        .await?;
                                    std::io::Result::Ok(hyper_util::rt::TokioIo::new(tls))
                                }
                            },
                        ))
                        .await?
                }
            };
            let r = HealthClient::new(channel)
                .check(HealthCheckRequest::default())
                .await?;
            anyhow::Ok(r.into_inner().status() == ServingStatus::Serving)
        };
        match tokio::time::timeout(limit, check).await {
            Ok(Ok(s)) => Ok(s),
            Ok(Err(e)) => Err(e),
            Err(_) => anyhow::bail!("no answer from {addr} within {limit:?}"),
        }
    });
    match serving {
        Ok(true) => {
            println!("SERVING");
            Ok(true)
        }
        Ok(false) => {
            println!("NOT_SERVING");
            Ok(false)
        }
        Err(e) => {
            println!("unreachable: {e:#}");
            Ok(false)
        }
    }
}

/// A TLS client that speaks h2 and takes any certificate (see the module's doc).
fn unverified_tls() -> std::sync::Arc<rustls::ClientConfig> {
    let provider = maip::serve::tls::provider();
    let mut config = rustls::ClientConfig::builder_with_provider(provider.clone())
        .with_safe_default_protocol_versions()
        .expect("ring supports the default versions")
        .dangerous()
        .with_custom_certificate_verifier(std::sync::Arc::new(AnyCertificate(provider)))
        .with_no_client_auth();
    config.alpn_protocols = vec![b"h2".to_vec()];
    std::sync::Arc::new(config)
}

/// Accepts the server's certificate unchecked, its handshake signatures checked.
#[derive(Debug)]
struct AnyCertificate(std::sync::Arc<rustls::crypto::CryptoProvider>);

impl rustls::client::danger::ServerCertVerifier for AnyCertificate {
    fn verify_server_cert(
        &self,
        _end_entity: &rustls::pki_types::CertificateDer<'_>,
        _intermediates: &[rustls::pki_types::CertificateDer<'_>],
        _server_name: &rustls::pki_types::ServerName<'_>,
        _ocsp: &[u8],
        _now: rustls::pki_types::UnixTime,
    ) -> Result<rustls::client::danger::ServerCertVerified, rustls::Error> {
        Ok(rustls::client::danger::ServerCertVerified::assertion())
    }

    fn verify_tls12_signature(
        &self,
        message: &[u8],
        cert: &rustls::pki_types::CertificateDer<'_>,
        dss: &rustls::DigitallySignedStruct,
    ) -> Result<rustls::client::danger::HandshakeSignatureValid, rustls::Error> {
        rustls::crypto::verify_tls12_signature(
            message,
            cert,
            dss,
            &self.0.signature_verification_algorithms,
        )
    }

    fn verify_tls13_signature(
        &self,
        message: &[u8],
        cert: &rustls::pki_types::CertificateDer<'_>,
        dss: &rustls::DigitallySignedStruct,
    ) -> Result<rustls::client::danger::HandshakeSignatureValid, rustls::Error> {
        rustls::crypto::verify_tls13_signature(
            message,
            cert,
            dss,
            &self.0.signature_verification_algorithms,
        )
    }

    fn supported_verify_schemes(&self) -> Vec<rustls::SignatureScheme> {
        self.0.signature_verification_algorithms.supported_schemes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check follows the server's port and TLS variables unless told otherwise.
    #[test]
    fn the_target_follows_the_servers_settings() {
        let args = |addr: Option<&str>, tls| Args {
            addr: addr.map(str::to_owned),
            tls,
            timeout_s: 1.0,
        };
        assert_eq!(
            target(&args(None, false), None, None),
            ("127.0.0.1:50051".into(), false)
        );
        assert_eq!(
            target(
                &args(None, false),
                Some("6000"),
                Some("/etc/maip/tls/tls.crt")
            ),
            ("127.0.0.1:6000".into(), true)
        );
        assert_eq!(
            target(&args(Some("10.0.0.1:7"), true), Some("6000"), None),
            ("10.0.0.1:7".into(), true)
        );
    }
}
