//! Generated protobuf types ↔ the API types the engine takes.

use super::super::api;
use super::super::error::ServeError;
use super::super::proto as pb;

fn colour(v: i32, field: impl FnOnce() -> String) -> Result<api::SignalColour, ServeError> {
    Ok(match pb::SignalColour::try_from(v) {
        Ok(pb::SignalColour::Unspecified) => api::SignalColour::Unspecified,
        Ok(pb::SignalColour::Red) => api::SignalColour::Red,
        Ok(pb::SignalColour::Yellow) => api::SignalColour::Yellow,
        Ok(pb::SignalColour::Green) => api::SignalColour::Green,
        Ok(pb::SignalColour::Off) => api::SignalColour::Off,
        Err(_) => {
            return Err(ServeError::invalid(
                field(),
                format!("unknown SignalColour value {v}"),
            ));
        }
    })
}

/// `at`: the frame's field path, for errors.
pub fn frame(f: pb::Frame, at: &str) -> Result<api::Frame, ServeError> {
    Ok(api::Frame {
        timestamp: f.timestamp,
        vehicles: f
            .vehicles
            .into_iter()
            .map(|v| api::Vehicle {
                id: v.id,
                x: v.x,
                y: v.y,
                yaw: v.yaw,
                speed: v.speed,
                acceleration: v.acceleration,
                length: v.length,
                width: v.width,
            })
            .collect(),
        pedestrians: f
            .pedestrians
            .into_iter()
            .map(|p| api::Pedestrian {
                id: p.id,
                x: p.x,
                y: p.y,
            })
            .collect(),
        signals: f
            .signals
            .into_iter()
            .enumerate()
            .map(|(j, s)| {
                Ok(api::Signal {
                    colour: colour(s.colour, || format!("{at}.signals[{j}].colour"))?,
                    id: s.id,
                })
            })
            .collect::<Result<_, ServeError>>()?,
    })
}

pub fn options(o: Option<pb::PredictOptions>) -> api::PredictOptions {
    let o = o.unwrap_or_default();
    api::PredictOptions {
        samples: o.samples,
        vehicle_ids: o.vehicle_ids,
        seed: o.seed,
    }
}

pub fn request(r: pb::PredictRequest) -> Result<api::PredictRequest, ServeError> {
    Ok(api::PredictRequest {
        map_id: r.map_id,
        frames: r
            .frames
            .into_iter()
            .enumerate()
            .map(|(i, f)| frame(f, &format!("frames[{i}]")))
            .collect::<Result<_, _>>()?,
        options: options(r.options),
    })
}

pub fn response(r: api::PredictResponse) -> pb::PredictResponse {
    pb::PredictResponse {
        map_id: r.map_id,
        model_version: r.model_version,
        timestamp: r.timestamp,
        vehicles: r
            .vehicles
            .into_iter()
            .map(|v| pb::VehiclePrediction {
                vehicle_id: v.vehicle_id,
                samples: v
                    .samples
                    .into_iter()
                    .map(|t| pb::Trajectory {
                        points: t
                            .points
                            .into_iter()
                            .map(|p| pb::TrajectoryPoint {
                                t: p.t,
                                speed: p.speed,
                                yaw: p.yaw,
                                x: p.x,
                                y: p.y,
                            })
                            .collect(),
                    })
                    .collect(),
                stats: v
                    .stats
                    .into_iter()
                    .map(|s| pb::StepStats {
                        t: s.t,
                        speed_mean: s.speed_mean,
                        speed_std: s.speed_std,
                        yaw_mean: s.yaw_mean,
                        yaw_std: s.yaw_std,
                    })
                    .collect(),
                history_frames: v.history_frames,
            })
            .collect(),
        timings: Some(pb::Timings {
            queue_ms: r.timings.queue_ms,
            inference_ms: r.timings.inference_ms,
            features_ms: r.timings.features_ms,
            total_ms: r.timings.total_ms,
            batch_vehicles: r.timings.batch_vehicles,
        }),
    }
}

pub fn model_info(m: api::ModelInfo) -> pb::GetModelInfoResponse {
    pb::GetModelInfoResponse {
        name: m.name,
        version: m.version,
        history_frames: m.history_frames,
        horizon_frames: m.horizon_frames,
        dt: m.dt,
        maps: m.maps,
        default_samples: m.default_samples,
        max_samples: m.max_samples,
        backend: m.backend,
    }
}

