//! The gRPC transport: `maip.v1.Predictor` through the stubs generated from the service's own
//! proto (`maip-api`), plus `grpc.health.v1`. Requests and answers are the generated messages
//! themselves, as the HTTP client's are.

use std::time::Duration;

use maip_api::v1 as api;
use maip_api::v1::map_admin_client::MapAdminClient;
use maip_api::v1::predict_stream_response::Outcome;
use maip_api::v1::predictor_client::PredictorClient;
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tonic::transport::{Channel, Endpoint};
use tonic_health::pb::health_check_response::ServingStatus;
use tonic_health::pb::{HealthCheckRequest, health_client::HealthClient};

use crate::error::{Error, code_from_http};

/// A connection to one server's gRPC port. Cheap to clone: clones share the HTTP/2
/// connection, and concurrent calls are multiplexed on it.
#[derive(Debug, Clone)]
pub struct GrpcClient {
    channel: Channel,
}

impl GrpcClient {
    /// Connects to `addr` (`host:port` or `http://host:port`).
    pub async fn connect(addr: &str) -> Result<Self, Error> {
        let uri = if addr.contains("://") {
            addr.to_owned()
        } else {
            format!("http://{addr}")
        };
        let connect_err = |message: String| Error::Connect {
            addr: addr.to_owned(),
            message,
        };
        let channel = Endpoint::from_shared(uri)
            .map_err(|e| connect_err(e.to_string()))?
            .connect_timeout(Duration::from_secs(5))
            .tcp_nodelay(true)
            .connect()
            .await
            .map_err(|e| connect_err(source_chain(&e)))?;
        Ok(Self { channel })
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
        let mut r = tonic::Request::new(req.clone());
        if let Some(t) = timeout {
            r.set_timeout(t);
        }
        Ok(self.predictor().predict(r).await?.into_inner())
    }

    pub async fn list_maps(&self) -> Result<api::ListMapsResponse, Error> {
        Ok(self
            .predictor()
            .list_maps(api::ListMapsRequest {})
            .await?
            .into_inner())
    }

    pub async fn model_info(&self) -> Result<api::GetModelInfoResponse, Error> {
        Ok(self
            .predictor()
            .get_model_info(api::GetModelInfoRequest {})
            .await?
            .into_inner())
    }

    /// `MapAdmin/RegisterMap`, with the server's admin token.
    pub async fn register_map(
        &self,
        req: &api::RegisterMapRequest,
        token: &str,
    ) -> Result<api::RegisterMapResponse, Error> {
        let r = authorised(req.clone(), token)?;
        Ok(self.admin().register_map(r).await?.into_inner())
    }

    /// `MapAdmin/DeleteMap`, with the server's admin token.
    pub async fn delete_map(&self, id: &str, token: &str) -> Result<api::DeleteMapResponse, Error> {
        let r = authorised(
            api::DeleteMapRequest {
                map_id: id.to_owned(),
            },
            token,
        )?;
        Ok(self.admin().delete_map(r).await?.into_inner())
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
            .predict_stream(ReceiverStream::new(rx))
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

/// An error with its causes, `: `-joined (tonic's transport errors say little at the top).
fn source_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cur = c.source();
    }
    s
}

/// `msg` with `authorization: Bearer <token>`.
fn authorised<T>(msg: T, token: &str) -> Result<tonic::Request<T>, Error> {
    let mut r = tonic::Request::new(msg);
    let value = format!("Bearer {token}")
        .parse()
        .map_err(|_| Error::Transport("the admin token is not a valid header value".into()))?;
    r.metadata_mut().insert("authorization", value);
    Ok(r)
}
