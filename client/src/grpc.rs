//! The gRPC transport: `maip.v1.Predictor` through the stubs generated from the service's own
//! proto (`maip-api`), plus `grpc.health.v1`. Requests and answers are the generated messages
//! themselves, as the HTTP client's are.

use std::time::Duration;

use maip_api::v1 as api;
use maip_api::v1::map_admin_client::MapAdminClient;
use maip_api::v1::predict_stream_response::Outcome;
use maip_api::v1::predictor_client::PredictorClient;
use std::sync::Arc;
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

use tonic::transport::{Certificate, Channel, ClientTlsConfig, Endpoint};
use tonic_health::pb::health_check_response::ServingStatus;
use tonic_health::pb::{HealthCheckRequest, health_client::HealthClient};

use crate::Options;
use crate::error::{Error, code_from_http, source_chain};

/// A connection to one server's gRPC port. Cheap to clone: clones share the HTTP/2
/// connection, and concurrent calls are multiplexed on it.
#[derive(Debug, Clone)]
pub struct GrpcClient {
    channel: Channel,
    options: Arc<Options>,
}

impl GrpcClient {
    /// Connects to `addr` (`host:port`, `http://host:port`, or `https://host:port` for TLS),
    /// with the default [`Options`].
    pub async fn connect(addr: &str) -> Result<Self, Error> {
        Self::connect_with(addr, &Options::default()).await
    }

    /// Connects to `addr` with `options`: `https://` verifies the server against the system's
    /// roots and `options.ca_pem`.
    pub async fn connect_with(addr: &str, options: &Options) -> Result<Self, Error> {
        let uri = if addr.contains("://") {
            addr.to_owned()
        } else {
            format!("http://{addr}")
        };
        let connect_err = |message: String| Error::Connect {
            addr: addr.to_owned(),
            message,
        };
        let tls = uri.starts_with("https://");
        let mut endpoint = Endpoint::from_shared(uri)
            .map_err(|e| connect_err(e.to_string()))?
            .connect_timeout(Duration::from_secs(5))
            .tcp_nodelay(true);
        if tls {
            let mut config = ClientTlsConfig::new().with_native_roots();
            if let Some(pem) = &options.ca_pem {
                config = config.ca_certificate(Certificate::from_pem(pem));
            }
            endpoint = endpoint
                .tls_config(config)
                .map_err(|e| connect_err(source_chain(&e)))?;
        }
        let channel = options
            .retry
            .run(|| async {
                endpoint
                    .connect()
                    .await
                    .map_err(|e| connect_err(source_chain(&e)))
            })
            .await?;
        Ok(Self {
            channel,
            options: Arc::new(options.clone()),
        })
    }

    /// `msg` with the key and the deadline (`timeout`, else the options').
    fn request<T>(&self, msg: T, timeout: Option<Duration>) -> Result<tonic::Request<T>, Error> {
        let mut r = match &self.options.api_key {
            Some(key) => authorised(msg, key)?,
            None => tonic::Request::new(msg),
        };
        if let Some(t) = timeout.or(self.options.timeout) {
            r.set_timeout(t);
        }
        Ok(r)
    }

    fn predictor(&self) -> PredictorClient<Channel> {
        // No message-size cap on answers: K × T_p points for many vehicles can pass 4 MiB.
        PredictorClient::new(self.channel.clone()).max_decoding_message_size(usize::MAX)
    }

