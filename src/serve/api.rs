//! The service's messages as the HTTP/JSON API takes and gives them: the proto3 JSON mapping
//! of `proto/maip/v1/predictor.proto` (lowerCamelCase names, the snake_case ones accepted too,
//! enum values by name, absent scalars zero, uint64 as a string or a number). The gRPC
//! transport converts its generated types to and from these, so both reach one engine.

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use utoipa::ToSchema;

/// A scene to predict: map id, up to T_h frames oldest first, options.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct PredictRequest {
    #[serde(default, alias = "map_id")]
    pub map_id: String,
    #[serde(default)]
    pub frames: Vec<Frame>,
    #[serde(default)]
    pub options: PredictOptions,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Frame {
    /// Seconds, strictly increasing, about 0.2 s apart.
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub timestamp: f64,
    #[serde(default)]
    pub vehicles: Vec<Vehicle>,
    #[serde(default)]
    pub pedestrians: Vec<Pedestrian>,
    /// Signal groups not listed count as off.
    #[serde(default)]
    pub signals: Vec<Signal>,
}

/// Units: m, rad (counter-clockwise from +x), m/s, m/s².
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Vehicle {
    #[serde(default)]
    pub id: String,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub x: f64,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub y: f64,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub yaw: f64,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub speed: f64,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub acceleration: f64,
    /// Footprint, m; default 5.0 × 1.8.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "optional_double",
        serialize_with = "optional_double_out"
    )]
    pub length: Option<f64>,
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "optional_double",
        serialize_with = "optional_double_out"
    )]
    pub width: Option<f64>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Pedestrian {
    #[serde(default)]
    pub id: String,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub x: f64,
    #[serde(default, deserialize_with = "double", serialize_with = "double_out")]
    pub y: f64,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
pub enum SignalColour {
    #[default]
    #[serde(rename = "SIGNAL_COLOUR_UNSPECIFIED")]
    Unspecified,
    #[serde(rename = "SIGNAL_COLOUR_RED")]
    Red,
    #[serde(rename = "SIGNAL_COLOUR_YELLOW")]
    Yellow,
    #[serde(rename = "SIGNAL_COLOUR_GREEN")]
    Green,
    #[serde(rename = "SIGNAL_COLOUR_OFF")]
    Off,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Signal {
    #[serde(default)]
    pub id: String,
    #[serde(default)]
    pub colour: SignalColour,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct PredictOptions {
    /// K: sampled futures per vehicle; 0 or absent means the server's default.
    #[serde(default)]
    pub samples: u32,
    /// Vehicles to predict; empty means every vehicle of the last frame.
    #[serde(default, alias = "vehicle_ids")]
    pub vehicle_ids: Vec<String>,
    /// Makes the sampling reproducible.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        serialize_with = "u64_as_string",
        deserialize_with = "u64_from_string_or_number"
    )]
    #[schema(value_type = Option<String>)]
    pub seed: Option<u64>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct TrajectoryPoint {
    /// Seconds after the current frame.
    pub t: f64,
    pub speed: f64,
    pub yaw: f64,
    pub x: f64,
    pub y: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct Trajectory {
    pub points: Vec<TrajectoryPoint>,
}

/// Per future step, over the K samples; yaw's mean and spread are circular.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct StepStats {
    pub t: f64,
    pub speed_mean: f64,
    pub speed_std: f64,
    pub yaw_mean: f64,
    pub yaw_std: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct VehiclePrediction {
    pub vehicle_id: String,
    pub samples: Vec<Trajectory>,
    pub stats: Vec<StepStats>,
    /// Frames of this vehicle's own history used (1..T_h).
    pub history_frames: u32,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct Timings {
    pub queue_ms: f64,
    pub inference_ms: f64,
    pub features_ms: f64,
    pub total_ms: f64,
    pub batch_vehicles: u32,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct PredictResponse {
    pub map_id: String,
    pub model_version: String,
    pub timestamp: f64,
    pub vehicles: Vec<VehiclePrediction>,
    pub timings: Timings,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct MapInfo {
    pub id: String,
    pub resolution_m: f64,
    pub cells: u32,
    pub signal_groups: Vec<String>,
    /// Whether the served model was trained on this map (false: it never saw it).
    pub trained: bool,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct ListMapsResponse {
    pub maps: Vec<MapInfo>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "camelCase")]
pub struct ModelInfo {
    pub name: String,
    pub version: String,
    pub history_frames: u32,
    pub horizon_frames: u32,
    pub dt: f64,
    pub maps: Vec<String>,
    pub default_samples: u32,
    pub max_samples: u32,
    pub backend: String,
}

/// The body of every HTTP error: the gRPC status name and a message naming the field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ErrorBody {
    pub code: String,
    pub message: String,
}

/// A proto3 JSON double: a number, or a string holding one or "NaN", "Infinity", "-Infinity"
/// (so that a non-finite value reaches validation and is refused by name, not as bad JSON).
fn double<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Either {
        Number(f64),
        Text(String),
    }
    match Either::deserialize(d)? {
        Either::Number(n) => Ok(n),
        Either::Text(t) => match t.as_str() {
            "NaN" => Ok(f64::NAN),
            "Infinity" => Ok(f64::INFINITY),
            "-Infinity" => Ok(f64::NEG_INFINITY),
            other => other
                .parse()
                .map_err(|_| serde::de::Error::custom(format!("{other:?} is not a number"))),
        },
    }
}

/// A double as proto3 JSON writes it: a number, or "NaN", "Infinity", "-Infinity" (JSON has
/// no number for them; serde_json would write `null`).
fn double_out<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else if v.is_nan() {
        s.serialize_str("NaN")
    } else if *v > 0.0 {
        s.serialize_str("Infinity")
    } else {
        s.serialize_str("-Infinity")
    }
}

fn optional_double_out<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(v) => double_out(v, s),
        None => s.serialize_none(),
    }
}

fn optional_double<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    #[derive(Deserialize)]
    struct Wrap(#[serde(deserialize_with = "double")] f64);
    Ok(Option::<Wrap>::deserialize(d)?.map(|w| w.0))
}

fn u64_as_string<S: Serializer>(v: &Option<u64>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(v) => s.serialize_str(&v.to_string()),
        None => s.serialize_none(),
    }
}

