//! The client, its CLI and the load harness against real servers (the shipped model and map,
//! ephemeral ports), over both transports, with scenes from a SUMO episode recorded here.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::Duration;

use maip::scene::Episode;
use maip::serve::{Settings, server};
use maip_client::load::{self, LoadConfig, Mode, Transport, Workload};
use maip_client::maps::GroupNames;
use maip_client::{Client, GrpcClient, HttpClient, Target, api, replay, scenes};
use tonic::Code;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// 40 recorded seconds of the shipped scenario, written where the CLI can read it too.
fn recorded() -> &'static (tempfile::TempDir, PathBuf, Episode) {
    static EP: OnceLock<(tempfile::TempDir, PathBuf, Episode)> = OnceLock::new();
    EP.get_or_init(|| {
        let sumo = maip::sim::Sumo::locate(None).unwrap_or_else(|e| panic!("{e}"));
        let scenario = maip::scenario::Scenario::load(&root().join("scenarios/intersection"))
            .expect("the shipped scenario loads");
        let settings = maip::sim::RecordSettings {
            seed: 9001,
            duration_s: 40.0,
            scale: 1.0,
        };
        let ep = maip::sim::record(&sumo, &scenario, &settings).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let base = dir.path().join("seed-9001");
        maip::dataset::format::write_episode(&base, &ep).unwrap();
        (dir, base, ep)
    })
}

fn episode() -> &'static Episode {
    &recorded().2
}

