//! The gRPC transport (tonic): `maip.v1.Predictor`, `maip.v1.MapAdmin`, `grpc.health.v1` and
//! reflection. Thin: each RPC converts its message and calls the engine. Messages may come
//! gzip- or zstd-compressed (`grpc-encoding`), and answers go compressed to a client that
//! accepts it (`grpc-accept-encoding`); the size limits count the inflated message.

mod stream;

use std::pin::Pin;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use tokio_stream::Stream;
use tonic::{Request, Response, Status};

use super::engine::Engine;
use super::settings::AnswerCompression;
use maip_api::encoded::{Encoded, EncodedPredictResponse};
use maip_api::v1 as pb;

use super::telemetry;

pub use stream::StreamHistory;

/// The deadline a request's `grpc-timeout` header sets, a tenth early (at most 5 ms): the
/// client's own timer started when it sent the request, so answering DEADLINE_EXCEEDED at the
/// full timeout after receipt would reach it after it had given up.
pub fn deadline<T>(req: &Request<T>, received: Instant) -> Option<Instant> {
    deadline_of(req.metadata().get("grpc-timeout")?.to_str().ok()?, received)
}

fn deadline_of(grpc_timeout: &str, received: Instant) -> Option<Instant> {
    let timeout = parse_timeout(grpc_timeout)?;
    let margin = (timeout / 10).min(Duration::from_millis(5));
    Some(received + timeout - margin)
}

/// `grpc-timeout`: at most 8 digits and a unit (H, M, S, m, u, n).
fn parse_timeout(v: &str) -> Option<Duration> {
    let (digits, unit) = v.split_at(v.len().checked_sub(1)?);
    if digits.is_empty() || digits.len() > 8 {
        return None;
    }
    let n: u64 = digits.parse().ok()?;
    Some(match unit {
        "H" => Duration::from_secs(n * 3600),
        "M" => Duration::from_secs(n * 60),
        "S" => Duration::from_secs(n),
        "m" => Duration::from_millis(n),
        "u" => Duration::from_micros(n),
        "n" => Duration::from_nanos(n),
        _ => return None,
    })
}

pub struct Predictor {
    engine: Engine,
}

impl Predictor {
    pub fn new(engine: Engine) -> Self {
        Self { engine }
    }
}

type PredictionStream =
    Pin<Box<dyn Stream<Item = Result<pb::PredictStreamResponse, Status>> + Send>>;

#[tonic::async_trait]
impl pb::predictor_server::Predictor for Predictor {
    async fn predict(
        &self,
        req: Request<pb::PredictRequest>,
    ) -> Result<Response<EncodedPredictResponse>, Status> {
        // Counted from the call's head (`BeforeDecoding`), so that one cancelled while its
        // message was still arriving is counted too.
        let counted = req
            .extensions()
            .get::<Arrived>()
            .and_then(Arrived::take)
            .unwrap_or_else(|| telemetry::Counted::new("grpc", "Predict", Instant::now()));
        let deadline = deadline(&req, counted.received());
        // Encoded where it is built (the answer pool): this thread only copies its bytes.
        let result = self
            .engine
            .predict_as(req.into_inner(), deadline, |a| Encoded::new(&a))
            .await;
        counted.predicted(result.as_ref());
        Ok(Response::new(result?.answer))
    }

    type PredictStreamStream = PredictionStream;

    async fn predict_stream(
        &self,
        req: Request<tonic::Streaming<pb::PredictStreamRequest>>,
    ) -> Result<Response<Self::PredictStreamStream>, Status> {
        let out = stream::run(self.engine.clone(), req.into_inner());
        Ok(Response::new(Box::pin(out)))
    }

    async fn list_maps(
        &self,
        _: Request<pb::ListMapsRequest>,
    ) -> Result<Response<pb::ListMapsResponse>, Status> {
        Ok(Response::new(self.engine.maps()))
    }

    async fn get_model_info(
        &self,
        _: Request<pb::GetModelInfoRequest>,
    ) -> Result<Response<pb::GetModelInfoResponse>, Status> {
        Ok(Response::new(self.engine.model_info()))
    }

    async fn get_map_geometry(
        &self,
        req: Request<pb::GetMapGeometryRequest>,
    ) -> Result<Response<pb::MapGeometry>, Status> {
        Ok(Response::new(
            self.engine.map_geometry(&req.into_inner().map_id)?,
        ))
    }