fn u64_from_string_or_number<'de, D: Deserializer<'de>>(d: D) -> Result<Option<u64>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Either {
        Number(u64),
        Text(String),
    }
    match Option::<Either>::deserialize(d)? {
        None => Ok(None),
        Some(Either::Number(n)) => Ok(Some(n)),
        Some(Either::Text(t)) => t
            .parse()
            .map(Some)
            .map_err(|_| serde::de::Error::custom(format!("seed: {t:?} is not a uint64"))),
    }
}

impl From<&crate::scene::Frame> for Frame {
    /// A recorded frame as a client would send it (what SUMO knew and a sensor would not —
    /// lanes, routes — is left out).
    fn from(f: &crate::scene::Frame) -> Self {
        use crate::scene::SignalColour as C;
        Self {
            timestamp: f.time,
            vehicles: f
                .vehicles
                .iter()
                .map(|v| Vehicle {
                    id: v.id.clone(),
                    x: v.x,
                    y: v.y,
                    yaw: v.yaw,
                    speed: v.speed,
                    acceleration: v.accel,
                    length: Some(v.length),
                    width: Some(v.width),
                })
                .collect(),
            pedestrians: f
                .pedestrians
                .iter()
                .map(|p| Pedestrian {
                    id: p.id.clone(),
                    x: p.x,
                    y: p.y,
                })
                .collect(),
            signals: f
                .signals
                .iter()
                .map(|(id, c)| Signal {
                    id: id.clone(),
                    colour: match c {
                        C::Red => SignalColour::Red,
                        C::Yellow => SignalColour::Yellow,
                        C::Green => SignalColour::Green,
                        C::Off => SignalColour::Off,
                    },
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What a client writes the server reads back, non-finite numbers included (as the
    /// proto3 JSON strings), so that the server can refuse them by field name.
    #[test]
    fn non_finite_doubles_round_trip_as_proto3_json_strings() {
        let v = Vehicle {
            id: "a".into(),
            x: f64::NAN,
            y: f64::INFINITY,
            yaw: f64::NEG_INFINITY,
            speed: 1.5,
            length: Some(f64::NAN),
            ..Vehicle::default()
        };
        let text = serde_json::to_string(&v).unwrap();
        assert!(
            text.contains(r#""x":"NaN""#)
                && text.contains(r#""y":"Infinity""#)
                && text.contains(r#""yaw":"-Infinity""#)
                && text.contains(r#""speed":1.5"#)
                && !text.contains("width"),
            "{text}"
        );
        let back: Vehicle = serde_json::from_str(&text).unwrap();
        assert!(back.x.is_nan() && back.length.unwrap().is_nan());
        assert_eq!((back.y, back.yaw), (f64::INFINITY, f64::NEG_INFINITY));
    }
}