async fn start() -> server::Running {
    let s = Settings::local(&root());
    let running = server::start(&s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    running
}

fn options(seed: Option<u64>) -> api::PredictOptions {
    api::PredictOptions {
        samples: 20,
        seed,
        ..Default::default()
    }
}

/// A scene of T_h frames with some vehicles in its last frame.
fn scene(seed: Option<u64>) -> api::PredictRequest {
    let t = scenes::windows_at_density(episode(), 10, 6, 2)[0];
    scenes::request(episode(), "intersection", 10, t, &options(seed))
}

async fn clients(r: &server::Running) -> (GrpcClient, HttpClient) {
    (
        GrpcClient::connect(&r.grpc_addr.to_string()).await.unwrap(),
        HttpClient::new(&r.http_addr.to_string()).unwrap(),
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn both_transports_give_the_same_answers() {
    let running = start().await;
    let (g, h) = clients(&running).await;
    let req = scene(Some(7));
    let mut a = g.predict(&req, Some(Duration::from_secs(5))).await.unwrap();
    let mut b = h.predict(&req, Some(Duration::from_secs(5))).await.unwrap();
    assert!(!a.vehicles.is_empty());
    assert_eq!(a.vehicles[0].samples.len(), 20);
    assert!(a.timings.unwrap().total_ms > 0.0);
    a.timings = None;
    b.timings = None;
    assert_eq!(a, b);
    assert_eq!(g.model_info().await.unwrap(), h.model_info().await.unwrap());
    let maps = g.list_maps().await.unwrap();
    assert_eq!(maps, h.list_maps().await.unwrap());
    assert_eq!(maps.maps[0].id, "intersection");
    assert!(g.serving("").await.unwrap());
    assert!(h.ready().await.unwrap() && h.live().await.unwrap());
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn errors_keep_the_servers_status_and_message() {
    let running = start().await;
    let (g, h) = clients(&running).await;
    let mut unknown = scene(None);
    unknown.map_id = "atlantis".into();
    let mut nan = scene(None);
    nan.frames[9].vehicles[0].speed = f64::NAN;
    let mut too_many = scene(None);
    too_many.options.get_or_insert_default().samples = 100_000;
    let cases = [
        (unknown, Code::NotFound, 404, "atlantis"),
        (
            nan,
            Code::InvalidArgument,
            422,
            "frames[9].vehicles[0].speed",
        ),
        (too_many, Code::InvalidArgument, 422, "samples"),
    ];
    for (req, code, status, needle) in cases {
        for (transport, e) in [
            ("grpc", g.predict(&req, None).await.unwrap_err()),
            ("http", h.predict(&req, None).await.unwrap_err()),
        ] {
            let maip_client::Error::Status {
                code: got,
                http_status,
                message,
                ..
            } = &e
            else {
                panic!("{transport}: {e:?}");
            };
            assert_eq!(*got, code, "{transport}: {message}");
            assert!(message.contains(needle), "{transport}: {message}");
            if transport == "http" {
                assert_eq!(*http_status, Some(status));
            }
        }
    }
    // Nobody listening: a connection error, not a status.
    let closed = {
        let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        l.local_addr().unwrap()
    };
    assert!(matches!(
        GrpcClient::connect(&closed.to_string()).await,
        Err(maip_client::Error::Connect { .. })
    ));
    let e = HttpClient::new(&closed.to_string())
        .unwrap()
        .predict(&scene(None), None)
        .await
        .unwrap_err();
    assert!(matches!(e, maip_client::Error::Connect { .. }), "{e:?}");
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_stream_answers_every_frame_in_order() {
    let running = start().await;
    let (g, _) = clients(&running).await;
    let (mut tx, mut rx) = g
        .open_stream("intersection", &options(Some(1)))
        .await
        .unwrap();
    for (i, f) in episode().frames[100..115].iter().enumerate() {
        let mut frame = f.to_wire();
        // A moment with nobody on the road: an empty answer, and the stream goes on.
        if i == 7 {
            frame.vehicles.clear();
        }
        tx.send(&frame).await.unwrap();
        let (index, p) = rx.next().await.unwrap().unwrap();
        assert_eq!(index, i as u64);
        assert_eq!(p.vehicles.len(), frame.vehicles.len());
        assert_eq!(p.timestamp, frame.timestamp);
    }
    running.shutdown().await;
}

fn workload() -> Workload {
    let eps = vec![("recorded".to_owned(), episode().clone())];
    let o = options(None);
    Workload {
        scenes: scenes::at_density(&eps, "intersection", 10, 6, &o).unwrap(),
        episodes: vec![episode().frames.iter().map(|f| f.to_wire()).collect()],
        map_id: "intersection".into(),
        options: o,
    }
}

fn config(addr: String, transport: Transport, mode: Mode) -> LoadConfig {
    LoadConfig {
        addr,
        transport,
        mode,
        duration: Duration::from_secs(2),
        warmup: Duration::from_millis(300),
        max_requests: None,
        timeout: Duration::from_secs(2),
        max_in_flight: 64,
        streams: 2,
        // More than one, so that the runs below also spread their calls round robin.
        connections: 2,
        retry_hints: true,
    }
}

/// At a rate the 2-core machine sustains, every transport and mode answers everything, and
/// the percentiles are ordered and plausible.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_harness_measures_a_real_server_without_errors_at_a_low_rate() {
    let running = start().await;
    let w = workload();
    let (grpc, http) = (running.grpc_addr.to_string(), running.http_addr.to_string());
    let runs = [
        config(grpc.clone(), Transport::Grpc, Mode::Open { rate: 10.0 }),
        config(http.clone(), Transport::Http, Mode::Open { rate: 10.0 }),
        config(
            grpc.clone(),
            Transport::GrpcStream,
            Mode::Open { rate: 10.0 },
        ),
        config(http, Transport::Http, Mode::Closed { concurrency: 2 }),
        config(grpc, Transport::GrpcStream, Mode::Closed { concurrency: 2 }),
    ];
    for cfg in runs {
        let r = load::run(&cfg, &w).await.unwrap();
        let what = format!("{} {}", cfg.transport.name(), r.load());
        assert_eq!(r.error_count(), 0, "{what}: {:?}", r.error_messages);
        let l = r.latency_ms;
        assert!(r.ok >= 5, "{what}: {} answers", r.ok);
        assert!(
            0.0 < l.p50 && l.p50 <= l.p90 && l.p90 <= l.p99 && l.p99 <= l.p999 && l.p999 <= l.max,
            "{what}: {l:?}"
        );
        // The client waits at least as long as the server works.
        assert!(
            r.server_ms.p50 > 0.0 && r.server_ms.p50 <= l.p50 + 0.5,
            "{what}"
        );
        assert!(r.vehicles_per_s > 0.0);
        if let Mode::Open { rate } = cfg.mode {
            // Offered 10/s for 2 s: about 20 measured answers.
            assert!((14..=24).contains(&r.ok), "{what}: {} answers", r.ok);
            assert!(
                r.throughput_rps > 0.6 * rate,
                "{what}: {}",
                r.throughput_rps
            );
        }
        assert!(r.markdown().contains("| p50 ms |"));
    }
    running.shutdown().await;
}

/// In closed loop a refused client waits the server's hint before sending again: with one
/// place for four clients the hint is about when it frees, so each answer costs about one
/// refusal per other client; told to ignore it, the same clients send again at once: their
/// first 100 requests are nearly all refused, at once. (Bounded so: a storm of seconds starves
/// the other tests' servers, whose compute threads are niced, and they refuse too.)
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn closed_loop_clients_wait_the_retry_hint_unless_told_not_to() {
    let mut s = Settings::local(&root());
    s.max_concurrent_requests = 1;
    let running = server::start(&s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    let w = workload();
    let mut cfg = config(
        running.http_addr.to_string(),
        Transport::Http,
        Mode::Closed { concurrency: 4 },
    );
    let waiting = load::run(&cfg, &w).await.unwrap();
    cfg.retry_hints = false;
    cfg.max_requests = Some(100);
    let started = std::time::Instant::now();
    let storming = load::run(&cfg, &w).await.unwrap();
    let storm_s = started.elapsed().as_secs_f64();
    let per_answer = |r: &load::Report| r.error_count() as f64 / r.ok.max(1) as f64;
    assert!(waiting.ok >= 5, "{:?}", waiting.error_messages);
    // Measured: 2.7 an answer idle, 2.2–3.4 with both cores busy beside (with the backlog's
    // drain time as the hint, 5 and ~100).
    assert!(
        per_answer(&waiting) <= 8.0,
        "{} refusals for {} answers while waiting the hint",
        waiting.error_count(),
        waiting.ok
    );
    assert!(
        storming.error_count() >= 80 && per_answer(&storming) > 2.0 * per_answer(&waiting),
        "{} refusals for {} answers resending at once; {} for {} waiting",
        storming.error_count(),
        storming.ok,
        waiting.error_count(),
        waiting.ok
    );
    // Waiting, 100 requests would take about 25 answers' time, over 100 ms.
    assert!(storm_s < 2.0, "100 requests in {storm_s:.2} s");
    assert!(
        storming.load().contains("resent at once"),
        "{}",
        storming.load()
    );
    running.shutdown().await;
}

/// `max_requests` bounds a run, and an unreachable server is an error, not a hang.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn runs_are_bounded() {
    let running = start().await;
    let mut cfg = config(
        running.grpc_addr.to_string(),
        Transport::Grpc,
        Mode::Closed { concurrency: 2 },
    );
    cfg.duration = Duration::from_secs(30);
    cfg.max_requests = Some(12);
    let started = std::time::Instant::now();
    let r = load::run(&cfg, &workload()).await.unwrap();
    assert!(r.ok + r.error_count() <= 12 && r.ok >= 10, "{}", r.ok);
    assert!(started.elapsed() < Duration::from_secs(20));
    running.shutdown().await;
    cfg.max_requests = None;
    assert!(load::run(&cfg, &workload()).await.is_err());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn replay_streams_an_episode_and_draws_the_predictions() {
    let running = start().await;
    let (g, _) = clients(&running).await;
    let sc = maip::scenario::Scenario::load(&root().join("scenarios/intersection")).unwrap();
    let (_, _, layout) = maip::map::load(&sc, 1.0).unwrap();
    let out = tempfile::tempdir().unwrap();
    let cfg = replay::ReplayConfig {
        from: 100,
        frames: 10,
        rate_hz: 0.0,
        options: options(Some(3)),
        every: 5,
        out: out.path().to_owned(),
    };
    let s = replay::replay(&g, "intersection", &layout, episode(), &cfg)
        .await
        .unwrap();
    assert_eq!(s.frames, 10);
    assert_eq!(s.pictures.len(), 2);
    for p in &s.pictures {
        assert!(
            std::fs::metadata(p).unwrap().len() > 10_000,
            "{}",
            p.display()
        );
    }
    running.shutdown().await;
}

/// The binaries as a user runs them: `maip-client predict/health/model` and `maip-load` with
/// its reports.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_command_lines_work() {
    let running = start().await;
    let grpc = running.grpc_addr.to_string();
    let http = running.http_addr.to_string();
    let client = |args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_maip-client"))
            .args(args)
            .output()
            .unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).into_owned(),
        )
    };
    let example = root().join("docs/examples/scene.json");
    let example = example.to_str().unwrap();
    let (code, out) = tokio::task::block_in_place(|| {
        client(&[
            "--grpc", &grpc, "predict", "--scene", example, "--format", "table",
        ])
    });
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("7 vehicles"), "{out}");
    let (code, out) =
        tokio::task::block_in_place(|| client(&["--http", &http, "predict", "--scene", example]));
    assert_eq!(code, Some(0));
    let r: api::PredictResponse = serde_json::from_str(&out).unwrap();
    assert_eq!(r.vehicles.len(), 7);
    assert_eq!(r.vehicles[0].samples.len(), 3);
    for t in [["--grpc", grpc.as_str()], ["--http", http.as_str()]] {
        let (code, out) = tokio::task::block_in_place(|| client(&[t[0], t[1], "health"]));
        assert_eq!((code, out.trim()), (Some(0), "ready"));
    }
    let (code, out) = tokio::task::block_in_place(|| client(&["--grpc", &grpc, "model"]));
    assert_eq!(code, Some(0));
    assert!(out.contains("\"historyFrames\": 10"), "{out}");

    let reports = tempfile::tempdir().unwrap();
    let base = reports.path().join("run");
    let episode = recorded().1.to_str().unwrap().to_owned();
    let o = tokio::task::block_in_place(|| {
        Command::new(env!("CARGO_BIN_EXE_maip-load"))
            .args(["--addr", &http, "--transport", "http", "--rate", "8"])
            .args([
                "--duration-s",
                "2",
                "--warmup-s",
                "0.5",
                "--episode",
                &episode,
            ])
            .args(["--out", base.to_str().unwrap()])
            .output()
            .unwrap()
    });
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(base.with_extension("md")).unwrap();
    assert!(md.contains("| http | open loop, 8 /s |"), "{md}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(base.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(json["errors"], serde_json::json!({}));
    assert!(json["latency_ms"]["p99"].as_f64().unwrap() > 0.0);
    running.shutdown().await;

    // Nothing listens now: health says so with its exit code.
    let (code, out) = tokio::task::block_in_place(|| client(&["--grpc", &grpc, "health"]));
    assert_eq!((code, out.trim()), (Some(1), "not ready"));
    let _ = Client::connect(&Target::Http(http)).await;
}

/// Map administration through the library, over both transports, and through the CLI.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn maps_are_registered_listed_and_deleted_over_both_transports() {
    let store = tempfile::tempdir().unwrap();
    let mut s = Settings::local(&root());
    s.admin_token = Some("t0ken".into());
    s.map_store = store.path().to_owned();
    let running = server::start(&s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    let (g, h) = clients(&running).await;
    let tee = maip_client::maps::from_scenario(&root().join("scenarios/t-junction"), Some("tee"))
        .unwrap();
    let r = g.register_map(&tee, "t0ken").await.unwrap();
    assert!(!r.replaced);
    let net = root().join("scenarios/y-junction/y-junction.net.xml");
    let why = maip_client::maps::from_net(&net, "why", "J", 0.0, GroupNames::Compass).unwrap();
    assert!(why.signal_groups.is_empty(), "an unsignalised junction");
    let r = h.register_map(&why, "t0ken").await.unwrap();
    assert_eq!(r.map.unwrap().source(), api::MapSource::Registered);
    // A net from OpenStreetMap: its groups named by compass, or by its way ids.
    let osm = root().join("docs/examples/osm/osm.net.xml");
    for (names, want) in [
        (GroupNames::Compass, ["E.slr+W.slr", "N.slr+S.slr"]),
        (GroupNames::Links, ["-11.slr+10#1.slr", "-13.slr+12.slr"]),
    ] {
        let req = maip_client::maps::from_net(&osm, "osm", "1", 0.0, names).unwrap();
        let info = g.register_map(&req, "t0ken").await.unwrap().map.unwrap();
        assert_eq!(info.signal_groups, want, "{names:?}");
    }
    g.delete_map("osm", "t0ken").await.unwrap();
    let e = h.register_map(&why, "wrong").await.unwrap_err();
    assert_eq!(e.code(), Some(Code::PermissionDenied));
    let ids: Vec<String> = g
        .list_maps()
        .await
        .unwrap()
        .maps
        .into_iter()
        .map(|m| m.id)
        .collect();
    assert_eq!(ids, ["intersection", "tee", "why"]);
    assert_eq!(h.map("tee").await.unwrap().id, "tee");
    h.delete_map("tee", "t0ken").await.unwrap();
    let e = g.delete_map("tee", "t0ken").await.unwrap_err();
    assert_eq!(e.code(), Some(Code::NotFound));

    let cli = |args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_maip-client"))
            .args(args)
            .env("MAIP_ADMIN_TOKEN", "t0ken")
            .output()
            .unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).into_owned(),
        )
    };
    let grpc = running.grpc_addr.to_string();
    let http = running.http_addr.to_string();
    let dir = root().join("scenarios/five-arm");
    let (code, out) = tokio::task::block_in_place(|| {
        cli(&[
            "--grpc",
            &grpc,
            "map",
            "register",
            "--scenario",
            dir.to_str().unwrap(),
        ])
    });
    assert_eq!(code, Some(0), "{out}");
    let r: api::RegisterMapResponse = serde_json::from_str(&out).unwrap();
    assert_eq!(r.map.unwrap().id, "five-arm");
    let (code, out) = tokio::task::block_in_place(|| cli(&["--http", &http, "map", "list"]));
    assert_eq!(code, Some(0));
    assert!(out.contains("\"five-arm\""), "{out}");
    let (code, _) =
        tokio::task::block_in_place(|| cli(&["--http", &http, "map", "delete", "five-arm"]));
    assert_eq!(code, Some(0));
    let (code, _) =
        tokio::task::block_in_place(|| cli(&["--http", &http, "map", "delete", "five-arm"]));
    assert_eq!(code, Some(1));
    // A net through the CLI: compass names unless asked for the server's.
    let osm = osm.to_str().unwrap();
    for (flag, want) in [(None, "E.slr+W.slr"), (Some("links"), "-11.slr+10#1.slr")] {
        let mut args = vec!["--http", &http, "map", "register", "--net", osm];
        args.extend(["--junction", "1", "--id", "osm"]);
        if let Some(f) = flag {
            args.extend(["--group-names", f]);
        }
        let (code, out) = tokio::task::block_in_place(|| cli(&args));
        assert_eq!(code, Some(0), "{out}");
        let r: api::RegisterMapResponse = serde_json::from_str(&out).unwrap();
        assert_eq!(r.map.unwrap().signal_groups[0], want, "{flag:?}");
    }
    running.shutdown().await;
}

