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

/// Numbers are JSON numbers or strings of them; one out of its field's range or of the wrong
/// kind is refused with what was wrong.
#[test]
fn numbers_read_from_numbers_or_strings_and_bad_ones_say_why() {
    let options = |json: &str| serde_json::from_str::<PredictOptions>(json);
    assert_eq!(options(r#"{"samples": 3}"#).unwrap().samples, 3);
    assert_eq!(options(r#"{"samples": "3"}"#).unwrap().samples, 3);
    for (json, says) in [
        (r#"{"samples": 3.5}"#, "floating point `3.5`"),
        (r#"{"samples": -1}"#, "integer `-1`"),
        (r#"{"samples": 5000000000}"#, "integer `5000000000`"),
        (r#"{"samples": "three"}"#, r#""three" is not a number"#),
        (r#"{"samples": null}"#, "null"),
        (r#"{"samples": [3]}"#, "a number, or a string holding one"),
    ] {
        let e = options(json).unwrap_err().to_string();
        assert!(e.contains(says), "{json}: {e}");
    }
    let v: Vehicle =
        serde_json::from_str(r#"{"id": "a", "x": 2, "y": "-1.25", "speed": 1e-3}"#).unwrap();
    assert_eq!((v.x, v.y, v.speed), (2.0, -1.25, 1e-3));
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
        r#"{"frameIndex":"7","prediction":{"mapId":"m","modelVersion":"","timestamp":0.0,"vehicles":[],"timings":{"queueMs":0.0,"inferenceMs":0.0,"featuresMs":0.0,"totalMs":0.0,"batchVehicles":0},"mapVersion":"","vehiclesOutsideMap":[]}}"#
    );
}

/// The hand-written scanners (`prescan`) against mangled input: the example scene as JSON and
/// as protobuf, cut, with bytes flipped, dropped and repeated, 20 000 times each (a seeded
/// generator: a failure is reproducible). Neither the counts nor the parsers after them may
/// panic, and whatever the counts pass a parser must be able to take or refuse on its own.
#[test]
fn mangled_requests_never_panic_the_counts_or_the_parsers() {
    use prost::Message;
    use rand::{RngExt, SeedableRng};

    use crate::prescan::{self, Prescan};

    prescan::set_limits(10, 256);
    let json = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../docs/examples/scene.json"
    ))
    .unwrap();
    let req: PredictRequest = serde_json::from_slice(&json).unwrap();
    let wire = req.encode_to_vec();
    let mut rng = rand::rngs::StdRng::seed_from_u64(23);
    let mut mangle = |input: &[u8]| {
        let mut b = input.to_vec();
        for _ in 0..rng.random_range(1..8) {
            if b.is_empty() {
                break;
            }
            let at = rng.random_range(0..b.len());
            match rng.random_range(0..4) {
                0 => b[at] = rng.random(),
                1 => {
                    b.remove(at);
                }
                2 => b.truncate(at),
                _ => {
                    let piece = b[at..(at + 64).min(b.len())].to_vec();
                    b.splice(
                        at..at,
                        piece.into_iter().cycle().take(rng.random_range(1..4096)),
                    );
                }
            }
        }
        b
    };
    for _ in 0..20_000 {
        let j = mangle(&json);
        if prescan::json_request(&j).is_ok() {
            let _ = serde_json::from_slice::<PredictRequest>(&j);
        }
        let w = mangle(&wire);
        if PredictRequest::prescan(&w).is_ok() {
            let _ = PredictRequest::decode(w.as_slice());
        }
        let _ = PredictStreamRequest::prescan(&w);
    }
}

/// An answer encoded ahead of time is the message's bytes: a client decodes it as the message,
/// and it decodes back (field by field, as it came) to the same bytes; a truncated encoding
/// is refused as the message's would be.
#[test]
fn an_encoded_answer_is_the_message_on_the_wire() {
    use crate::encoded::EncodedPredictResponse;
    use prost::Message;
    let answer = PredictResponse {
        map_id: "intersection".into(),
        model_version: "1.0.0".into(),
        timestamp: 180.0,
        vehicles: vec![
            VehiclePrediction {
                vehicle_id: "veh0".into(),
                samples: vec![Trajectory {
                    points: vec![TrajectoryPoint {
                        t: 0.2,
                        speed: 4.5,
                        yaw: -0.25,
                        x: 10.0,
                        y: -3.0,
                    }],
                }],
                stats: vec![StepStats::default()],
                history_frames: 8,
                packed: None,
            },
            VehiclePrediction {
                vehicle_id: "veh1".into(),
                history_frames: 10,
                packed: Some(PackedFutures {
                    samples: 2,
                    steps: 1,
                    dt: 0.2,
                    speed: vec![4.5, 5.0],
                    yaw: vec![-0.25, 0.0],
                    origin_x: 1e5,
                    dx: vec![0.9, 1.0],
                    dy: vec![-0.2, 0.0],
                    speed_mean: vec![4.75],
                    ..Default::default()
                }),
                ..Default::default()
            },
        ],
        timings: Some(Timings {
            batch_vehicles: 7,
            ..Timings::default()
        }),
        map_version: "v1".into(),
        vehicles_outside_map: vec!["far".into()],
    };
    let encoded = EncodedPredictResponse::new(&answer);
    let wire = encoded.encode_to_vec();
    assert_eq!(wire, answer.encode_to_vec());
    assert_eq!(encoded.encoded_len(), wire.len());
    assert_eq!(PredictResponse::decode(wire.as_slice()).unwrap(), answer);
    let back = EncodedPredictResponse::decode(wire.as_slice()).unwrap();
    assert_eq!(back, encoded);
    for cut in [1, wire.len() / 2, wire.len() - 1] {
        assert!(PredictResponse::decode(&wire[..cut]).is_err());
        assert!(
            EncodedPredictResponse::decode(&wire[..cut]).is_err(),
            "cut at {cut}"
        );
    }
}

/// A vehicle's futures read the same from either layout: the packed arrays widened, their
/// displacements added to the origin.
#[test]
fn both_layouts_read_as_the_same_futures() {
    let point = |t, speed, yaw, x, y| TrajectoryPoint {
        t,
        speed,
        yaw,
        x,
        y,
    };
    let points = VehiclePrediction {
        samples: vec![
            Trajectory {
                points: vec![
                    point(0.2, 4.5, -0.25, 100_000.5, 7.0),
                    point(0.4, 4.0, -0.5, 100_001.25, 6.5),
                ],
            },
            Trajectory {
                points: vec![
                    point(0.2, 5.0, 0.0, 100_001.0, 7.0),
                    point(0.4, 6.0, 0.0, 100_002.0, 7.0),
                ],
            },
        ],
        stats: vec![
            StepStats {
                t: 0.2,
                speed_mean: 4.75,
                ..Default::default()
            },
            StepStats {
                t: 0.4,
                speed_mean: 5.0,
                ..Default::default()
            },
        ],
        ..Default::default()
    };
    let packed = VehiclePrediction {
        packed: Some(PackedFutures {
            samples: 2,
            steps: 2,
            dt: 0.2,
            speed: vec![4.5, 4.0, 5.0, 6.0],
            yaw: vec![-0.25, -0.5, 0.0, 0.0],
            origin_x: 100_000.0,
            origin_y: 7.0,
            dx: vec![0.5, 1.25, 1.0, 2.0],
            dy: vec![0.0, -0.5, 0.0, 0.0],
            speed_mean: vec![4.75, 5.0],
            speed_std: vec![0.0, 0.0],
            yaw_mean: vec![0.0, 0.0],
            yaw_std: vec![0.0, 0.0],
        }),
        ..Default::default()
    };
    assert_eq!(points.futures(), packed.futures());
    assert_eq!(points.step_stats(), packed.step_stats());
    let f = packed.futures();
    assert_eq!((f.samples, f.steps), (2, 2));
    assert_eq!(f.sample(&f.x, 1), &[100_001.0, 100_002.0]);
    // Left out: empty, and a sample of it too.
    let mut bare = packed.clone();
    bare.packed.as_mut().unwrap().dx.clear();
    assert!(bare.futures().sample(&bare.futures().x, 1).is_empty());
}
