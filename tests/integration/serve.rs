//! The prediction service end to end: real servers on ephemeral ports, the shipped model and
//! map, scenes from a SUMO episode recorded for these tests, the same cases over HTTP and gRPC.

use crate::common;

use std::path::Path;
use std::sync::OnceLock;
use std::time::Duration;

use maip::scene::{Episode, Frame};
use maip::serve::{Settings, server};
use maip_api::v1 as pb;
use pb::predict_stream_response::Outcome;
use pb::predictor_client::PredictorClient;
use tonic::Code;

/// 40 recorded seconds of the shipped scenario (200 frames at 5 Hz).
fn episode() -> &'static Episode {
    static EPISODE: OnceLock<Episode> = OnceLock::new();
    EPISODE.get_or_init(|| {
        let settings = maip::sim::RecordSettings {
            seed: 9001,
            duration_s: 40.0,
            scale: 1.0,
        };
        maip::sim::record(&common::sumo(), &common::scenario(), &settings).unwrap()
    })
}

/// The frame index of the episode with the most vehicles (at least T_h frames in).
pub(crate) fn busiest() -> usize {
    let f = &episode().frames;
    (9..f.len()).max_by_key(|&t| f[t].vehicles.len()).unwrap()
}

/// The local defaults, without the queue-time budget: refusals by expected wait depend on
/// this machine's speed, and only the tests of that budget turn it on.
pub(crate) fn settings() -> Settings {
    let mut s = Settings::local(Path::new(env!("CARGO_MANIFEST_DIR")));
    s.max_queue_ms = 0;
    s
}