/// A CA and a certificate it signs for `localhost`, as files in `dir`; the CA's PEM.
fn test_pki(dir: &Path) -> String {
    use rcgen::{BasicConstraints, CertificateParams, IsCa, Issuer, KeyPair};
    let ca_key = KeyPair::generate().unwrap();
    let mut ca = CertificateParams::new(Vec::<String>::new()).unwrap();
    ca.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
    let ca_cert = ca.self_signed(&ca_key).unwrap();
    let issuer = Issuer::new(ca, ca_key);
    let key = KeyPair::generate().unwrap();
    let leaf = CertificateParams::new(vec!["localhost".to_owned()])
        .unwrap()
        .signed_by(&key, &issuer)
        .unwrap();
    std::fs::write(dir.join("server.pem"), leaf.pem()).unwrap();
    std::fs::write(dir.join("server.key"), key.serialize_pem()).unwrap();
    ca_cert.pem()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn clients_send_their_key_and_speak_tls_to_a_server_that_wants_both() {
    let dir = tempfile::tempdir().unwrap();
    let ca = test_pki(dir.path());
    let mut s = Settings::local(&root());
    s.api_keys = vec!["client-key".into()];
    s.tls_cert = Some(dir.path().join("server.pem"));
    s.tls_key = Some(dir.path().join("server.key"));
    let running = server::start(&s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    let addr = format!("https://localhost:{}", running.grpc_addr.port());

    let with_key = maip_client::Options {
        api_key: Some("client-key".into()),
        ca_pem: Some(ca.clone()),
        ..Default::default()
    };
    let g = GrpcClient::connect_with(&addr, &with_key).await.unwrap();
    let answer = g.predict(&scene(Some(3)), None).await.unwrap();
    assert!(!answer.vehicles.is_empty());
    assert!(g.list_maps().await.is_ok());

    // No key: UNAUTHENTICATED, not retried into something else.
    let no_key = maip_client::Options {
        ca_pem: Some(ca),
        ..Default::default()
    };
    let g = GrpcClient::connect_with(&addr, &no_key).await.unwrap();
    let e = g.predict(&scene(Some(3)), None).await.unwrap_err();
    assert_eq!(e.code(), Some(Code::Unauthenticated), "{e}");
    // Without the CA the certificate is not trusted: no connection.
    let e = GrpcClient::connect_with(&addr, &maip_client::Options::default())
        .await
        .unwrap_err();
    assert!(matches!(e, maip_client::Error::Connect { .. }), "{e}");

    // The same over HTTPS: the key's prediction, no key UNAUTHENTICATED (401), no CA no
    // connection (the reason from rustls, not just "error sending request"), a CA file that
    // holds no certificate refused before any connection.
    let https = format!("https://localhost:{}", running.http_addr.port());
    let h = HttpClient::with_options(&https, &with_key).unwrap();
    let answer = h.predict(&scene(Some(3)), None).await.unwrap();
    assert!(!answer.vehicles.is_empty());
    assert!(h.ready().await.unwrap());
    let no_key = maip_client::Options {
        api_key: None,
        ..with_key.clone()
    };
    let e = HttpClient::with_options(&https, &no_key)
        .unwrap()
        .model_info()
        .await
        .unwrap_err();
    assert_eq!(e.code(), Some(Code::Unauthenticated), "{e}");
    let e = HttpClient::with_options(&https, &maip_client::Options::default())
        .unwrap()
        .model_info()
        .await
        .unwrap_err();
    assert!(
        matches!(e, maip_client::Error::Connect { .. }) && e.to_string().contains("certificate"),
        "{e}"
    );
    let bad_ca = maip_client::Options {
        ca_pem: Some("not a PEM".into()),
        ..with_key.clone()
    };
    let e = HttpClient::with_options(&https, &bad_ca).unwrap_err();
    assert!(e.to_string().contains("CA certificate"), "{e}");
    // Plain HTTP to the TLS port is no answer, not a hang.
    let e = HttpClient::new(&format!("localhost:{}", running.http_addr.port()))
        .unwrap()
        .model_info()
        .await
        .unwrap_err();
    assert!(e.code().is_none(), "{e}");
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_http_client_sends_its_key() {
    let mut s = Settings::local(&root());
    s.api_keys = vec!["client-key".into()];
    let running = server::start(&s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    let addr = running.http_addr.to_string();
    let keyed = HttpClient::with_options(
        &addr,
        &maip_client::Options {
            api_key: Some("client-key".into()),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        !keyed
            .predict(&scene(Some(3)), None)
            .await
            .unwrap()
            .vehicles
            .is_empty()
    );
    let e = HttpClient::new(&addr)
        .unwrap()
        .model_info()
        .await
        .unwrap_err();
    assert_eq!(e.code(), Some(Code::Unauthenticated), "{e}");
    running.shutdown().await;
}
