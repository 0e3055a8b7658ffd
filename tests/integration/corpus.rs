//! A generated corpus of bad inputs, each with the status it must get: every numeric field of a
//! vehicle and a pedestrian with values that are not numbers or not physically possible, ids
//! that are empty, too long, duplicated or carry control characters, timestamps out of order
//! or off the 5 Hz grid, unknown signal groups and colours, options over their limits — at every
//! frame of a T_h scene. Each case goes over HTTP/JSON and gRPC (422 / INVALID_ARGUMENT, the
//! message naming the field); each frame-local case also goes down one `PredictStream` as a
//! frame of its own, which must be refused by its field name while the stream goes on. Good
//! requests sent between them (one in 50, both transports) are all answered.

use std::time::Duration;

use maip_api::v1 as pb;
use pb::predict_stream_response::Outcome;
use tonic::Code;

use crate::common;
use crate::serve::{busiest, grpc, http_url, scene, settings, start};

/// A mutation of a valid scene, the field path its error must name, and whether it concerns
/// one frame alone (then it is also sent down a stream). `at` is the frame it touches.
struct Case {
    name: String,
    mutate: Box<dyn Fn(&mut pb::PredictRequest)>,
    field: String,
    frame: Option<usize>,
    /// False for what the JSON mapping cannot write (an enum number the proto does not
    /// define: JSON names enum values, and an unknown number is a parse error, 400).
    json: bool,
}

type Setter = fn(&mut pb::Vehicle, f64);

