//! The proto3 JSON mapping as clients meet it.

use crate::v1::*;

/// What a client writes the server reads back, non-finite numbers included (as the proto3
/// JSON strings), so that the server can refuse them by field name.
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
            && text.contains(r#""length":"NaN""#)
            && !text.contains("width"),
        "{text}"
    );
    let back: Vehicle = serde_json::from_str(&text).unwrap();
    assert!(back.x.is_nan() && back.length.unwrap().is_nan());
    assert_eq!((back.y, back.yaw), (f64::INFINITY, f64::NEG_INFINITY));
}

#[test]
fn requests_take_camel_case_or_proto_names_enum_names_and_seeds_as_strings_or_numbers() {
    let camel: PredictRequest = serde_json::from_str(
        r#"{"mapId": "m", "frames": [{"timestamp": 1, "signals": [{"id": "ns", "colour": "SIGNAL_COLOUR_GREEN"}]}],
            "options": {"samples": 3, "vehicleIds": ["a"], "seed": "18446744073709551615"}}"#,
    )
    .unwrap();
    let snake: PredictRequest = serde_json::from_str(
        r#"{"map_id": "m", "frames": [{"timestamp": 1, "signals": [{"id": "ns", "colour": "SIGNAL_COLOUR_GREEN"}]}],
            "options": {"samples": 3, "vehicle_ids": ["a"], "seed": 18446744073709551615}}"#,
    )
    .unwrap();
    assert_eq!(camel, snake);
    assert_eq!(camel.options.as_ref().unwrap().seed, Some(u64::MAX));
    assert_eq!(
        camel.frames[0].signals[0].colour(),
        SignalColour::Green,
        "{camel:?}"
    );
    // Absent fields are their defaults.
    let empty: PredictRequest = serde_json::from_str("{}").unwrap();
    assert_eq!(empty, PredictRequest::default());
}

#[test]
fn unknown_fields_and_enum_names_are_refused_by_name() {
    let e = serde_json::from_str::<PredictRequest>(r#"{"mapId": "m", "frame": []}"#).unwrap_err();
    assert!(e.to_string().contains("unknown field `frame`"), "{e}");
    let e = serde_json::from_str::<Signal>(r#"{"id": "ns", "colour": "PURPLE"}"#).unwrap_err();
    assert!(e.to_string().contains("PURPLE"), "{e}");
}

/// An answer always has every key (defaults too), 64-bit integers as strings, in the proto's
/// field order.
#[test]
fn answers_write_every_field_in_proto_order() {
    let r = PredictStreamResponse {
        frame_index: 7,
        outcome: Some(predict_stream_response::Outcome::Prediction(
            PredictResponse {
                map_id: "m".into(),
                timings: Some(Timings::default()),
                ..PredictResponse::default()
            },
        )),
    };
    assert_eq!(
        serde_json::to_string(&r).unwrap(),
        r#"{"frameIndex":"7","prediction":{"mapId":"m","modelVersion":"","timestamp":0.0,"vehicles":[],"timings":{"queueMs":0.0,"inferenceMs":0.0,"featuresMs":0.0,"totalMs":0.0,"batchVehicles":0}}}"#
    );
}