pub fn maps(m: api::ListMapsResponse) -> pb::ListMapsResponse {
    pb::ListMapsResponse {
        maps: m
            .maps
            .into_iter()
            .map(|m| pb::MapInfo {
                id: m.id,
                resolution_m: m.resolution_m,
                cells: m.cells,
                signal_groups: m.signal_groups,
                trained: m.trained,
            })
            .collect(),
    }
}

// The other way, for clients (and tests) that hold API types.

fn colour_to_pb(c: api::SignalColour) -> i32 {
    (match c {
        api::SignalColour::Unspecified => pb::SignalColour::Unspecified,
        api::SignalColour::Red => pb::SignalColour::Red,
        api::SignalColour::Yellow => pb::SignalColour::Yellow,
        api::SignalColour::Green => pb::SignalColour::Green,
        api::SignalColour::Off => pb::SignalColour::Off,
    }) as i32
}

pub fn frame_to_pb(f: &api::Frame) -> pb::Frame {
    pb::Frame {
        timestamp: f.timestamp,
        vehicles: f
            .vehicles
            .iter()
            .map(|v| pb::Vehicle {
                id: v.id.clone(),
                x: v.x,
                y: v.y,
                yaw: v.yaw,
                speed: v.speed,
                acceleration: v.acceleration,
                length: v.length,
                width: v.width,
            })
            .collect(),
        pedestrians: f
            .pedestrians
            .iter()
            .map(|p| pb::Pedestrian {
                id: p.id.clone(),
                x: p.x,
                y: p.y,
            })
            .collect(),
        signals: f
            .signals
            .iter()
            .map(|s| pb::Signal {
                id: s.id.clone(),
                colour: colour_to_pb(s.colour),
            })
            .collect(),
    }
}

pub fn options_to_pb(o: &api::PredictOptions) -> pb::PredictOptions {
    pb::PredictOptions {
        samples: o.samples,
        vehicle_ids: o.vehicle_ids.clone(),
        seed: o.seed,
    }
}

pub fn request_to_pb(r: &api::PredictRequest) -> pb::PredictRequest {
    pb::PredictRequest {
        map_id: r.map_id.clone(),
        frames: r.frames.iter().map(frame_to_pb).collect(),
        options: Some(options_to_pb(&r.options)),
    }
}

pub fn response_from_pb(r: pb::PredictResponse) -> api::PredictResponse {
    let t = r.timings.unwrap_or_default();
    api::PredictResponse {
        map_id: r.map_id,
        model_version: r.model_version,
        timestamp: r.timestamp,
        vehicles: r
            .vehicles
            .into_iter()
            .map(|v| api::VehiclePrediction {
                vehicle_id: v.vehicle_id,
                samples: v
                    .samples
                    .into_iter()
                    .map(|t| api::Trajectory {
                        points: t
                            .points
                            .into_iter()
                            .map(|p| api::TrajectoryPoint {
                                t: p.t,
                                speed: p.speed,
                                yaw: p.yaw,
                                x: p.x,
                                y: p.y,
                            })
                            .collect(),
                    })
                    .collect(),
                stats: v
                    .stats
                    .into_iter()
                    .map(|s| api::StepStats {
                        t: s.t,
                        speed_mean: s.speed_mean,
                        speed_std: s.speed_std,
                        yaw_mean: s.yaw_mean,
                        yaw_std: s.yaw_std,
                    })
                    .collect(),
                history_frames: v.history_frames,
            })
            .collect(),
        timings: api::Timings {
            queue_ms: t.queue_ms,
            inference_ms: t.inference_ms,
            features_ms: t.features_ms,
            total_ms: t.total_ms,
            batch_vehicles: t.batch_vehicles,
        },
    }
}

pub fn model_info_from_pb(m: pb::GetModelInfoResponse) -> api::ModelInfo {
    api::ModelInfo {
        name: m.name,
        version: m.version,
        history_frames: m.history_frames,
        horizon_frames: m.horizon_frames,
        dt: m.dt,
        maps: m.maps,
        default_samples: m.default_samples,
        max_samples: m.max_samples,
        backend: m.backend,
    }
}

pub fn maps_from_pb(m: pb::ListMapsResponse) -> api::ListMapsResponse {
    api::ListMapsResponse {
        maps: m
            .maps
            .into_iter()
            .map(|m| api::MapInfo {
                id: m.id,
                resolution_m: m.resolution_m,
                cells: m.cells,
                signal_groups: m.signal_groups,
                trained: m.trained,
            })
            .collect(),
    }
}