    /// One scene; `timeout` travels as `grpc-timeout`, so the server drops the work too.
    pub async fn predict(
        &self,
        req: &api::PredictRequest,
        timeout: Option<Duration>,
    ) -> Result<api::PredictResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = self.request(req.clone(), timeout)?;
                Ok(self.predictor().predict(r).await?.into_inner())
            })
            .await
    }

    pub async fn list_maps(&self) -> Result<api::ListMapsResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = self.request(api::ListMapsRequest {}, None)?;
                Ok(self.predictor().list_maps(r).await?.into_inner())
            })
            .await
    }

    pub async fn model_info(&self) -> Result<api::GetModelInfoResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = self.request(api::GetModelInfoRequest {}, None)?;
                Ok(self.predictor().get_model_info(r).await?.into_inner())
            })
            .await
    }

    /// `MapAdmin/RegisterMap`, with the server's admin token.
    pub async fn register_map(
        &self,
        req: &api::RegisterMapRequest,
        token: &str,
    ) -> Result<api::RegisterMapResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = authorised(req.clone(), token)?;
                Ok(self.admin().register_map(r).await?.into_inner())
            })
            .await
    }

    /// `MapAdmin/DeleteMap`, with the server's admin token.
    pub async fn delete_map(&self, id: &str, token: &str) -> Result<api::DeleteMapResponse, Error> {
        self.options
            .retry
            .run(|| async {
                let r = authorised(
                    api::DeleteMapRequest {
                        map_id: id.to_owned(),
                    },
                    token,
                )?;
                Ok(self.admin().delete_map(r).await?.into_inner())
            })
            .await
    }

    fn admin(&self) -> MapAdminClient<Channel> {
        // A registration carries a whole net.
        MapAdminClient::new(self.channel.clone()).max_encoding_message_size(usize::MAX)
    }

    /// `grpc.health.v1.Health/Check` for `service` ("" is the whole server): true when
    /// SERVING.
    pub async fn serving(&self, service: &str) -> Result<bool, Error> {
        let r = HealthClient::new(self.channel.clone())
            .check(HealthCheckRequest {
                service: service.to_owned(),
            })
            .await?
            .into_inner();
        Ok(r.status() == ServingStatus::Serving)
    }

    /// Opens a `PredictStream`: frames go in through the sender, one prediction per frame
    /// comes out of the receiver, in order. The map and options travel with the first frame.
    pub async fn open_stream(
        &self,
        map_id: &str,
        options: &api::PredictOptions,
    ) -> Result<(FrameSender, PredictionReceiver), Error> {
        let (tx, rx) = mpsc::channel(16);
        let answers = self
            .predictor()
            // The key, and no deadline: a stream lasts as long as its frames come.
            .predict_stream(match &self.options.api_key {
                Some(key) => authorised(ReceiverStream::new(rx), key)?,
                None => tonic::Request::new(ReceiverStream::new(rx)),
            })
            .await?
            .into_inner();
        Ok((
            FrameSender {
                tx,
                first: Some((map_id.to_owned(), options.clone())),
            },
            PredictionReceiver { answers },
        ))
    }
}

/// The sending half of a `PredictStream`.
#[derive(Debug)]
pub struct FrameSender {
    tx: mpsc::Sender<api::PredictStreamRequest>,
    first: Option<(String, api::PredictOptions)>,
}

impl FrameSender {
    pub async fn send(&mut self, frame: &api::Frame) -> Result<(), Error> {
        let (map_id, options) = match self.first.take() {
            Some((m, o)) => (m, Some(o)),
            None => (String::new(), None),
        };
        self.tx
            .send(api::PredictStreamRequest {
                map_id,
                frame: Some(frame.clone()),
                options,
            })
            .await
            .map_err(|_| Error::Transport("the stream was closed".into()))
    }
}

/// The receiving half of a `PredictStream`.
#[derive(Debug)]
pub struct PredictionReceiver {
    answers: tonic::Streaming<api::PredictStreamResponse>,
}

impl PredictionReceiver {
    /// The next answer: the frame's index in the stream and its prediction, or the error it
    /// was refused with ([`Error::Status`]; the stream goes on after it); `None` when the
    /// server has closed the stream.
    pub async fn next(&mut self) -> Option<Result<(u64, api::PredictResponse), Error>> {
        match self.answers.message().await {
            Ok(Some(m)) => Some(match m.outcome {
                Some(Outcome::Prediction(p)) => Ok((m.frame_index, p)),
                Some(Outcome::Error(e)) => Err(Error::Status {
                    code: code_from_http(Some(&e.code), 500),
                    http_status: None,
                    retry_after: e.retry_after_ms.map(|ms| Duration::from_millis(ms.into())),
                    message: e.message,
                }),
                None => Err(Error::Decode(format!(
                    "frame {}: the answer has neither a prediction nor an error",
                    m.frame_index
                ))),
            }),
            Ok(None) => None,
            Err(s) => Some(Err(s.into())),
        }
    }
}

/// `msg` with `authorization: Bearer <token>` (an API key or the admin token).
fn authorised<T>(msg: T, token: &str) -> Result<tonic::Request<T>, Error> {
    let mut r = tonic::Request::new(msg);
    let value = format!("Bearer {token}")
        .parse()
        .map_err(|_| Error::Transport("the key or token is not a valid header value".into()))?;
    r.metadata_mut().insert("authorization", value);
    Ok(r)
}