pub(crate) async fn start(s: &Settings) -> server::Running {
    let running = server::start(s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    running
}

/// The scene of the T_h frames up to and including `t`.
pub(crate) fn scene(t: usize, seed: Option<u64>) -> pb::PredictRequest {
    let frames: &[Frame] = &episode().frames[t + 1 - 10..=t];
    pb::PredictRequest {
        map_id: "intersection".into(),
        frames: frames.iter().map(maip::scene::Frame::to_wire).collect(),
        options: Some(pb::PredictOptions {
            samples: 20,
            seed,
            ..Default::default()
        }),
    }
}

/// The server's `/metrics` page.
pub(crate) async fn metrics_text(r: &server::Running) -> String {
    common::http()
        .get(http_url(r, "/metrics"))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap()
}

pub(crate) fn http_url(r: &server::Running, path: &str) -> String {
    format!("http://{}{path}", r.http_addr)
}

async fn channel(r: &server::Running) -> tonic::transport::Channel {
    tonic::transport::Endpoint::from_shared(format!("http://{}", r.grpc_addr))
        .unwrap()
        .connect()
        .await
        .unwrap()
}

pub(crate) async fn grpc(r: &server::Running) -> PredictorClient<tonic::transport::Channel> {
    PredictorClient::new(channel(r).await)
}

pub(crate) async fn post(r: &server::Running, body: &pb::PredictRequest) -> reqwest::Response {
    common::http()
        .post(http_url(r, "/v1/predict"))
        .json(body)
        .send()
        .await
        .unwrap()
}

/// The prediction without the timings (which differ run to run).
fn trajectories(mut r: pb::PredictResponse) -> pb::PredictResponse {
    r.timings = None;
    r
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_and_http_give_the_same_trajectories_for_a_seed() {
    let running = start(&settings()).await;
    let t = busiest();
    let req = scene(t, Some(7));
    let http: pb::PredictResponse = post(&running, &req).await.json().await.unwrap();
    let mut client = grpc(&running).await;
    let g = client.predict(req.clone()).await.unwrap().into_inner();
    assert_eq!(trajectories(http.clone()), trajectories(g));

    let current = &episode().frames[t];
    assert_eq!(http.vehicles.len(), current.vehicles.len());
    assert_eq!(http.timestamp, current.time);
    for v in &http.vehicles {
        assert_eq!(v.samples.len(), 20);
        assert!(v.history_frames >= 1 && v.history_frames <= 10);
        for s in &v.samples {
            let t: Vec<f64> = s.points.iter().map(|p| p.t).collect();
            // The shipped model looks T_p = 15 frames (3 s) ahead, one point per 0.2 s.
            assert_eq!(t.len(), 15);
            assert!(
                t.iter()
                    .enumerate()
                    .all(|(i, a)| (a - 0.2 * (i + 1) as f64).abs() < 1e-9)
            );
            assert!(
                s.points.iter().all(|p| p.speed >= 0.0
                    && p.x.is_finite()
                    && p.yaw.abs() <= std::f64::consts::PI)
            );
        }
        assert_eq!(v.stats.len(), 15);
    }
    // The same seed again: the same futures; another seed: other futures (MAIP samples z).
    let again: pb::PredictResponse = post(&running, &req).await.json().await.unwrap();
    assert_eq!(trajectories(again), trajectories(http.clone()));
    let other: pb::PredictResponse = post(&running, &scene(t, Some(8)))
        .await
        .json()
        .await
        .unwrap();
    assert_ne!(trajectories(other), trajectories(http));
    running.shutdown().await;
}

/// What the server answers is what the offline pipeline (features → sampler, the static
/// branch computed afresh) gives for the same seed: one feature pipeline, a faithful cache.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_server_equals_the_offline_dense_pipeline_with_fresh_static_features() {
    use maip::model::Artifact;
    use rand::SeedableRng;

    let s = settings();
    let running = start(&s).await;
    let t = busiest();
    let req = scene(t, Some(11));
    let served = running.engine.predict(req, None).await.unwrap();

    let device = s.backend.device().unwrap();
    let artifact = Artifact::load(&s.model, &device).unwrap();
    let scenario = maip::scenario::Scenario::load(&s.maps[0]).unwrap();
    let (_, _, layout) = maip::map::load(&scenario, artifact.meta.model.resolution_m).unwrap();
    let fb = artifact.feature_builder(&layout).unwrap();
    let frames = &episode().frames[t + 1 - 10..=t];
    let ids: Vec<&str> = frames[9].vehicles.iter().map(|v| v.id.as_str()).collect();
    let st = artifact.model.static_features(fb.x1_tensor(&device));
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    let offline = maip::infer::Sampler::new(&artifact, maip::infer::Convolver::Device).sample(
        &st,
        fb.build(frames, &ids).unwrap(),
        20,
        &mut rng,
        &device,
    );
    // The server computes the whole network on the host (CNN2's and CNN3's convolutions
    // sparsely, the layers after them as host loops, each request's pass on its rasterising
    // thread: no queue, no shared pass), the offline pipeline with burn's dense convolutions
    // and layers: equal up to float summation order.
    assert_eq!(s.convolutions, maip::serve::Convolutions::Sparse);
    let timings = served.timings.unwrap_or_default();
    assert_eq!(timings.batch_vehicles as usize, served.vehicles.len());
    assert_eq!(timings.queue_ms, 0.0);
    for (b, v) in served.vehicles.iter().enumerate() {
        assert_eq!(v.vehicle_id, ids[b]);
        for (k, s) in v.samples.iter().enumerate() {
            let want = offline.speed(b, k);
            for (p, &w) in s.points.iter().zip(want) {
                assert!(
                    (p.speed - w as f64).abs() < 1e-4,
                    "vehicle {b} sample {k}: {} vs {w}",
                    p.speed
                );
            }
        }
    }
    running.shutdown().await;
}

/// Concurrent requests share the model worker's forward passes, and each seeded request still
/// gets exactly the futures it gets alone. (The worker batches where burn runs the network:
/// here its dense convolutions. With the default host path every request runs its own pass on
/// its rasterising thread.)
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn batched_requests_equal_unbatched_ones() {
    // The worker waits for more requests once it holds one: with no wait, a loaded 2-core
    // runner could take each request alone before the next is queued (CI saw it once).
    let mut s = settings();
    s.max_queue_delay_ms = 250;
    s.convolutions = maip::serve::Convolutions::Dense;
    let running = start(&s).await;
    let frames: Vec<usize> = (0..8).map(|i| 20 + 15 * i).collect();
    let mut alone = Vec::new();
    for (i, &t) in frames.iter().enumerate() {
        alone.push(
            running
                .engine
                .predict(scene(t, Some(i as u64)), None)
                .await
                .unwrap(),
        );
    }
    let together = futures_join(frames.iter().enumerate().map(|(i, &t)| {
        let e = running.engine.clone();
        async move { e.predict(scene(t, Some(i as u64)), None).await.unwrap() }
    }))
    .await;
    assert!(
        together
            .iter()
            .any(|r| r.timings.unwrap_or_default().batch_vehicles as usize > r.vehicles.len()),
        "some requests shared a pass"
    );
    for (a, b) in alone.into_iter().zip(together) {
        let (a, b) = (trajectories(a), trajectories(b));
        assert_eq!(a.vehicles.len(), b.vehicles.len());
        for (va, vb) in a.vehicles.iter().zip(&b.vehicles) {
            for (sa, sb) in va.samples.iter().zip(&vb.samples) {
                for (pa, pb) in sa.points.iter().zip(&sb.points) {
                    assert!((pa.speed - pb.speed).abs() < 1e-5 && (pa.yaw - pb.yaw).abs() < 1e-5);
                }
            }
        }
    }
    running.shutdown().await;
}

/// Runs every future at once on the runtime and collects the results in order.
async fn futures_join<F, T>(fs: impl Iterator<Item = F>) -> Vec<T>
where
    F: std::future::Future<Output = T> + Send + 'static,
    T: Send + 'static,
{
    let handles: Vec<_> = fs.map(tokio::spawn).collect();
    let mut out = Vec::new();
    for h in handles {
        out.push(h.await.unwrap());
    }
    out
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_stream_of_recorded_frames_gets_an_answer_per_frame() {
    let running = start(&settings()).await;
    let mut client = grpc(&running).await;
    let first = 30;
    let n = 25;
    let frames: Vec<pb::PredictStreamRequest> = (first..first + n)
        .map(|t| pb::PredictStreamRequest {
            map_id: if t == first {
                "intersection".into()
            } else {
                String::new()
            },
            frame: Some(episode().frames[t].to_wire()),
            options: (t == first).then(|| pb::PredictOptions {
                samples: 5,
                seed: Some(3),
                ..Default::default()
            }),
        })
        .collect();
    let mut answers = client
        .predict_stream(tokio_stream::iter(frames))
        .await
        .unwrap()
        .into_inner();
    let mut i = 0;
    while let Some(a) = answers.message().await.unwrap() {
        assert_eq!(a.frame_index, i as u64);
        let Some(Outcome::Prediction(p)) = a.outcome else {
            panic!("frame {i}: {:?}", a.outcome);
        };
        let f = &episode().frames[first + i];
        assert_eq!(p.timestamp, f.time);
        let mut ids: Vec<&str> = p.vehicles.iter().map(|v| v.vehicle_id.as_str()).collect();
        ids.sort();
        let mut want: Vec<&str> = f.vehicles.iter().map(|v| v.id.as_str()).collect();
        want.sort();
        assert_eq!(ids, want, "frame {i}");
        for v in &p.vehicles {
            assert_eq!(v.samples.len(), 5);
            // The stream's own history: never more frames than it has been sent.
            assert!(v.history_frames as usize <= (i + 1).min(10));
        }
        if i >= 9 {
            assert!(p.vehicles.iter().any(|v| v.history_frames == 10));
        }
        i += 1;
    }
    assert_eq!(i, n);
    running.shutdown().await;
}

/// A stream's frames pass the unary request's checks, vehicles or not. A bad frame — or a
/// first message naming an unknown map — is answered with its error, stays out of the
/// history, and the stream goes on: the valid frames around it are answered as if it had never
/// been sent.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_bad_stream_frame_is_refused_alone_and_the_stream_goes_on() {
    let running = start(&settings()).await;
    let mut client = grpc(&running).await;
    let first = 30;
    let valid = |t: usize| pb::PredictStreamRequest {
        map_id: "intersection".into(),
        frame: Some(episode().frames[t].to_wire()),
        options: Some(pb::PredictOptions {
            samples: 2,
            seed: Some(3),
            ..Default::default()
        }),
    };
    let with = |t: usize, f: &dyn Fn(&mut pb::Frame)| {
        let mut m = valid(t);
        f(m.frame.as_mut().unwrap());
        m
    };
    let empty_pedestrian = pb::Pedestrian {
        id: String::new(),
        x: 0.0,
        y: 0.0,
    };
    let mut unknown_map = valid(first);
    unknown_map.map_id = "atlantis".into();
    // (message, None for a valid frame or what its error says)
    let mut script: Vec<(pb::PredictStreamRequest, Option<&str>)> =
        vec![(unknown_map, Some("\"atlantis\" is not served"))];
    for t in first..first + 14 {
        if t == first + 5 {
            let bad = [
                (
                    with(t, &|f| {
                        f.vehicles.clear();
                        f.pedestrians = vec![empty_pedestrian.clone()];
                    }),
                    "frame.pedestrians[0].id: must not be empty",
                ),
                (
                    with(t, &|f| f.vehicles[0].speed = 1e308),
                    "frame.vehicles[0].speed: must be in [0, 70] m/s",
                ),
                (with(t - 1, &|_| {}), "frame.timestamp"),
                (with(t, &|f| f.vehicles[0].x += 100.0), "moved"),
            ];
            script.extend(bad.into_iter().map(|(m, says)| (m, Some(says))));
        }
        script.push((valid(t), None));
    }
    let messages: Vec<_> = script.iter().map(|(m, _)| m.clone()).collect();
    let mut answers = client
        .predict_stream(tokio_stream::iter(messages))
        .await
        .unwrap()
        .into_inner();
    let mut answered_valid = 0;
    for (i, (_, says)) in script.iter().enumerate() {
        let a = answers
            .message()
            .await
            .unwrap()
            .expect("an answer per message");
        assert_eq!(a.frame_index, i as u64);
        match (says, a.outcome) {
            (Some(says), Some(Outcome::Error(e))) => {
                let code = if says.contains("atlantis") {
                    "NOT_FOUND"
                } else {
                    "INVALID_ARGUMENT"
                };
                assert_eq!(e.code, code, "{i}: {}", e.message);
                assert!(
                    e.message.contains(says),
                    "{i}: {} lacks {says:?}",
                    e.message
                );
            }
            (None, Some(Outcome::Prediction(p))) => {
                answered_valid += 1;
                // The refused frames never entered the history.
                let most = p.vehicles.iter().map(|v| v.history_frames).max().unwrap();
                assert_eq!(most as usize, answered_valid.min(10), "{i}");
            }
            (says, outcome) => panic!("{i}: wanted {says:?}, got {outcome:?}"),
        }
    }
    assert!(answers.message().await.unwrap().is_none());
    assert_eq!(answered_valid, 14);

    // The exception: a message with more entities than the limit is refused as it is decoded
    // (counted on the wire, never materialised), which ends the stream like any message that
    // does not decode.
    let over = with(first, &|f| {
        f.pedestrians = vec![empty_pedestrian.clone(); 5000]
    });
    let mut answers = client
        .predict_stream(tokio_stream::iter(vec![
            valid(first),
            over,
            valid(first + 1),
        ]))
        .await
        .unwrap()
        .into_inner();
    assert!(matches!(
        answers.message().await.unwrap().unwrap().outcome,
        Some(Outcome::Prediction(_))
    ));
    let status = answers.message().await.unwrap_err();
    assert_eq!(status.code(), Code::InvalidArgument);
    assert!(
        status
            .message()
            .starts_with("frame.vehicles: more than 256"),
        "{}",
        status.message()
    );
    running.shutdown().await;
}

/// At shutdown an open stream is ended at once with UNAVAILABLE (its client should reconnect,
/// to another replica), not held open for the grace period and then cut.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn shutdown_tells_an_open_stream_to_go_at_once() {
    let mut s = settings();
    s.grace_period_s = 20.0;
    let running = start(&s).await;
    let mut client = grpc(&running).await;
    let (tx, rx) = tokio::sync::mpsc::channel(4);
    tx.send(pb::PredictStreamRequest {
        map_id: "intersection".into(),
        frame: Some(episode().frames[busiest()].to_wire()),
        options: None,
    })
    .await
    .unwrap();
    let mut answers = client
        .predict_stream(tokio_stream::wrappers::ReceiverStream::new(rx))
        .await
        .unwrap()
        .into_inner();
    let first = answers.message().await.unwrap().unwrap();
    assert!(matches!(first.outcome, Some(Outcome::Prediction(_))));
    // The client keeps its side open (tx lives) and sends nothing more.
    let started = std::time::Instant::now();
    let shutdown = tokio::spawn(running.shutdown());
    let end = tokio::time::timeout(Duration::from_secs(10), answers.message())
        .await
        .expect("the stream ends well inside the grace period");
    let status = end.unwrap_err();
    assert_eq!(status.code(), Code::Unavailable, "{}", status.message());
    assert!(
        status.message().contains("shutting down"),
        "{}",
        status.message()
    );
    shutdown.await.unwrap();
    assert!(
        started.elapsed() < Duration::from_secs(10),
        "shutdown took {:?} with a grace period of 20 s",
        started.elapsed()
    );
    drop(tx);
}

/// Reads from `c` until the server closes it or `within` passes: what it sent, and whether
/// it closed.
async fn read_until_closed(c: &mut tokio::net::TcpStream, within: Duration) -> (String, bool) {
    use tokio::io::AsyncReadExt;
    let mut got = Vec::new();
    let mut buf = [0u8; 4096];
    let until = tokio::time::Instant::now() + within;
    loop {
        match tokio::time::timeout_at(until, c.read(&mut buf)).await {
            Ok(Ok(0)) | Ok(Err(_)) => return (String::from_utf8_lossy(&got).into_owned(), true),
            Ok(Ok(n)) => got.extend_from_slice(&buf[..n]),
            Err(_) => return (String::from_utf8_lossy(&got).into_owned(), false),
        }
    }
}