    async fn list_examples(
        &self,
        _: Request<pb::ListExamplesRequest>,
    ) -> Result<Response<pb::ListExamplesResponse>, Status> {
        Ok(Response::new(self.engine.examples()))
    }

    async fn get_example(
        &self,
        req: Request<pb::GetExampleRequest>,
    ) -> Result<Response<pb::Example>, Status> {
        let example = self.engine.example(&req.into_inner().example_id)?;
        Ok(Response::new(pb::Example::clone(&example)))
    }
}

/// `maip.v1.MapAdmin`. Its calls are authorised before their message is decoded (the
/// interceptor in [`routes`] sees only the metadata).
pub struct MapAdmin {
    engine: Engine,
}

#[tonic::async_trait]
impl pb::map_admin_server::MapAdmin for MapAdmin {
    async fn register_map(
        &self,
        req: Request<pb::RegisterMapRequest>,
    ) -> Result<Response<pb::RegisterMapResponse>, Status> {
        let counted = telemetry::Counted::new("grpc", "RegisterMap", Instant::now());
        let result = self.engine.register_map(req.into_inner()).await;
        counted.answered(result.as_ref().err());
        Ok(Response::new(result?))
    }

    async fn delete_map(
        &self,
        req: Request<pb::DeleteMapRequest>,
    ) -> Result<Response<pb::DeleteMapResponse>, Status> {
        let counted = telemetry::Counted::new("grpc", "DeleteMap", Instant::now());
        let result = self.engine.delete_map(&req.into_inner().map_id).await;
        counted.answered(result.as_ref().err());
        Ok(Response::new(result?))
    }
}

/// The routes of the gRPC port: the predictor, the map admin (its messages may be as large as
/// a net), health (SERVING while the engine is ready) and reflection.
pub async fn routes(
    engine: Engine,
    keys: super::access::ApiKeys,
    max_message_bytes: usize,
    max_net_bytes: usize,
    answers: AnswerCompression,
) -> tonic::service::Routes {
    use tonic::codec::CompressionEncoding::{Gzip, Zstd};
    let (reporter, health) = tonic_health::server::health_reporter();
    let mut ready = engine.readiness();
    tokio::spawn(async move {
        loop {
            let status = if *ready.borrow_and_update() {
                tonic_health::ServingStatus::Serving
            } else {
                tonic_health::ServingStatus::NotServing
            };
            reporter
                .set_service_status(
                    <pb::predictor_server::PredictorServer<Predictor> as tonic::server::NamedService>::NAME,
                    status,
                )
                .await;
            reporter.set_service_status("", status).await;
            if ready.changed().await.is_err() {
                break;
            }
        }
    });
    // Reflection v1, and v1alpha for the many tools that still ask only that (grpcio's
    // reflection client, older grpcurl and Postman).
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(pb::FILE_DESCRIPTOR_SET)
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let reflection_v1 = reflection()
        .build_v1()
        .expect("the embedded descriptor sets are valid");
    let reflection_v1alpha = reflection()
        .build_v1alpha()
        .expect("the embedded descriptor sets are valid");
    let authorizer = engine.clone();
    let admin = pb::map_admin_server::MapAdminServer::new(MapAdmin {
        engine: engine.clone(),
    })
    // The net, and room for the rest of the message.
    .max_decoding_message_size(max_net_bytes.saturating_add(64 << 10))
    .accept_compressed(Gzip)
    .accept_compressed(Zstd);
    // Answers compressed only with the encoding the operator chose (settings.rs says why).
    let admin = match answers.encoding() {
        Some(e) => admin.send_compressed(e),
        None => admin,
    };
    let admin =
        tonic::service::interceptor::InterceptedService::new(admin, move |req: Request<()>| {
            let token = req.metadata().get("authorization").map(|v| v.as_bytes());
            authorizer.authorize(token).map_err(Status::from)?;
            Ok(req)
        });
    let predictor = pb::predictor_server::PredictorServer::new(Predictor::new(engine.clone()))
        .max_decoding_message_size(max_message_bytes)
        .accept_compressed(Gzip)
        .accept_compressed(Zstd);
    let predictor = match answers.encoding() {
        Some(e) => predictor.send_compressed(e),
        None => predictor,
    };
    let predictor = BeforeDecoding {
        inner: predictor,
        engine,
    };
    // Every Predictor call needs a key where the server has any; checked on the metadata,
    // before the message is decoded.
    let predictor =
        tonic::service::interceptor::InterceptedService::new(predictor, move |req: Request<()>| {
            let given = req.metadata().get("authorization").map(|v| v.as_bytes());
            keys.check(given).map_err(Status::from)?;
            Ok(req)
        });
    tonic::service::Routes::new(predictor)
        .add_service(admin)
        .add_service(ClientFault(health))
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
}