fn cases(valid: &pb::PredictRequest) -> Vec<Case> {
    let frames = valid.frames.len();
    let mut out = Vec::new();
    let not_numbers = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        f64::MIN,
        1e308,
        -1e308,
    ];
    // Finite values no road vehicle has, per field (beyond the ones every field refuses).
    let vehicle_fields: [(&str, Setter, &[f64]); 7] = [
        ("x", |v, x| v.x = x, &[5e4, -5e4, 1e10]),
        ("y", |v, x| v.y = x, &[5e4, -5e4, -1e10]),
        ("yaw", |v, x| v.yaw = x, &[7.0, -7.0, 1e10]),
        ("speed", |v, x| v.speed = x, &[-1.0, 71.0, 1e10]),
        ("acceleration", |v, x| v.acceleration = x, &[21.0, -21.0]),
        (
            "length",
            |v, x| v.length = Some(x),
            &[0.0, 5e-324, -1.0, 31.0],
        ),
        ("width", |v, x| v.width = Some(x), &[0.0, 5e-324, 0.4, 5.1]),
    ];
    for i in 0..frames {
        for (field, set, impossible) in vehicle_fields {
            for &value in not_numbers.iter().chain(impossible) {
                out.push(Case {
                    name: format!("frames[{i}].vehicles[0].{field} = {value:e}"),
                    mutate: Box::new(move |r| set(&mut r.frames[i].vehicles[0], value)),
                    field: format!("frames[{i}].vehicles[0].{field}"),
                    frame: Some(i),
                    json: true,
                });
            }
        }
        for (field, value) in not_numbers
            .iter()
            .chain(&[5e4, -5e4])
            .flat_map(|&v| [("x", v), ("y", v)])
        {
            out.push(Case {
                name: format!("frames[{i}].pedestrians[0].{field} = {value:e}"),
                mutate: Box::new(move |r| {
                    let mut p = pb::Pedestrian {
                        id: "walker".into(),
                        x: r.frames[i].vehicles[0].x,
                        y: r.frames[i].vehicles[0].y,
                    };
                    if field == "x" {
                        p.x = value;
                    } else {
                        p.y = value;
                    }
                    r.frames[i].pedestrians.insert(0, p);
                }),
                field: format!("frames[{i}].pedestrians[0].{field}"),
                frame: Some(i),
                json: true,
            });
        }
        let ids: [(&str, String); 8] = [
            ("empty", String::new()),
            ("NUL", "a\0b".into()),
            ("CR LF", "a\r\nb".into()),
            ("tab", "a\tb".into()),
            ("DEL", "a\u{7f}".into()),
            ("ESC", "\u{1b}[31m".into()),
            ("129 characters", "v".repeat(129)),
            ("2,000 characters", "ü".repeat(2000)),
        ];
        for (what, id) in ids {
            let (a, b) = (id.clone(), id);
            out.push(Case {
                name: format!("frames[{i}].vehicles[0].id: {what}"),
                mutate: Box::new(move |r| r.frames[i].vehicles[0].id = a.clone()),
                field: format!("frames[{i}].vehicles[0].id"),
                frame: Some(i),
                json: true,
            });
            out.push(Case {
                name: format!("frames[{i}].pedestrians[0].id: {what}"),
                mutate: Box::new(move |r| {
                    let v = &r.frames[i].vehicles[0];
                    let p = pb::Pedestrian {
                        id: b.clone(),
                        x: v.x,
                        y: v.y,
                    };
                    r.frames[i].pedestrians.insert(0, p);
                }),
                field: format!("frames[{i}].pedestrians[0].id"),
                frame: Some(i),
                json: true,
            });
        }
        out.push(Case {
            name: format!("frames[{i}]: a duplicate vehicle id"),
            mutate: Box::new(move |r| {
                let first = r.frames[i].vehicles[0].id.clone();
                r.frames[i].vehicles[1].id = first;
            }),
            field: format!("frames[{i}].vehicles[1].id"),
            frame: Some(i),
            json: true,
        });
        let signals: [(&str, pb::Signal); 3] = [
            (
                "an unknown group",
                pb::Signal {
                    id: "nowhere".into(),
                    colour: pb::SignalColour::Red.into(),
                },
            ),
            (
                "no colour",
                pb::Signal {
                    id: "ns".into(),
                    colour: pb::SignalColour::Unspecified.into(),
                },
            ),
            (
                "colour 99",
                pb::Signal {
                    id: "ns".into(),
                    colour: 99,
                },
            ),
        ];
        for (what, signal) in signals {
            let field = if what == "an unknown group" {
                "id"
            } else {
                "colour"
            };
            out.push(Case {
                name: format!("frames[{i}].signals: {what}"),
                mutate: Box::new(move |r| r.frames[i].signals.insert(0, signal.clone())),
                field: format!("frames[{i}].signals[0].{field}"),
                frame: Some(i),
                json: what != "colour 99",
            });
        }
        for value in [f64::NAN, f64::INFINITY, 1e12] {
            out.push(Case {
                name: format!("frames[{i}].timestamp = {value:e}"),
                mutate: Box::new(move |r| r.frames[i].timestamp = value),
                field: format!("frames[{i}].timestamp"),
                frame: Some(i),
                json: true,
            });
        }
        if i > 0 {
            // Order and spacing concern two frames: not frame-local.
            for (what, shift) in [
                ("repeated", -0.2),
                ("0.1 s early", -0.1),
                ("0.1 s late", 0.1),
            ] {
                out.push(Case {
                    name: format!("frames[{i}].timestamp {what}"),
                    mutate: Box::new(move |r| {
                        for f in &mut r.frames[i..] {
                            f.timestamp += shift;
                        }
                    }),
                    field: format!("frames[{i}].timestamp"),
                    frame: None,
                    json: true,
                });
            }
            // A vehicle of this frame seen in the one before.
            let (before, now) = (&valid.frames[i - 1], &valid.frames[i]);
            if let Some(j) = now
                .vehicles
                .iter()
                .position(|v| before.vehicles.iter().any(|b| b.id == v.id))
            {
                let id = now.vehicles[j].id.clone();
                out.push(Case {
                    name: format!("frames[{i}].vehicles[{j}] jumps 100 m"),
                    mutate: Box::new(move |r| {
                        for f in &mut r.frames[i..] {
                            for v in f.vehicles.iter_mut().filter(|v| v.id == id) {
                                v.x += 100.0;
                            }
                        }
                    }),
                    field: format!("frames[{i}].vehicles[{j}]"),
                    frame: None,
                    json: true,
                });
            }
        }
    }
    let options: [(&str, pb::PredictOptions, &str); 7] = [
        (
            "a thousand samples",
            pb::PredictOptions {
                samples: 1000,
                ..Default::default()
            },
            "options.samples",
        ),
        (
            "u32::MAX samples",
            pb::PredictOptions {
                samples: u32::MAX,
                ..Default::default()
            },
            "options.samples",
        ),
        (
            "an unknown vehicle",
            pb::PredictOptions {
                vehicle_ids: vec!["ghost".into()],
                ..Default::default()
            },
            "options.vehicleIds[0]",
        ),
        (
            "an empty vehicle id",
            pb::PredictOptions {
                vehicle_ids: vec![String::new()],
                ..Default::default()
            },
            "options.vehicleIds[0]",
        ),
        (
            "a vehicle id with a NUL",
            pb::PredictOptions {
                vehicle_ids: vec!["\0".into()],
                ..Default::default()
            },
            "options.vehicleIds[0]",
        ),
        (
            "samples and statistics both left out",
            pb::PredictOptions {
                omit_samples: true,
                omit_stats: true,
                ..Default::default()
            },
            "options.omitStats",
        ),
        (
            "points without positions",
            pb::PredictOptions {
                omit_positions: true,
                ..Default::default()
            },
            "options.omitPositions",
        ),
    ];
    for (what, o, field) in options {
        out.push(Case {
            name: format!("options: {what}"),
            mutate: Box::new(move |r| r.options = Some(o.clone())),
            field: field.into(),
            frame: None,
            json: true,
        });
    }
    // A layout the proto does not have: protobuf carries the number, JSON has no name for it.
    out.push(Case {
        name: "options: an unknown layout".into(),
        mutate: Box::new(|r| {
            r.options = Some(pb::PredictOptions {
                layout: 9,
                ..Default::default()
            })
        }),
        field: "options.layout".into(),
        frame: None,
        json: false,
    });
    out
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_thousand_bad_inputs_get_their_status_over_http_grpc_and_the_stream() {
    let running = start(&settings()).await;
    let t = busiest();
    let valid = scene(t, Some(1));
    let cases = cases(&valid);
    assert!(cases.len() >= 1000, "{} cases", cases.len());
    let http = common::http();
    let mut client = grpc(&running).await;
    let mut stream_messages = Vec::new();
    for (n, case) in cases.iter().enumerate() {
        // Good requests between the bad, over both transports: all answered.
        if n % 50 == 0 {
            let a = client.predict(valid.clone()).await.unwrap().into_inner();
            let res = http
                .post(http_url(&running, "/v1/predict"))
                .json(&valid)
                .send()
                .await
                .unwrap();
            assert_eq!(res.status().as_u16(), 200);
            let b: pb::PredictResponse = res.json().await.unwrap();
            assert_eq!(a.vehicles.len(), b.vehicles.len());
        }
        let mut req = valid.clone();
        (case.mutate)(&mut req);
        let e = client.predict(req.clone()).await.unwrap_err();
        assert_eq!(e.code(), Code::InvalidArgument, "{} over gRPC", case.name);
        assert!(
            e.message().starts_with(&format!("{}:", case.field)),
            "{} over gRPC: {}",
            case.name,
            e.message()
        );
        assert!(e.message().chars().count() <= 512, "{}", case.name);
        if case.json {
            let res = http
                .post(http_url(&running, "/v1/predict"))
                .json(&req)
                .send()
                .await
                .unwrap();
            let status = res.status().as_u16();
            let body: pb::ErrorBody = res.json().await.unwrap();
            assert_eq!(status, 422, "{} over HTTP: {}", case.name, body.message);
            assert_eq!(body.message, e.message(), "{}", case.name);
        }
        if let Some(i) = case.frame {
            let field = case.field.replacen(&format!("frames[{i}]"), "frame", 1);
            let frame = req.frames.swap_remove(i);
            stream_messages.push((frame, field, case.name.clone()));
        }
    }
    // One stream: a valid first frame, then every frame-local bad frame, then a valid frame
    // 0.2 s after the first, which must be answered with two frames of history.
    let (first, second) = (valid.frames[0].clone(), valid.frames[1].clone());
    let mut messages = vec![pb::PredictStreamRequest {
        map_id: "intersection".into(),
        frame: Some(first),
        options: valid.options.clone(),
    }];
    messages.extend(
        stream_messages
            .iter()
            .map(|(f, _, _)| pb::PredictStreamRequest {
                frame: Some(f.clone()),
                ..Default::default()
            }),
    );
    messages.push(pb::PredictStreamRequest {
        frame: Some(second),
        ..Default::default()
    });
    let n = messages.len();
    let mut answers = client
        .predict_stream(tokio_stream::iter(messages))
        .await
        .unwrap()
        .into_inner();
    for i in 0..n {
        let a = tokio::time::timeout(Duration::from_secs(30), answers.message())
            .await
            .unwrap()
            .unwrap()
            .expect("an answer per frame");
        assert_eq!(a.frame_index, i as u64);
        match (i, a.outcome) {
            (0, Some(Outcome::Prediction(_))) => {}
            (i, Some(Outcome::Prediction(p))) if i == n - 1 => {
                let most = p.vehicles.iter().map(|v| v.history_frames).max();
                assert_eq!(
                    most,
                    Some(2),
                    "the refused frames stayed out of the history"
                );
            }
            (i, Some(Outcome::Error(e))) if i > 0 && i < n - 1 => {
                let (_, field, name) = &stream_messages[i - 1];
                assert_eq!(
                    e.code, "INVALID_ARGUMENT",
                    "{name} in a stream: {}",
                    e.message
                );
                assert!(
                    e.message.starts_with(&format!("{field}:")),
                    "{name} in a stream: {}",
                    e.message
                );
            }
            (i, other) => panic!("message {i}: {other:?}"),
        }
    }
    // Nothing above harmed the server.
    let ok = client.predict(valid.clone()).await.unwrap().into_inner();
    assert!(!ok.vehicles.is_empty());
    running.shutdown().await;
}