/// A body that stops arriving does not hold its connection: `--body-timeout-ms` after the head
/// the answer is 408, naming the option, and the connection is closed; a body that arrives in
/// time, in pieces, is served.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_that_stops_arriving_is_answered_408_and_its_connection_closed() {
    use tokio::io::AsyncWriteExt;
    use tokio::net::TcpStream;
    let mut s = settings();
    s.body_timeout_ms = 400;
    let running = start(&s).await;
    let body = serde_json::to_vec(&scene(busiest(), Some(1))).unwrap();
    let head = format!(
        "POST /v1/predict HTTP/1.1\r\nHost: maip\r\nContent-Type: application/json\r\n\
         Content-Length: {}\r\n\r\n",
        body.len()
    );
    // Half the body, then nothing.
    let mut stalled = TcpStream::connect(running.http_addr).await.unwrap();
    stalled.write_all(head.as_bytes()).await.unwrap();
    stalled.write_all(&body[..body.len() / 2]).await.unwrap();
    let started = std::time::Instant::now();
    let (answer, closed) = read_until_closed(&mut stalled, Duration::from_secs(5)).await;
    assert!(closed, "still open after 5 s: {answer}");
    assert!(answer.starts_with("HTTP/1.1 408"), "{answer}");
    assert!(answer.contains("--body-timeout-ms"), "{answer}");
    assert!(
        started.elapsed() < Duration::from_secs(3),
        "{:?}",
        started.elapsed()
    );
    // In two pieces 100 ms apart, well inside the deadline: answered.
    let mut slow = TcpStream::connect(running.http_addr).await.unwrap();
    slow.write_all(head.as_bytes()).await.unwrap();
    slow.write_all(&body[..body.len() / 2]).await.unwrap();
    tokio::time::sleep(Duration::from_millis(100)).await;
    slow.write_all(&body[body.len() / 2..]).await.unwrap();
    let mut got = Vec::new();
    let mut buf = [0u8; 65536];
    let until = tokio::time::Instant::now() + Duration::from_secs(10);
    while !String::from_utf8_lossy(&got).contains("\r\n\r\n") {
        use tokio::io::AsyncReadExt;
        let n = tokio::time::timeout_at(until, slow.read(&mut buf))
            .await
            .unwrap()
            .unwrap();
        assert!(n > 0, "closed: {}", String::from_utf8_lossy(&got));
        got.extend_from_slice(&buf[..n]);
    }
    let text = String::from_utf8_lossy(&got);
    assert!(text.starts_with("HTTP/1.1 200"), "{text}");
    running.shutdown().await;
}

/// A client cannot hold the server's sockets for nothing: a connection that sends nothing,
/// or half a request head, is closed after `--header-timeout-ms`, and at `--max-connections`
/// a new one takes the slot of the oldest of them (closed at once) — or, when every open
/// connection has had a request served, is itself closed at once; a body declared larger
/// than the limit is answered 413 before it is sent.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn idle_and_excess_connections_are_closed_and_good_ones_served() {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    use tokio::net::TcpStream;
    let mut s = settings();
    s.header_timeout_ms = 500;
    s.max_connections = 4;
    let running = start(&s).await;
    let (http, grpc) = (running.http_addr, running.grpc_addr);
    // Four idle connections fill the cap: one silent on each port, two with half a head.
    let mut silent_http = TcpStream::connect(http).await.unwrap();
    let mut silent_grpc = TcpStream::connect(grpc).await.unwrap();
    let mut half = Vec::new();
    for _ in 0..2 {
        let mut c = TcpStream::connect(http).await.unwrap();
        c.write_all(b"POST /v1/predict HTTP/1.1\r\nHost: maip\r\n")
            .await
            .unwrap();
        half.push(c);
    }
    tokio::time::sleep(Duration::from_millis(100)).await;
    // A good request on a fifth connection is served at once, in the slot of the oldest idle
    // connection, which is closed. Which one is oldest is the server's accept order across
    // its two listeners — under load not always the order they were opened here — so any of
    // the four may be the one.
    let started = std::time::Instant::now();
    let live = common::http()
        .get(http_url(&running, "/v2/health/live"))
        .send()
        .await
        .unwrap();
    assert_eq!(live.status(), 200);
    assert!(
        started.elapsed() < Duration::from_millis(400),
        "{:?}",
        started.elapsed()
    );
    let req = scene(busiest(), Some(1));
    let soon = Duration::from_millis(300);
    let [a, b] = &mut half[..] else {
        unreachable!()
    };
    let closed = tokio::join!(
        read_until_closed(&mut silent_http, soon),
        read_until_closed(&mut silent_grpc, soon),
        read_until_closed(a, soon),
        read_until_closed(b, soon),
    );
    let evicted = [closed.0.1, closed.1.1, closed.2.1, closed.3.1];
    assert!(
        evicted.iter().any(|&c| c),
        "an idle connection made room: {evicted:?}"
    );
    // The others are closed once the header timeout passes (0.5 s), not held.
    for (what, c) in [
        ("silent HTTP", &mut silent_http),
        ("silent gRPC", &mut silent_grpc),
    ]
    .into_iter()
    .chain(half.iter_mut().map(|c| ("half a head", c)))
    {
        let (_, closed) = read_until_closed(c, Duration::from_secs(3)).await;
        assert!(
            closed,
            "{what}: still open 3 s after the 0.5 s header timeout"
        );
    }
    // A body declared over --max-body-bytes gets 413 without being sent.
    let mut c = TcpStream::connect(http).await.unwrap();
    c.write_all(
        b"POST /v1/predict HTTP/1.1\r\nHost: maip\r\ncontent-type: application/json\r\ncontent-length: 100000000\r\n\r\n{\"mapId\"",
    )
    .await
    .unwrap();
    let (answer, _) = read_until_closed(&mut c, Duration::from_secs(2)).await;
    assert!(answer.starts_with("HTTP/1.1 413"), "{answer:?}");
    // The slots are free again: good requests over both transports.
    assert_eq!(post(&running, &req).await.status(), 200);
    let a = grpc_client_predict(&running, req).await;
    assert!(!a.vehicles.is_empty());
    // Connections that have each had a request served are never evicted: once they fill the
    // cap, a new connection is closed at once.
    let mut served = Vec::new();
    let mut refused = None;
    for i in 0..8 {
        let mut c = TcpStream::connect(http).await.unwrap();
        let _ = c
            .write_all(b"GET /v2/health/live HTTP/1.1\r\nHost: maip\r\n\r\n")
            .await;
        let started = std::time::Instant::now();
        let mut buf = [0u8; 256];
        let n = tokio::time::timeout(Duration::from_secs(2), c.read(&mut buf))
            .await
            .expect("an answer or a close")
            .unwrap_or(0);
        if n == 0 {
            refused = Some((i, started.elapsed()));
            break;
        }
        assert!(buf[..n].starts_with(b"HTTP/1.1 200"));
        served.push(c);
    }
    let (i, after) = refused.expect("a connection over a cap of proven ones is closed");
    assert!(
        i <= 4 && after < Duration::from_millis(300),
        "{i} {after:?}"
    );
    drop(served);
    running.shutdown().await;
}

async fn grpc_client_predict(r: &server::Running, req: pb::PredictRequest) -> pb::PredictResponse {
    grpc(r).await.predict(req).await.unwrap().into_inner()
}

/// With a drain delay, shutdown turns readiness false at once but goes on answering new
/// requests for the delay (load balancers notice the probe first), then stops accepting.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_drain_delay_keeps_answering_with_readiness_false() {
    let mut s = settings();
    s.drain_delay_s = 1.5;
    let running = start(&s).await;
    let ready = http_url(&running, "/v2/health/ready");
    let predict = http_url(&running, "/v1/predict");
    let req = scene(busiest(), Some(1));
    let started = std::time::Instant::now();
    let shutdown = tokio::spawn(running.shutdown());
    tokio::time::sleep(Duration::from_millis(200)).await;
    let http = common::http();
    assert_eq!(
        common::http().get(&ready).send().await.unwrap().status(),
        503
    );
    let answer = http.post(&predict).json(&req).send().await.unwrap();
    assert_eq!(
        answer.status(),
        200,
        "a request during the delay is answered"
    );
    shutdown.await.unwrap();
    assert!(started.elapsed() >= Duration::from_millis(1500));
    assert!(
        common::http()
            .post(&predict)
            .json(&req)
            .send()
            .await
            .is_err(),
        "after the delay the port no longer accepts"
    );
}

