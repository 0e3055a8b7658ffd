//! `PredictStream`: one frame in, one prediction out. Each stream keeps its last T_h frames.
//!
//! The rule for gaps: a frame about DT after the previous one extends the history; a frame
//! later than that (frames were lost) starts the history afresh from itself, so no vehicle is
//! given a made-up past; a frame not after the previous one ends the stream with
//! INVALID_ARGUMENT. A frame without vehicles gets an answer without predictions.

use std::collections::VecDeque;
use std::time::Instant;

use tokio_stream::Stream;
use tokio_stream::wrappers::ReceiverStream;
use tonic::Status;

use maip_api::v1 as pb;

use super::super::engine::Engine;
use super::super::error::ServeError;
use super::super::telemetry;
use super::super::validate::DT_TOLERANCE_S;
use crate::scene::DT;

/// A stream's state: its map, options and recent frames.
#[derive(Debug, Default)]
pub struct StreamHistory {
    map_id: String,
    options: Option<pb::PredictOptions>,
    frames: VecDeque<pb::Frame>,
}

impl StreamHistory {
    /// Takes one message; gives the scene to predict now.
    pub fn push(
        &mut self,
        msg: pb::PredictStreamRequest,
        history: usize,
    ) -> Result<pb::PredictRequest, ServeError> {
        if self.map_id.is_empty() {
            if msg.map_id.is_empty() {
                return Err(ServeError::invalid(
                    "map_id",
                    "the first message of a stream must name the map",
                ));
            }
            self.map_id = msg.map_id;
        } else if !msg.map_id.is_empty() && msg.map_id != self.map_id {
            return Err(ServeError::invalid(
                "map_id",
                format!(
                    "this stream serves map {:?}, not {:?}",
                    self.map_id, msg.map_id
                ),
            ));
        }
        if self.options.is_none() {
            self.options = msg.options;
        }
        let frame = msg
            .frame
            .ok_or_else(|| ServeError::invalid("frame", "must be set"))?;
        if !frame.timestamp.is_finite() {
            return Err(ServeError::invalid(
                "frame.timestamp",
                format!("must be a finite number, got {}", frame.timestamp),
            ));
        }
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
            if gap > DT + DT_TOLERANCE_S {
                tracing::debug!(gap, "frames lost: the stream's history starts afresh");
                self.frames.clear();
            }
        }
        self.frames.push_back(frame);
        while self.frames.len() > history {
            self.frames.pop_front();
        }
        Ok(pb::PredictRequest {
            map_id: self.map_id.clone(),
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
        let history = engine.limits().history;
        let mut index = 0u64;
        loop {
            let msg = match inbound.message().await {
                Ok(Some(m)) => m,
                Ok(None) => break,
                Err(status) => {
                    let _ = tx.send(Err(status)).await;
                    break;
                }
            };
            let received = Instant::now();
            let result = match state.push(msg, history) {
                // Nobody to predict in this frame (the road is empty for a moment): an empty
                // answer, and the stream goes on; a unary request without vehicles is refused.
                Ok(req) if nobody(&req) => Ok(pb::PredictResponse {
                    map_id: req.map_id,
                    model_version: engine.model_info().version,
                    timestamp: req.frames.last().map_or(0.0, |f| f.timestamp),
                    vehicles: Vec::new(),
                    timings: Some(pb::Timings::default()),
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
            let reply = result.map(|r| pb::PredictStreamResponse {
                frame_index: index,
                prediction: Some(r),
            });
            let failed = reply.is_err();
            if tx.send(reply.map_err(Status::from)).await.is_err() || failed {
                break;
            }
            index += 1;
        }
    });
    ReceiverStream::new(rx)
}
