//! `PredictStream`: one frame in, one answer out, in order. Each stream keeps its last T_h
//! frames.
//!
//! Every frame is checked on arrival as a unary request's frames are (vehicles or not). The
//! rule for gaps: a frame about DT after the previous one extends the history; a frame later
//! than that (frames were lost) starts the history afresh from itself, so no vehicle is given
//! a made-up past. A frame that breaks a rule — not after the previous one, a vehicle that
//! jumped, a bad field — or that finds the server over its limits is answered with its error
//! and left out of the history, and the stream goes on: a client's one bad frame or a moment
//! of overload must not cost it its history. Only the transport (the client going, a broken
//! HTTP/2 stream), a message that does not decode — not protobuf, or more entities than the
//! limit, which are counted on the wire so as never to be materialised
//! (`maip_api::prescan`) — or the server's shutdown ends a stream. A frame without vehicles
//! gets an answer without predictions.

use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;

use tokio_stream::Stream;
use tokio_stream::wrappers::ReceiverStream;
use tonic::Status;

use maip_api::v1 as pb;
use pb::predict_stream_response::Outcome;

use super::super::engine::Engine;
use super::super::error::{ServeError, quote};
use super::super::maps::MapEntry;
use super::super::telemetry;
use super::super::validate::{self, DT_TOLERANCE_S, MapRules};
use crate::scene::DT;

/// A stream's state: its map, options and recent frames — only frames that passed the same
/// checks as a unary request's, so the history holds at most T_h × `max_entities` entities.
#[derive(Debug, Default)]
pub struct StreamHistory {
    map: Option<Arc<MapEntry>>,
    options: Option<pb::PredictOptions>,
    frames: VecDeque<pb::Frame>,
}

impl StreamHistory {
    /// Takes one message; gives the scene to predict now. A refused message leaves the state
    /// as it was (the frame stays out of the history, the map and options untaken).
    pub fn push(
        &mut self,
        msg: pb::PredictStreamRequest,
        engine: &Engine,
    ) -> Result<pb::PredictRequest, ServeError> {
        let limits = engine.limits();
        let map = match &self.map {
            None if msg.map_id.is_empty() => {
                return Err(ServeError::invalid(
                    "map_id",
                    "the first message of a stream must name the map",
                ));
            }
            None => engine.map(&msg.map_id)?,
            Some(m) if !msg.map_id.is_empty() && msg.map_id != m.id => {
                return Err(ServeError::invalid(
                    "map_id",
                    format!(
                        "this stream serves map {}, not {}",
                        quote(&m.id),
                        quote(&msg.map_id)
                    ),
                ));
            }
            Some(m) => m.clone(),
        };
        let options = match (&self.options, msg.options) {
            (None, Some(o)) => {
                validate::options(&o, limits)?;
                Some(o)
            }
            (kept, _) => kept.clone(),
        };
        let frame = msg
            .frame
            .ok_or_else(|| ServeError::invalid("frame", "must be set"))?;
        let at = || "frame".to_owned();
        validate::frame(&at, 0, &frame, &MapRules::of(&map), limits)?;
        let mut restart = false;
        if let Some(prev) = self.frames.back() {
            let gap = frame.timestamp - prev.timestamp;
            if gap <= 0.0 {
                return Err(ServeError::invalid(
                    "frame.timestamp",
                    format!(
                        "{} is not after the previous frame's {}",
                        frame.timestamp, prev.timestamp
                    ),
                ));
            }
            if gap < DT - DT_TOLERANCE_S {
                return Err(ServeError::invalid(
                    "frame.timestamp",
                    format!(
                        "{gap:.3} s after the previous frame; frames come {DT} s ± {DT_TOLERANCE_S} s apart"
                    ),
                ));
            }
            if gap > DT + DT_TOLERANCE_S {
                // Frames were lost: no vehicle is given a made-up past.
                restart = true;
            } else {
                validate::follows(&at, prev, &frame)?;
            }
        }
        // Accepted: only now does the state change.
        self.map = Some(map);
        self.options = options;
        if restart {
            tracing::debug!("frames lost: the stream's history starts afresh");
            self.frames.clear();
        }
        self.frames.push_back(frame);
        while self.frames.len() > limits.history {
            self.frames.pop_front();
        }
        Ok(pb::PredictRequest {
            map_id: self.map.as_ref().map(|m| m.id.clone()).unwrap_or_default(),
            frames: self.frames.iter().cloned().collect(),
            options: self.options.clone(),
        })
    }
}

/// The current frame has no vehicle and none was asked for by id.
fn nobody(req: &pb::PredictRequest) -> bool {
    req.options
        .as_ref()
        .is_none_or(|o| o.vehicle_ids.is_empty())
        && req.frames.last().is_some_and(|f| f.vehicles.is_empty())
}

/// Answers every frame of `inbound` in order until it ends, fails, or the client goes.
pub fn run(
    engine: Engine,
    mut inbound: tonic::Streaming<pb::PredictStreamRequest>,
) -> impl Stream<Item = Result<pb::PredictStreamResponse, Status>> {
    let (tx, rx) = tokio::sync::mpsc::channel(4);
    tokio::spawn(async move {
        let mut state = StreamHistory::default();
        let mut index = 0u64;
        loop {
            // A stream lasts as long as its client wants: at shutdown it is told to go now
            // (UNAVAILABLE: reconnect, to another replica) rather than holding the drain
            // for the whole grace period and being cut then.
            let next = tokio::select! {
                m = inbound.message() => m,
                () = engine.stopping() => {
                    let _ = tx
                        .send(Err(Status::unavailable(
                            "the server is shutting down: open the stream again (on another replica)",
                        )))
                        .await;
                    break;
                }
            };
            let msg = match next {
                Ok(Some(m)) => m,
                Ok(None) => break,
                Err(status) => {
                    let _ = tx.send(Err(status)).await;
                    break;
                }
            };
            let received = Instant::now();
            let result = match state.push(msg, &engine) {
                // Nobody to predict in this frame (the road is empty for a moment): an empty
                // answer, and the stream goes on; a unary request without vehicles is refused.
                Ok(req) if nobody(&req) => Ok(pb::PredictResponse {
                    map_id: req.map_id.clone(),
                    model_version: engine.model_info().version,
                    timestamp: req.frames.last().map_or(0.0, |f| f.timestamp),
                    vehicles: Vec::new(),
                    timings: Some(pb::Timings::default()),
                    map_version: engine
                        .map(&req.map_id)
                        .map(|m| m.version.clone())
                        .unwrap_or_default(),
                    vehicles_outside_map: Vec::new(),
                }),
                Ok(req) => engine.predict(req, None).await,
                Err(e) => Err(e),
            };
            telemetry::record(
                "grpc",
                "PredictStream",
                result.as_ref().err(),
                received.elapsed(),
            );
            // A refused frame is answered with its error and the stream goes on.
            let outcome = match result {
                Ok(r) => Outcome::Prediction(r),
                Err(e) => Outcome::Error(e.body()),
            };
            let reply = pb::PredictStreamResponse {
                frame_index: index,
                outcome: Some(outcome),
            };
            if tx.send(Ok(reply)).await.is_err() {
                break;
            }
            index += 1;
        }
    });
    ReceiverStream::new(rx)
}