/// `maip serve`'s default maps: every scenario under `scenarios/`. ListMaps says which the model
/// was trained on (the family's training maps) and which it never saw (its validation and test
/// maps); a scene on a held-out map 5 km from its net's origin and one on the unsignalised
/// priority junction (no lights in its frames) get a future per vehicle.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_shipped_map_is_served_and_says_whether_the_model_saw_it() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut s = settings();
    s.maps = vec![root.join("scenarios")];
    let running = start(&s).await;
    let maps: pb::ListMapsResponse = common::get_json(http_url(&running, "/v1/maps")).await;
    let family =
        maip::dataset::family::FamilySpec::load(&root.join("scenarios/family.toml")).unwrap();
    let ids: Vec<&str> = maps.maps.iter().map(|m| m.id.as_str()).collect();
    // Every scenario under scenarios/, loaded once (common::family() sorts them by id).
    let scenarios = common::family();
    let all: Vec<&str> = scenarios.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(ids, all);
    for m in &maps.maps {
        assert_eq!(m.trained, family.train.contains(&m.id), "{}", m.id);
    }
    assert!(
        maps.maps
            .iter()
            .any(|m| m.id == "priority" && m.signal_groups.is_empty())
    );

    for (map, seed) in [("far-origin", 9001), ("priority", 9001)] {
        let scenario = scenarios.iter().find(|s| s.id == map).unwrap();
        let settings = maip::sim::RecordSettings {
            seed,
            duration_s: 30.0,
            scale: 1.0,
        };
        let ep = maip::sim::record(&common::sumo(), scenario, &settings).unwrap();
        let t = (9..ep.frames.len())
            .max_by_key(|&t| ep.frames[t].vehicles.len())
            .unwrap();
        assert!(
            !ep.frames[t].vehicles.is_empty(),
            "{map}: vehicles at frame {t}"
        );
        let req = pb::PredictRequest {
            map_id: map.into(),
            frames: ep.frames[t + 1 - 10..=t]
                .iter()
                .map(maip::scene::Frame::to_wire)
                .collect(),
            options: Some(pb::PredictOptions {
                samples: 4,
                seed: Some(1),
                ..Default::default()
            }),
        };
        let res = post(&running, &req).await;
        assert_eq!(res.status(), 200, "{map}");
        let p: pb::PredictResponse = res.json().await.unwrap();
        assert_eq!(p.vehicles.len(), ep.frames[t].vehicles.len(), "{map}");
        // The answers are in the map's own frame: near the vehicles, far from the origin on
        // far-origin.
        for v in &p.vehicles {
            let now = ep.frames[t]
                .vehicles
                .iter()
                .find(|c| c.id == v.vehicle_id)
                .unwrap();
            for smp in &v.samples {
                let first = &smp.points[0];
                let d = (first.x - now.x).hypot(first.y - now.y);
                assert!(d < 10.0, "{map}: {} moved {d} m in 0.2 s", v.vehicle_id);
            }
        }
    }
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn health_and_readiness_through_start_and_shutdown() {
    use tonic_health::pb::health_check_response::ServingStatus;
    use tonic_health::pb::{HealthCheckRequest, health_client::HealthClient};

    let running = start(&settings()).await;
    let http = common::http();
    let status = |path: &'static str| {
        let (http, url) = (http.clone(), http_url(&running, path));
        async move { http.get(url).send().await.unwrap().status().as_u16() }
    };
    assert_eq!(status("/health").await, 200);
    assert_eq!(status("/v2/health/ready").await, 200);
    assert_eq!(status("/v2/health/live").await, 200);
    let mut health = HealthClient::new(channel(&running).await);
    // gRPC health follows readiness through a task of its own: poll (bounded) for the status.
    async fn comes_to(
        health: &mut HealthClient<tonic::transport::Channel>,
        service: &str,
        want: ServingStatus,
    ) -> bool {
        for _ in 0..50 {
            let s = health
                .check(HealthCheckRequest {
                    service: service.into(),
                })
                .await
                .unwrap()
                .into_inner()
                .status;
            if s == want as i32 {
                return true;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        false
    }
    assert!(comes_to(&mut health, "maip.v1.Predictor", ServingStatus::Serving).await);
    assert!(comes_to(&mut health, "", ServingStatus::Serving).await);

    // Shutdown begins: not ready any more, still alive, still answering what comes.
    running.engine.begin_shutdown();
    assert_eq!(status("/health").await, 503);
    assert_eq!(status("/v2/health/ready").await, 503);
    assert_eq!(status("/v2/health/live").await, 200);
    assert!(comes_to(&mut health, "maip.v1.Predictor", ServingStatus::NotServing).await);
    let addr = running.http_addr;
    running.shutdown().await;
    assert!(
        tokio::net::TcpStream::connect(addr).await.is_err(),
        "the port is closed"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn reflection_lists_the_services() {
    use tonic_reflection::pb::v1::ServerReflectionRequest;
    use tonic_reflection::pb::v1::server_reflection_client::ServerReflectionClient;
    use tonic_reflection::pb::v1::server_reflection_request::MessageRequest;
    use tonic_reflection::pb::v1::server_reflection_response::MessageResponse;

    let running = start(&settings()).await;
    let mut client = ServerReflectionClient::new(channel(&running).await);
    let req = ServerReflectionRequest {
        host: String::new(),
        message_request: Some(MessageRequest::ListServices(String::new())),
    };
    let mut answers = client
        .server_reflection_info(tokio_stream::iter([req]))
        .await
        .unwrap()
        .into_inner();
    let Some(MessageResponse::ListServicesResponse(list)) =
        answers.message().await.unwrap().unwrap().message_response
    else {
        panic!("not a service list");
    };
    let names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
    for want in [
        "maip.v1.Predictor",
        "maip.v1.MapAdmin",
        "grpc.health.v1.Health",
    ] {
        assert!(names.iter().any(|n| n == want), "{names:?}");
    }
    running.shutdown().await;
}

/// One bad request, as both transports must refuse it.
struct Bad {
    name: &'static str,
    request: pb::PredictRequest,
    http: u16,
    grpc: Code,
    /// A piece of the message (naming the field).
    says: &'static str,
}

fn bad_cases() -> Vec<Bad> {
    let t = busiest();
    let ok = || scene(t, Some(1));
    let with = |f: &dyn Fn(&mut pb::PredictRequest)| {
        let mut r = ok();
        f(&mut r);
        r
    };
    let last = 9;
    vec![
        Bad {
            name: "unknown map",
            request: with(&|r| r.map_id = "atlantis".into()),
            http: 404,
            grpc: Code::NotFound,
            says: "\"atlantis\" is not served",
        },
        Bad {
            name: "NaN",
            request: with(&|r| r.frames[last].vehicles[0].x = f64::NAN),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[9].vehicles[0].x: must be a finite number",
        },
        Bad {
            name: "infinite speed",
            request: with(&|r| r.frames[3].vehicles[0].speed = f64::INFINITY),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[3].vehicles[0].speed",
        },
        Bad {
            name: "duplicate vehicle id",
            request: with(&|r| {
                let v = r.frames[last].vehicles[0].clone();
                r.frames[last].vehicles.push(v)
            }),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "duplicate id",
        },
        Bad {
            name: "timestamps not increasing",
            request: with(&|r| r.frames[2].timestamp = r.frames[1].timestamp),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[2].timestamp",
        },
        Bad {
            name: "frames 0.5 s apart",
            request: with(&|r| r.frames[last].timestamp += 0.3),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[9].timestamp",
        },
        Bad {
            name: "more frames than T_h",
            request: {
                let mut r = scene(t, None);
                r.frames
                    .insert(0, maip::scene::Frame::to_wire(&episode().frames[t - 10]));
                r
            },
            http: 422,
            grpc: Code::InvalidArgument,
            says: "at most 10 (T_h)",
        },
        Bad {
            name: "too many entities",
            request: with(&|r| {
                let v = r.frames[last].vehicles[0].clone();
                for i in 0..300 {
                    r.frames[last].vehicles.push(pb::Vehicle {
                        id: format!("x{i}"),
                        ..v.clone()
                    })
                }
            }),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "at most 256 per frame",
        },
        Bad {
            name: "K out of range",
            request: with(&|r| r.options.get_or_insert_default().samples = 1000),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "options.samples",
        },
        Bad {
            name: "no frames",
            request: with(&|r| r.frames.clear()),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames: a scene needs at least one frame",
        },
        Bad {
            name: "no vehicle now",
            request: with(&|r| r.frames[last].vehicles.clear()),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "no vehicle to predict",
        },
        Bad {
            name: "unknown target",
            request: with(&|r| {
                r.options.get_or_insert_default().vehicle_ids = vec!["ghost".into()]
            }),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "options.vehicleIds[0]",
        },
        Bad {
            name: "unknown signal group",
            request: with(&|r| {
                r.frames[0].signals.push(pb::Signal {
                    id: "up".into(),
                    colour: pb::SignalColour::Red.into(),
                })
            }),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[0].signals",
        },
        Bad {
            name: "negative speed",
            request: with(&|r| r.frames[last].vehicles[0].speed = -1.0),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "must be ≥ 0",
        },
        // Finite but impossible: the network would answer them with Infinity or nonsense.
        Bad {
            name: "a speed of 1e308",
            request: with(&|r| r.frames[last].vehicles[0].speed = 1e308),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[9].vehicles[0].speed: must be in [0, 70] m/s",
        },
        Bad {
            name: "an acceleration of 1e308",
            request: with(&|r| r.frames[2].vehicles[0].acceleration = 1e308),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[2].vehicles[0].acceleration: must be in [-20, 20]",
        },
        Bad {
            name: "a yaw of 1e308",
            request: with(&|r| r.frames[last].vehicles[0].yaw = 1e308),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[9].vehicles[0].yaw",
        },
        Bad {
            name: "a footprint of 5e-324 m",
            request: with(&|r| r.frames[last].vehicles[0].length = Some(5e-324)),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[9].vehicles[0].length: must be in [1, 30] m",
        },
        Bad {
            name: "far outside the map",
            request: with(&|r| r.frames[last].vehicles[0].x = 5e4),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "outside the map's area",
        },
        Bad {
            name: "a jump of 1 km",
            request: with(&|r| {
                let v = &mut r.frames[last].vehicles[0];
                v.y += if v.y > 0.0 { -700.0 } else { 700.0 };
                v.x += if v.x > 0.0 { -700.0 } else { 700.0 };
            }),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "frames[9].vehicles[0]: vehicle",
        },
        Bad {
            name: "an id with a line break",
            request: with(&|r| r.frames[0].vehicles[0].id = "a\r\nb".into()),
            http: 422,
            grpc: Code::InvalidArgument,
            says: "control character",
        },
        Bad {
            name: "a 12,000-character map id",
            request: with(&|r| r.map_id = "m".repeat(12_000)),
            http: 404,
            grpc: Code::NotFound,
            says: "(12000 characters) is not served",
        },
    ]
}

/// The request as JSON (non-finite numbers as proto3 JSON's "NaN", "Infinity").
fn json(r: &pb::PredictRequest) -> String {
    serde_json::to_string(r).unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_input_gets_its_status_over_both_transports_and_harms_nothing() {
    let running = start(&settings()).await;
    let http = common::http();
    let mut client = grpc(&running).await;
    for case in bad_cases() {
        let res = http
            .post(http_url(&running, "/v1/predict"))
            .header("content-type", "application/json")
            .body(json(&case.request))
            .send()
            .await
            .unwrap();
        assert_eq!(res.status().as_u16(), case.http, "{} over HTTP", case.name);
        let body: pb::ErrorBody = res.json().await.unwrap();
        assert!(
            body.message.contains(case.says),
            "{}: {}",
            case.name,
            body.message
        );
        let status = client.predict(case.request.clone()).await.unwrap_err();
        assert_eq!(
            status.code(),
            case.grpc,
            "{} over gRPC: {}",
            case.name,
            status.message()
        );
        assert!(
            status.message().contains(case.says),
            "{}: {}",
            case.name,
            status.message()
        );
        // Short enough for a status header and a log line, whatever the client sent.
        for m in [&body.message, status.message()] {
            assert!(
                m.chars().count() <= 512,
                "{}: {} characters",
                case.name,
                m.len()
            );
        }
    }
    // HTTP only: what is not JSON of the schema.
    let post_raw = |body: String| {
        http.post(http_url(&running, "/v1/predict"))
            .header("content-type", "application/json")
            .body(body)
            .send()
    };
    let raw = |body: String| {
        let sent = post_raw(body);
        async move {
            let r = sent.await.unwrap();
            let code = r.status().as_u16();
            (
                code,
                r.json::<pb::ErrorBody>()
                    .await
                    .map(|b| b.message)
                    .unwrap_or_default(),
            )
        }
    };
    let (code, msg) = raw("{\"mapId\": \"intersection\", \"frames\": [".into()).await;
    assert_eq!(code, 400, "{msg}");
    let (code, msg) =
        raw("{\"mapId\": \"intersection\", \"frames\": [{\"timestamp\": \"soon\"}]}".into()).await;
    assert_eq!(code, 400, "{msg}");
    assert!(msg.contains("frames[0].timestamp"), "{msg}");
    let (code, msg) = raw("{\"mapId\": \"intersection\", \"colour\": 1}".into()).await;
    assert_eq!(code, 400);
    assert!(msg.contains("unknown field"), "{msg}");
    // Other shapes than the message's: an array for the body, or for options.
    let (code, msg) = raw("[{\"mapId\": \"intersection\"}]".into()).await;
    assert_eq!(code, 400, "{msg}");
    let (code, msg) = raw("{\"mapId\": \"intersection\", \"options\": []}".into()).await;
    assert_eq!(code, 400, "{msg}");
    // Over the body limit: the server answers 413 from the Content-Length and closes the
    // connection without reading the rest, so the client, still writing 5 MiB, may see the
    // connection reset before it reads the answer (HTTP/1.1 without 100-continue). Such a
    // try is sent again; every answer that does arrive must be the 413.
    let huge = format!("{{\"mapId\": \"{}\"}}", "x".repeat(5 << 20));
    let mut answered = None;
    for _ in 0..10 {
        if let Ok(r) = post_raw(huge.clone()).await {
            answered = Some(r.status().as_u16());
            break;
        }
    }
    assert_eq!(answered, Some(413), "no answer in 10 tries, or not 413");
    // gRPC: a message over the limit (tonic's decoder says OUT_OF_RANGE).
    let mut huge = scene(busiest(), None);
    huge.map_id = "x".repeat(5 << 20);
    let status = client.predict(huge.clone()).await.unwrap_err();
    assert_eq!(status.code(), Code::OutOfRange, "{}", status.message());
    // gRPC: 1.5 million empty vehicles (3 MB on the wire, ~150 MB decoded) are refused by
    // their count before they are decoded.
    let mut many = scene(busiest(), None);
    many.frames[1].vehicles = vec![pb::Vehicle::default(); 1_500_000];
    let status = client.predict(many).await.unwrap_err();
    assert_eq!(status.code(), Code::InvalidArgument, "{}", status.message());
    assert!(
        status
            .message()
            .starts_with("frames[1].vehicles: more than 256"),
        "{}",
        status.message()
    );
    // gRPC only: bytes that are no protobuf message.
    let status = raw_grpc(&running, vec![0xff; 16]).await;
    assert_eq!(status.code(), Code::InvalidArgument, "{}", status.message());
    // Nothing above harmed the server.
    let ok = post(&running, &scene(busiest(), Some(1))).await;
    assert_eq!(ok.status().as_u16(), 200);
    running.shutdown().await;
}

/// Sends `body` as the Predict request message, unparsed.
pub(crate) async fn raw_grpc(r: &server::Running, body: Vec<u8>) -> tonic::Status {
    raw_grpc_at(r, "/maip.v1.Predictor/Predict", body).await
}

/// Sends `body` as the request message of the unary method at `path`, unparsed.
pub(crate) async fn raw_grpc_at(
    r: &server::Running,
    path: &'static str,
    body: Vec<u8>,
) -> tonic::Status {
    use tonic::codec::{Codec, EncodeBuf, Encoder};

    #[derive(Default)]
    struct Raw;
    struct RawEncoder;
    impl Encoder for RawEncoder {
        type Item = Vec<u8>;
        type Error = tonic::Status;
        fn encode(&mut self, item: Vec<u8>, dst: &mut EncodeBuf<'_>) -> Result<(), tonic::Status> {
            use bytes::BufMut;
            dst.put_slice(&item);
            Ok(())
        }
    }
    impl Codec for Raw {
        type Encode = Vec<u8>;
        type Decode = pb::PredictResponse;
        type Encoder = RawEncoder;
        type Decoder = tonic_prost::ProstDecoder<pb::PredictResponse>;
        fn encoder(&mut self) -> RawEncoder {
            RawEncoder
        }
        fn decoder(&mut self) -> Self::Decoder {
            tonic_prost::ProstDecoder::default()
        }
    }
    let mut grpc = tonic::client::Grpc::new(channel(r).await);
    grpc.ready().await.unwrap();
    let path = tonic::codegen::http::uri::PathAndQuery::from_static(path);
    grpc.unary(tonic::Request::new(body), path, Raw)
        .await
        .unwrap_err()
}

/// One HTTP answer of a burst: its status, `Retry-After` (s) and body.
#[derive(Debug)]
struct Answer {
    status: u16,
    retry_after: Option<u64>,
    body: String,
}

/// `n` POSTs of the busiest recorded scene at once over HTTP.
async fn dense_http_burst(running: &server::Running, n: usize) -> Vec<Answer> {
    let dense = scene(busiest(), None);
    let http = common::http();
    let url = http_url(running, "/v1/predict");
    futures_join((0..n).map(|_| {
        let (http, url, body) = (http.clone(), url.clone(), dense.clone());
        async move {
            let r = http.post(url).json(&body).send().await.unwrap();
            let retry_after = r
                .headers()
                .get("retry-after")
                .map(|v| v.to_str().unwrap().parse::<u64>().unwrap());
            Answer {
                status: r.status().as_u16(),
                retry_after,
                body: r.text().await.unwrap(),
            }
        }
    }))
    .await
}

/// `n` `Predict` calls of the busiest recorded scene at once over gRPC, a channel each.
async fn dense_grpc_burst(running: &server::Running, n: usize) -> Vec<Result<(), tonic::Status>> {
    let dense = scene(busiest(), None);
    let addr = format!("http://{}", running.grpc_addr);
    futures_join((0..n).map(|_| {
        let (addr, req) = (addr.clone(), dense.clone());
        async move {
            let mut c = PredictorClient::connect(addr).await.unwrap();
            c.predict(req).await.map(|_| ())
        }
    }))
    .await
}

/// A full model queue refuses at once too: the rasterising thread that finds it full answers
/// 429 with why, and the requests that got in are answered.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_model_queue_is_refused_while_queued_requests_succeed() {
    let mut s = settings();
    s.queue_capacity = 1;
    // Passes of tens of ms (dense convolutions), so that the queue surely fills behind one.
    s.convolutions = maip::serve::Convolutions::Dense;
    let running = start(&s).await;
    let answers = dense_http_burst(&running, 16).await;
    assert!(answers.iter().any(|a| a.status == 200), "{answers:?}");
    assert!(
        answers.iter().all(|a| a.status == 200
            || (a.status == 429 && a.body.contains("model queue is full"))),
        "{answers:?}"
    );
    assert!(answers.iter().any(|a| a.status == 429), "{answers:?}");
    running.shutdown().await;
}

/// Overload by latency: with a 1 ms budget and requests of tens of ms (dense convolutions), a
/// burst is refused by its expected wait with 429 and `Retry-After`, or RESOURCE_EXHAUSTED and
/// `grpc-retry-pushback-ms`; the admitted are answered.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_expected_wait_over_the_budget_is_refused_with_a_retry_hint() {
    let mut s = settings();
    s.max_queue_ms = 1;
    s.convolutions = maip::serve::Convolutions::Dense;
    let running = start(&s).await;
    let dense = scene(busiest(), None);
    let http = common::http();
    let url = http_url(&running, "/v1/predict");
    // One alone: the drain rate is measured on it (nothing is refused before a measurement).
    let first = http.post(&url).json(&dense).send().await.unwrap();
    assert_eq!(first.status().as_u16(), 200);
    let answers = dense_http_burst(&running, 16).await;
    let refused: Vec<_> = answers.iter().filter(|a| a.status == 429).collect();
    let admitted = answers.iter().filter(|a| a.status == 200).count();
    assert!(admitted >= 1 && !refused.is_empty(), "{answers:?}");
    assert_eq!(admitted + refused.len(), 16, "{answers:?}");
    for a in &refused {
        assert!(a.body.contains("queue-time budget"), "{a:?}");
        // The body's hint in ms; `Retry-After` is it in whole seconds, rounded up.
        let body: pb::ErrorBody = serde_json::from_str(&a.body).unwrap();
        let ms = body.retry_after_ms.expect("a hint in the body");
        assert!(ms >= 1, "{a:?}");
        assert_eq!(
            a.retry_after,
            Some(u64::from(ms).div_ceil(1000).max(1)),
            "{a:?}"
        );
    }
    // Every place in the backlog given back, refused and admitted alike.
    assert_eq!(running.engine.backlog().vehicles(), 0);
    let metrics = metrics_text(&running).await;
    assert!(metrics.contains("maip_expected_wait_seconds"), "{metrics}");
    // gRPC: the same refusal with its pushback.
    let results = dense_grpc_burst(&running, 16).await;
    let pushed: Vec<u64> = results
        .iter()
        .filter_map(|r| r.as_ref().err())
        .map(|s| {
            assert_eq!(s.code(), Code::ResourceExhausted, "{s:?}");
            s.metadata()
                .get("grpc-retry-pushback-ms")
                .expect("a retry hint")
                .to_str()
                .unwrap()
                .parse()
                .unwrap()
        })
        .collect();
    assert!(
        !pushed.is_empty() && pushed.iter().all(|&ms| ms >= 1),
        "{results:?}"
    );
    assert!(results.iter().any(|r| r.is_ok()), "{results:?}");
    running.shutdown().await;
}

/// The queue-time budget is checked before a prediction's message is decoded: with a backlog
/// of 10 s ahead, bytes that are no message are refused for the wait (RESOURCE_EXHAUSTED, 429),
/// not read as a message (INVALID_ARGUMENT, 400) — a refusal costs no decoding — and once the
/// backlog is gone the same bytes get their own status. After a refusal the short budget of a
/// standing queue applies, and its message says so.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_refusal_by_the_budget_comes_before_decoding() {
    let mut s = settings();
    s.max_queue_ms = 50;
    s.standing_queue_ms = 10;
    s.standing_interval_ms = 60_000;
    let running = start(&s).await;
    let backlog = running.engine.backlog();
    // 1 000 vehicles ahead at 10 ms each, as if admitted and measured.
    backlog.inferred(Duration::from_millis(10), 1);
    let ahead = backlog.admit(1000);
    let first = raw_grpc(&running, vec![0xff; 16]).await;
    assert_eq!(first.code(), Code::ResourceExhausted, "{}", first.message());
    assert!(
        first
            .message()
            .contains("exceeds the queue-time budget (50.0 ms)"),
        "{}",
        first.message()
    );
    // The hint: when the wait would fit the budget — 1 000 vehicles × 10 ms, less 50 ms.
    assert_eq!(
        first.metadata().get("grpc-retry-pushback-ms").unwrap(),
        "9950"
    );
    // From now on the short budget (10 ms). A stream's frame is refused alone, its error
    // with the hint.
    let frame = pb::PredictStreamRequest {
        map_id: "intersection".into(),
        frame: Some(episode().frames[30].to_wire()),
        options: None,
    };
    let mut answers = grpc(&running)
        .await
        .predict_stream(tokio_stream::iter([frame]))
        .await
        .unwrap()
        .into_inner();
    match answers.message().await.unwrap().and_then(|a| a.outcome) {
        Some(Outcome::Error(e)) => {
            assert_eq!(e.code, "RESOURCE_EXHAUSTED", "{}", e.message);
            assert_eq!(e.retry_after_ms, Some(9990), "{}", e.message);
        }
        other => panic!("wanted a refusal, got {other:?}"),
    }
    let not_json = || {
        common::http()
            .post(http_url(&running, "/v1/predict"))
            .header("content-type", "application/json")
            .body("not json")
            .send()
    };
    let res = not_json().await.unwrap();
    assert_eq!(res.status().as_u16(), 429);
    assert_eq!(res.headers().get("retry-after").unwrap(), "10");
    let body: pb::ErrorBody = res.json().await.unwrap();
    assert_eq!(body.retry_after_ms, Some(9990), "{body:?}");
    assert!(
        body.message
            .contains("queue-time budget while the server is refusing (10.0 ms)"),
        "{}",
        body.message
    );
    drop(ahead);
    let status = raw_grpc(&running, vec![0xff; 16]).await;
    assert_eq!(status.code(), Code::InvalidArgument, "{}", status.message());
    assert_eq!(not_json().await.unwrap().status().as_u16(), 400);
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn overload_is_refused_at_once_while_admitted_requests_succeed() {
    let mut s = settings();
    s.max_concurrent_requests = 2;
    // Requests of tens of ms (dense convolutions), so that 16 at once surely overlap.
    s.convolutions = maip::serve::Convolutions::Dense;
    let running = start(&s).await;
    let codes: Vec<u16> = dense_http_burst(&running, 16)
        .await
        .into_iter()
        .map(|a| a.status)
        .collect();
    assert!(codes.iter().all(|c| *c == 200 || *c == 429), "{codes:?}");
    assert!(codes.contains(&200) && codes.contains(&429), "{codes:?}");
    let results: Vec<Result<(), Code>> = dense_grpc_burst(&running, 16)
        .await
        .into_iter()
        .map(|r| r.map_err(|s| s.code()))
        .collect();
    assert!(
        results
            .iter()
            .all(|r| matches!(r, Ok(()) | Err(Code::ResourceExhausted))),
        "{results:?}"
    );
    assert!(
        results.iter().any(|r| r.is_ok()) && results.iter().any(|r| r.is_err()),
        "{results:?}"
    );
    running.shutdown().await;
}

/// A request the client gives up on before the answer (its call dropped: HTTP/2 resets the
/// stream) is still counted, as CANCELLED.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_request_the_client_cancels_is_counted() {
    let mut s = settings();
    s.convolutions = maip::serve::Convolutions::Dense;
    let running = start(&s).await;
    let cancelled = || async {
        let m = metrics_text(&running).await;
        m.lines()
            .find_map(|l| {
                l.strip_prefix(
                    r#"maip_requests_total{transport="grpc",rpc="Predict",code="CANCELLED"} "#,
                )
            })
            .map_or(0, |n| n.parse::<u64>().unwrap())
    };
    let before = cancelled().await;
    let mut dense = scene(busiest(), None);
    dense.options.get_or_insert_default().samples = 100;
    let mut c = grpc(&running).await;
    // Dense convolutions take tens of ms: 2 ms is surely before the answer.
    let gave_up = tokio::time::timeout(Duration::from_millis(2), c.predict(dense)).await;
    assert!(gave_up.is_err(), "answered within 2 ms");
    let mut counted = false;
    for _ in 0..100 {
        if cancelled().await > before {
            counted = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    assert!(counted, "the cancelled call is counted");
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_deadline_is_honoured() {
    // The dense convolutions make a request take long enough (tens of ms) that a deadline a
    // quarter of its time cannot be met by luck; the sparse default answers in ~2 ms.
    let mut s = settings();
    s.convolutions = maip::serve::Convolutions::Dense;
    let running = start(&s).await;
    let mut dense = scene(busiest(), None);
    dense.options.get_or_insert_default().samples = 100;
    let res = common::http()
        .post(http_url(&running, "/v1/predict"))
        .header("x-request-timeout-ms", "1")
        .json(&dense)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status().as_u16(), 504);
    // A generous deadline is met; a quarter of the fastest of three (after a first, cold one)
    // is the tight deadline below.
    let mut client = grpc(&running).await;
    let mut full = Duration::MAX;
    for _ in 0..4 {
        let mut req = tonic::Request::new(dense.clone());
        req.set_timeout(Duration::from_secs(30));
        let started = std::time::Instant::now();
        let done = client.predict(req).await.unwrap().into_inner();
        full = full.min(started.elapsed());
        assert!(done.timings.unwrap().total_ms > 1.0);
    }
    let tight = (full / 4).max(Duration::from_millis(2));
    // The gRPC handler reads `grpc-timeout` and answers DEADLINE_EXCEEDED (called in-process:
    // over the wire tonic's client also runs its own timer and may report CANCELLED first).
    use pb::predictor_server::Predictor as _;
    let service = maip::serve::grpc::Predictor::new(running.engine.clone());
    let mut req = tonic::Request::new(dense.clone());
    let header = format!("{}u", tight.as_micros());
    req.metadata_mut()
        .insert("grpc-timeout", header.parse().unwrap());
    let status = service.predict(req).await.unwrap_err();
    assert_eq!(
        status.code(),
        Code::DeadlineExceeded,
        "{}",
        status.message()
    );
    // Over the wire: the call ends at its deadline, not when the prediction would be ready.
    let mut req = tonic::Request::new(dense.clone());
    req.set_timeout(tight);
    let started = std::time::Instant::now();
    let status = client.predict(req).await.unwrap_err();
    assert!(
        matches!(status.code(), Code::DeadlineExceeded | Code::Cancelled),
        "{status:?}"
    );
    assert!(
        started.elapsed() < full,
        "{:?} vs {full:?}",
        started.elapsed()
    );
    running.shutdown().await;
}

/// `maip serve` as a process, on ports it picks (read from its log), with `args` after the
/// local ones and `env_remove` unset; returned once its readiness probe says 200, with its
/// HTTP base URL.
async fn ready_binary(
    args: &[&str],
    env_remove: &[&str],
) -> (tokio::process::Child, common::ServerLog, String) {
    let mut cmd = tokio::process::Command::new(env!("CARGO_BIN_EXE_maip"));
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["serve", "--host", "127.0.0.1", "--log-json"])
        .args(args)
        .env("MAIP_HTTP_PORT", "0")
        .env("MAIP_GRPC_PORT", "0")
        .stderr(std::process::Stdio::piped())
        .kill_on_drop(true);
    for v in env_remove {
        cmd.env_remove(v);
    }
    let mut child = cmd.spawn().unwrap();
    let mut log = common::ServerLog::follow(&mut child);
    let (http_addr, _) = log.listening().await;
    let base = format!("http://{http_addr}");
    let http = common::http();
    let mut ready = false;
    for _ in 0..600 {
        if let Ok(r) = http.get(format!("{base}/v2/health/ready")).send().await
            && r.status() == 200
        {
            ready = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    assert!(ready, "the server became ready");
    (child, log, base)
}

/// The real binary, as a container runs it: SIGTERM while four requests are in flight — the
/// server's own gauge says all four were admitted before the signal is sent, and its
/// "shutting down" line counts them — every one is answered, and the process exits 0, logging
/// JSON lines. The ports are the ones the server bound (port 0), read from its log.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_drains_in_flight_requests() {
    // Dense convolutions and K = 100: the four requests take long enough to be seen in
    // flight; and every request admitted, whatever the expected wait (a drain test).
    let args = ["--convolutions", "dense", "--max-queue-ms", "0"];
    let (mut child, log, base) = ready_binary(&args, &[]).await;
    let http = common::http();

    let mut dense = scene(busiest(), None);
    dense.options.get_or_insert_default().samples = 100;
    let inflight: Vec<_> = (0..4)
        .map(|_| {
            let (http, url, body) = (http.clone(), format!("{base}/v1/predict"), dense.clone());
            tokio::spawn(async move {
                http.post(url)
                    .json(&body)
                    .send()
                    .await
                    .map(|r| r.status().as_u16())
            })
        })
        .collect();
    // Wait until the server has admitted all four, then signal.
    let admitted = async {
        loop {
            let m = http
                .get(format!("{base}/metrics"))
                .send()
                .await
                .unwrap()
                .text()
                .await
                .unwrap();
            if m.lines().any(|l| l == "maip_requests_in_flight 4") {
                return;
            }
            tokio::time::sleep(Duration::from_millis(2)).await;
        }
    };
    tokio::time::timeout(Duration::from_secs(20), admitted)
        .await
        .expect("four requests in flight");
    let pid = child.id().unwrap().to_string();
    assert!(
        std::process::Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let mut codes = Vec::new();
    for r in inflight {
        codes.push(r.await.unwrap().unwrap());
    }
    assert_eq!(codes, [200; 4]);
    let status = tokio::time::timeout(Duration::from_secs(20), child.wait())
        .await
        .unwrap()
        .unwrap();
    assert!(status.success(), "{status:?}");
    let lines = log.lines().await;
    let said = |m: &str| lines.iter().find(|l| l["fields"]["message"] == m);
    assert!(said("signal received").is_some(), "{lines:?}");
    let down = said("shutting down").expect("a shutting-down line");
    assert_eq!(down["fields"]["in_flight"], 4, "{down}");
    assert!(said("drained").is_some(), "{lines:?}");
}

/// Each thread of this process by name, with its niceness (Linux's /proc).
fn threads_and_niceness() -> Vec<(String, i32)> {
    let mut out = Vec::new();
    for task in std::fs::read_dir("/proc/self/task").unwrap().flatten() {
        let read = |f: &str| std::fs::read_to_string(task.path().join(f)).ok();
        let (Some(comm), Some(stat)) = (read("comm"), read("stat")) else {
            continue; // the thread ended meanwhile
        };
        // stat's fields after the name in parentheses: state is the 3rd, nice the 19th.
        let after = &stat[stat.rfind(')').unwrap() + 2..];
        let nice = after.split(' ').nth(16).unwrap().parse().unwrap();
        out.push((comm.trim().to_owned(), nice));
    }
    out
}

/// The rasterising and model threads run niced (`--compute-nice`, 19 by default), the
/// transports' threads not: under overload a refusal is answered ahead of admitted work
/// (scripts/overload.sh measures it).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn compute_threads_run_below_the_transports() {
    let running = start(&settings()).await;
    let _ = grpc_client_predict(&running, scene(busiest(), Some(1))).await;
    let compute = || {
        threads_and_niceness()
            .into_iter()
            .filter(|(name, _)| name.starts_with("maip-features") || name.starts_with("maip-model"))
            .collect::<Vec<_>>()
    };
    // Other tests' servers start beside this one, and a thread just spawned has not lowered
    // its priority yet: read again until every compute thread has (within 2 s).
    let mut threads = compute();
    for _ in 0..20 {
        if threads.iter().all(|(_, nice)| *nice == 19) {
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
        threads = compute();
    }
    assert!(
        threads.iter().any(|(n, _)| n.starts_with("maip-features"))
            && threads.iter().any(|(n, _)| n == "maip-model"),
        "{threads:?}"
    );
    assert!(threads.iter().all(|(_, nice)| *nice == 19), "{threads:?}");
    // This test's runtime threads, on which the server's transports run here, keep the
    // niceness the process started with (the suite may run under `nice`): its main thread's.
    let nice = |stat: &str| -> i32 {
        let stat = std::fs::read_to_string(stat).unwrap();
        stat[stat.rfind(')').unwrap() + 2..]
            .split(' ')
            .nth(16)
            .unwrap()
            .parse()
            .unwrap()
    };
    let (me, process) = (nice("/proc/thread-self/stat"), nice("/proc/self/stat"));
    assert_eq!(me, process);
    running.shutdown().await;
}

/// A process's resident memory and its peak, MiB (Linux's /proc).
fn resident_and_peak_mib(pid: u32) -> (u64, u64) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let kib = |key: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
            .unwrap_or_else(|| panic!("{key} in {status}"))
    };
    (kib("VmRSS:") / 1024, kib("VmHWM:") / 1024)
}

/// The real binary, whose allocator is set up in its `main.rs`: after four 3.9 MB bodies of
/// 1.3 million empty vehicles at once, each refused by its count (422), the server's resident
/// memory grew by less than 100 MB and comes back to within 20 % of where it was (issue 23's
/// bar). With mimalloc's defaults it stayed at its peak (+46 % in the test profile).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn refused_large_bodies_give_their_memory_back() {
    let (child, _log, base) = ready_binary(
        &["--map", "scenarios/intersection"],
        &["MIMALLOC_PURGE_DELAY", "MIMALLOC_ARENA_EAGER_COMMIT"],
    )
    .await;
    let pid = child.id().unwrap();
    let http = common::http();
    // One good prediction served: the baseline is a server at work, its connection and
    // answer paths used once.
    let good = http
        .post(format!("{base}/v1/predict"))
        .json(&scene(busiest(), Some(1)))
        .send()
        .await
        .unwrap();
    assert_eq!(good.status(), 200);
    tokio::time::sleep(Duration::from_secs(1)).await;
    let (before, _) = resident_and_peak_mib(pid);

    let body = bytes::Bytes::from(
        [
            &br#"{"mapId":"intersection","frames":[{"vehicles":["#[..],
            &vec!["{}"; 1_300_000].join(",").into_bytes(),
            b"]}]}",
        ]
        .concat(),
    );
    let refused: Vec<_> = (0..4)
        .map(|_| {
            let (http, url, body) = (http.clone(), format!("{base}/v1/predict"), body.clone());
            tokio::spawn(async move {
                http.post(url)
                    .header("content-type", "application/json")
                    .body(body)
                    .send()
                    .await
                    .map(|r| r.status().as_u16())
            })
        })
        .collect();
    for r in refused {
        assert_eq!(r.await.unwrap().unwrap(), 422);
    }
    // Back within 5 s (it usually is by the time the last answer is read).
    let bound = before as f64 * 1.2;
    let mut after_and_peak = resident_and_peak_mib(pid);
    for _ in 0..20 {
        if after_and_peak.0 as f64 <= bound {
            break;
        }
        tokio::time::sleep(Duration::from_millis(250)).await;
        after_and_peak = resident_and_peak_mib(pid);
    }
    let (after, peak) = after_and_peak;
    assert!(peak < before + 100, "{before} MiB before, peak {peak} MiB");
    assert!(
        after as f64 <= bound,
        "{before} MiB before, peak {peak} MiB, {after} MiB 5 s after"
    );
}

/// The wgpu backend (on CI: Mesa's software Vulkan, WGSL shaders) answers a seeded scene as
/// the CPU backend does, up to float rounding: the noise is drawn on the host from the
/// request's seed, so only the arithmetic differs.
#[cfg(feature = "wgpu")]
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cpu_and_wgpu_backends_agree() {
    let cpu = start(&settings()).await;
    let mut s = settings();
    s.backend = maip::serve::Backend::Wgpu;
    let gpu = server::start(&s).await.unwrap();
    // First use compiles every shader: slow on a software rasteriser.
    assert!(gpu.engine.wait_ready(Duration::from_secs(300)).await);
    let req = scene(busiest(), Some(5));
    let a = cpu.engine.predict(req.clone(), None).await.unwrap();
    let b = gpu.engine.predict(req, None).await.unwrap();
    assert_eq!(gpu.engine.model_info().backend, "wgpu");
    assert_eq!(a.vehicles.len(), b.vehicles.len());
    let mut worst = [0f64; 3];
    for (va, vb) in a.vehicles.iter().zip(&b.vehicles) {
        assert_eq!(va.vehicle_id, vb.vehicle_id);
        for (sa, sb) in va.samples.iter().zip(&vb.samples) {
            for (pa, pb) in sa.points.iter().zip(&sb.points) {
                worst[0] = worst[0].max((pa.speed - pb.speed).abs());
                worst[1] = worst[1].max((pa.yaw - pb.yaw).abs());
                worst[2] = worst[2].max((pa.x - pb.x).abs().max((pa.y - pb.y).abs()));
            }
        }
    }
    // speed m/s, yaw rad, position m
    assert!(
        worst[0] < 1e-3 && worst[1] < 1e-3 && worst[2] < 5e-3,
        "largest differences: speed {:.2e}, yaw {:.2e}, position {:.2e}",
        worst[0],
        worst[1],
        worst[2]
    );
    cpu.shutdown().await;
    gpu.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn map_geometry_and_examples_over_both_transports() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut s = settings();
    s.maps = vec![root.join("scenarios")];
    let running = start(&s).await;
    let mut g = grpc(&running).await;

    // The geometry: the same over both transports, and what the map's rasters are drawn from.
    let geometry = g
        .get_map_geometry(pb::GetMapGeometryRequest {
            map_id: "far-origin".into(),
        })
        .await
        .unwrap()
        .into_inner();
    let over_http: pb::MapGeometry =
        common::get_json(http_url(&running, "/v1/maps/far-origin/geometry")).await;
    assert_eq!(geometry, over_http);
    let info = geometry.map.as_ref().unwrap();
    assert_eq!(info.id, "far-origin");
    let size = info.resolution_m * f64::from(info.cells);
    let inside = |p: &pb::Point| {
        (info.origin_x - size..info.origin_x + 2.0 * size).contains(&p.x)
            && (info.origin_y - size..info.origin_y + 2.0 * size).contains(&p.y)
    };
    assert!(!geometry.lanes.is_empty() && !geometry.signal_heads.is_empty());
    for lane in &geometry.lanes {
        let strip = lane.strip.as_ref().unwrap();
        assert!(strip.width > 0.0 && strip.centre.len() >= 2, "{}", lane.id);
        // In the map's own frame: 5 km from the origin, around its raster square.
        assert!(strip.centre.iter().all(inside), "{}", lane.id);
    }
    for h in &geometry.signal_heads {
        assert!(info.signal_groups.contains(&h.group), "{}", h.group);
    }
    let missing = g
        .get_map_geometry(pb::GetMapGeometryRequest {
            map_id: "nowhere".into(),
        })
        .await
        .unwrap_err();
    assert_eq!(missing.code(), Code::NotFound);
    let res = common::http()
        .get(http_url(&running, "/v1/maps/nowhere/geometry"))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 404);

    // The examples: one per map that ships one, flagged by whether the model saw its map.
    let examples = g
        .list_examples(pb::ListExamplesRequest {})
        .await
        .unwrap()
        .into_inner()
        .examples;
    let ids: Vec<(&str, bool)> = examples
        .iter()
        .map(|e| (e.id.as_str(), e.trained_map))
        .collect();
    assert_eq!(
        ids,
        [
            ("far-origin-seed-7001", false),
            ("five-arm-seed-7001", true),
            ("intersection-seed-7001", true),
            ("y-junction-seed-7001", false),
        ]
    );
    let example = g
        .get_example(pb::GetExampleRequest {
            example_id: "far-origin-seed-7001".into(),
        })
        .await
        .unwrap()
        .into_inner();
    assert_eq!(example.frames.len(), 300);
    assert_eq!(example.info.as_ref().unwrap().frames, 300);
    let over_http: pb::Example =
        common::get_json(http_url(&running, "/v1/examples/far-origin-seed-7001")).await;
    assert_eq!(example, over_http);
    // Any T_h consecutive frames of it are a request the server answers.
    let t = (9..example.frames.len())
        .max_by_key(|&t| example.frames[t].vehicles.len())
        .unwrap();
    let p = g
        .predict(pb::PredictRequest {
            map_id: "far-origin".into(),
            frames: example.frames[t - 9..=t].to_vec(),
            options: Some(pb::PredictOptions {
                samples: 2,
                seed: Some(1),
                ..Default::default()
            }),
        })
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        p.vehicles.len() + p.vehicles_outside_map.len(),
        example.frames[t].vehicles.len()
    );
    assert!(!p.vehicles.is_empty());
    let missing = g
        .get_example(pb::GetExampleRequest {
            example_id: "nowhere".into(),
        })
        .await
        .unwrap_err();
    assert_eq!(missing.code(), Code::NotFound);
    assert!(
        missing.message().contains("five-arm-seed-7001"),
        "{}",
        missing.message()
    );
    running.shutdown().await;
}