/// The path of the unary prediction, the call [`BeforeDecoding`] may refuse.
const PREDICT: &str = "/maip.v1.Predictor/Predict";

/// The Predictor's service behind the queue-time budget's check, made on a unary `Predict`'s
/// head before its message is read or decoded: under overload most calls are refused, and a
/// refusal then costs no decoding or validation of up to `--max-body-bytes` (the engine checks
/// again after decoding). Inside the key check, so an unauthorised call still hears
/// UNAUTHENTICATED. A stream's frames are refused one by one in `stream`, never its opening.
/// The call's count starts here too ([`Arrived`]).
/// A `Predict` call's count, started on its head and taken by the handler (a request's
/// extensions must be `Clone`); dropped untaken — the call cancelled before its message was
/// decoded — it counts as CANCELLED.
#[derive(Clone)]
struct Arrived(Arc<Mutex<Option<telemetry::Counted>>>);

impl Arrived {
    fn take(&self) -> Option<telemetry::Counted> {
        self.0.lock().ok()?.take()
    }
}

#[derive(Clone)]
struct BeforeDecoding<S> {
    inner: S,
    engine: Engine,
}

impl<S: tonic::server::NamedService> tonic::server::NamedService for BeforeDecoding<S> {
    const NAME: &'static str = S::NAME;
}

impl<S, B> tower::Service<axum::http::Request<B>> for BeforeDecoding<S>
where
    S: tower::Service<
            axum::http::Request<B>,
            Response = axum::http::Response<tonic::body::Body>,
            Error = std::convert::Infallible,
        >,
    S::Future: Send + 'static,
{
    type Response = S::Response;
    type Error = S::Error;
    type Future = Pin<Box<dyn std::future::Future<Output = Result<S::Response, S::Error>> + Send>>;

    fn poll_ready(
        &mut self,
        cx: &mut std::task::Context<'_>,
    ) -> std::task::Poll<Result<(), Self::Error>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, mut req: axum::http::Request<B>) -> Self::Future {
        if req.uri().path() == PREDICT {
            let received = Instant::now();
            let deadline = req
                .headers()
                .get("grpc-timeout")
                .and_then(|v| v.to_str().ok())
                .and_then(|v| deadline_of(v, received));
            let counted = telemetry::Counted::new("grpc", "Predict", received);
            if let Err(e) = self.engine.check_wait(deadline) {
                counted.answered(Some(&e));
                return Box::pin(std::future::ready(Ok(Status::from(e).into_http())));
            }
            req.extensions_mut()
                .insert(Arrived(Arc::new(Mutex::new(Some(counted)))));
        }
        Box::pin(self.inner.call(req))
    }
}

/// A service generated with prost's codec (tonic-health's), with the status it gives a message
/// that does not decode made the client's fault: prost's codec says INTERNAL ("failed to
/// decode Protobuf message"), which blames the server and tells clients nothing; it is
/// INVALID_ARGUMENT, as on every other service of this port (maip-api's codec). Such an answer
/// is trailers-only, so the status is in the head (its message percent-encoded).
#[derive(Clone)]
struct ClientFault<S>(S);

impl<S: tonic::server::NamedService> tonic::server::NamedService for ClientFault<S> {
    const NAME: &'static str = S::NAME;
}

impl<S, B> tower::Service<axum::http::Request<B>> for ClientFault<S>
where
    S: tower::Service<axum::http::Request<B>, Response = axum::http::Response<tonic::body::Body>>,
    S::Future: Send + 'static,
{
    type Response = S::Response;
    type Error = S::Error;
    type Future = Pin<Box<dyn std::future::Future<Output = Result<S::Response, S::Error>> + Send>>;

    fn poll_ready(
        &mut self,
        cx: &mut std::task::Context<'_>,
    ) -> std::task::Poll<Result<(), Self::Error>> {
        self.0.poll_ready(cx)
    }

    fn call(&mut self, req: axum::http::Request<B>) -> Self::Future {
        let answer = self.0.call(req);
        Box::pin(async move {
            let mut response = answer.await?;
            let h = response.headers_mut();
            let undecodable = h.get("grpc-status").is_some_and(|v| v == "13")
                // Percent-encoded, as gRPC sends its messages.
                && h.get("grpc-message").is_some_and(|m| {
                    m.as_bytes()
                        .starts_with(b"failed%20to%20decode%20Protobuf%20message")
                });
            if undecodable {
                h.insert("grpc-status", axum::http::HeaderValue::from_static("3"));
                metrics::counter!("maip_grpc_decode_rejected_total", "reason" => "malformed")
                    .increment(1);
            }
            Ok(response)
        })
    }
}

