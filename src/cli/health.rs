//! `maip health`: asks a running server's `grpc.health.v1` whether it is SERVING, and exits
//! 0 if so, 1 if not — the container's HEALTHCHECK, which needs no curl in the image.
// A subcommand whose answer goes to stdout.
#![allow(clippy::print_stdout)]

use std::time::Duration;

use tonic_health::pb::health_check_response::ServingStatus;
use tonic_health::pb::{HealthCheckRequest, health_client::HealthClient};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The server's gRPC address.
    #[arg(long, env = "MAIP_HEALTH_ADDR", default_value = "127.0.0.1:50051")]
    addr: String,
    /// Give up after this long, s.
    #[arg(long, default_value_t = 3.0)]
    timeout_s: f64,
}

/// Whether the server answered SERVING in time.
pub fn run(a: Args) -> anyhow::Result<bool> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let limit = Duration::from_secs_f64(a.timeout_s.max(0.1));
    let serving = runtime.block_on(async {
        let check = async {
            let channel = tonic::transport::Endpoint::from_shared(format!("http://{}", a.addr))?
                .connect()
                .await?;
            let r = HealthClient::new(channel)
                .check(HealthCheckRequest::default())
                .await?;
            anyhow::Ok(r.into_inner().status() == ServingStatus::Serving)
        };
        match tokio::time::timeout(limit, check).await {
            Ok(Ok(s)) => Ok(s),
            Ok(Err(e)) => Err(e),
            Err(_) => anyhow::bail!("no answer from {} within {limit:?}", a.addr),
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