/// The gRPC port's router: `routes` with a request id on every call, as on HTTP — the
/// client's `x-request-id` metadata or a new UUID, in the call's span (and so in its log line)
/// and sent back in the answer's metadata.
pub fn router(routes: tonic::service::Routes) -> axum::Router {
    use axum::http::HeaderName;
    use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
    let x_request_id = HeaderName::from_static("x-request-id");
    routes
        .prepare()
        .into_axum_router()
        .layer(PropagateRequestIdLayer::new(x_request_id.clone()))
        .layer(
            tower_http::trace::TraceLayer::new_for_grpc().make_span_with(
                |req: &axum::http::Request<_>| {
                    let id = req
                        .headers()
                        .get("x-request-id")
                        .and_then(|v| v.to_str().ok())
                        .unwrap_or("-");
                    let span =
                        tracing::info_span!("grpc", path = %req.uri().path(), request_id = %id);
                    super::otel::adopt_remote_parent(req.headers(), &span);
                    span
                },
            ),
        )
        .layer(SetRequestIdLayer::new(x_request_id, MakeRequestUuid))
        .layer(axum::middleware::map_response(count_answer))
}

/// Every answer of the gRPC port in `maip_grpc_answers_total{code}` — those tonic gives before
/// any handler runs too (a message over the size limit, an unknown compression, an unknown
/// method), which `maip_requests_total` cannot see. A trailers-only answer carries its status
/// in its headers; any other in its trailers, read as they pass (a call the client cancels
/// mid-answer has none and is not counted here).
async fn count_answer(response: axum::response::Response) -> axum::response::Response {
    use http_body_util::BodyExt;
    fn count(status: Option<&axum::http::HeaderValue>) {
        let code = status
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.parse::<i32>().ok())
            .map_or("UNKNOWN", |c| code_name(tonic::Code::from_i32(c)));
        metrics::counter!("maip_grpc_answers_total", "code" => code).increment(1);
    }
    if let Some(status) = response.headers().get("grpc-status") {
        count(Some(status));
        return response;
    }
    response.map(|body| {
        axum::body::Body::new(body.map_frame(|frame| {
            if let Some(trailers) = frame.trailers_ref() {
                count(trailers.get("grpc-status"));
            }
            frame
        }))
    })
}

/// A status code's name as the gRPC specification spells it (the metrics' label).
pub fn code_name(code: tonic::Code) -> &'static str {
    use tonic::Code::*;
    match code {
        Ok => "OK",
        Cancelled => "CANCELLED",
        Unknown => "UNKNOWN",
        InvalidArgument => "INVALID_ARGUMENT",
        DeadlineExceeded => "DEADLINE_EXCEEDED",
        NotFound => "NOT_FOUND",
        AlreadyExists => "ALREADY_EXISTS",
        PermissionDenied => "PERMISSION_DENIED",
        ResourceExhausted => "RESOURCE_EXHAUSTED",
        FailedPrecondition => "FAILED_PRECONDITION",
        Aborted => "ABORTED",
        OutOfRange => "OUT_OF_RANGE",
        Unimplemented => "UNIMPLEMENTED",
        Internal => "INTERNAL",
        Unavailable => "UNAVAILABLE",
        DataLoss => "DATA_LOSS",
        Unauthenticated => "UNAUTHENTICATED",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grpc_timeout_header_units() {
        assert_eq!(parse_timeout("100m"), Some(Duration::from_millis(100)));
        assert_eq!(parse_timeout("2S"), Some(Duration::from_secs(2)));
        assert_eq!(parse_timeout("1H"), Some(Duration::from_secs(3600)));
        assert_eq!(parse_timeout("5u"), Some(Duration::from_micros(5)));
        assert_eq!(parse_timeout("m"), None);
        assert_eq!(parse_timeout("123456789S"), None);
        assert_eq!(parse_timeout("10x"), None);
    }
}
