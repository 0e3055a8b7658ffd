//! Maps at run time, end to end: registered over both transports behind the admin token, kept
//! in the store across restarts, replaced while predictions run, refused with reasons, the
//! static cache bounded, and vehicles off the map left out.

use std::io::Write;
use std::path::Path;
use std::time::{Duration, Instant};

use maip::serve::{Settings, server};
use maip_api::v1 as pb;
use pb::map_admin_client::MapAdminClient;
use tonic::Code;

use crate::common;
use crate::serve::{grpc, http_url, scene, settings, start};

const TOKEN: &str = "s3cret-admin-token";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The registration of shipped scenario `name` under `id`: its net, junction, area and group
/// names, as `maip-client map register --scenario` sends them.
fn registration(name: &str, id: &str) -> pb::RegisterMapRequest {
    maip::scenario::Scenario::load(&root().join("scenarios").join(name))
        .unwrap()
        .registration(Some(id))
        .unwrap()
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    gz.write_all(bytes).unwrap();
    gz.finish().unwrap()
}

/// Local settings with administration on and a store in `store`.
fn admin_settings(store: &Path) -> Settings {
    let mut s = settings();
    s.admin_token = Some(TOKEN.into());
    s.map_store = store.to_owned();
    s
}

async fn admin(r: &server::Running) -> MapAdminClient<tonic::transport::Channel> {
    let channel = tonic::transport::Endpoint::from_shared(format!("http://{}", r.grpc_addr))
        .unwrap()
        .connect()
        .await
        .unwrap();
    MapAdminClient::new(channel)
}

/// `msg` with `authorization: Bearer <token>` (an admin token or an API key).
pub(crate) fn authorised<T>(msg: T, token: &str) -> tonic::Request<T> {
    let mut req = tonic::Request::new(msg);
    req.metadata_mut()
        .insert("authorization", format!("Bearer {token}").parse().unwrap());
    req
}

fn put(r: &server::Running, id: &str) -> reqwest::RequestBuilder {
    common::http()
        .put(http_url(r, &format!("/v1/maps/{id}")))
        .bearer_auth(TOKEN)
}

/// The shipped scene on map `id`, seeded.
fn scene_on(id: &str, seed: u64) -> pb::PredictRequest {
    let mut req = scene(crate::serve::busiest(), Some(seed));
    req.map_id = id.into();
    req
}

/// The prediction without what differs by map id and run.
fn futures(mut r: pb::PredictResponse) -> Vec<pb::VehiclePrediction> {
    r.timings = None;
    r.vehicles
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_registered_map_predicts_as_shipped_survives_a_restart_and_is_deleted() {
    let store = tempfile::tempdir().unwrap();
    let s = admin_settings(store.path());
    let running = start(&s).await;

    // Over HTTP, as JSON with the net gzipped (base64 in the mapping).
    let mut r = registration("intersection", "district-7");
    r.net = gzip(&r.net);
    let res = put(&running, "district-7").json(&r).send().await.unwrap();
    assert_eq!(res.status(), 201);
    assert_eq!(res.headers()["location"], "/v1/maps/district-7");
    let created: pb::RegisterMapResponse = res.json().await.unwrap();
    let info = created.map.unwrap();
    assert!(!created.replaced);
    assert_eq!(info.source(), pb::MapSource::Registered);
    assert_eq!(info.signal_groups, ["ew", "ns"]);
    assert!(
        !info.trained,
        "the model was trained on \"intersection\", not this id"
    );
    let at = info.registered_at.as_deref().unwrap_or_default();
    assert!(at.ends_with('Z'), "registeredAt {at:?}");
    // A shipped map has no registration time: the JSON mapping leaves the field out.
    let listed: serde_json::Value = common::http()
        .get(http_url(&running, "/v1/maps/intersection"))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(listed["source"], "MAP_SOURCE_SHIPPED", "{listed}");
    assert!(listed.get("registeredAt").is_none(), "{listed}");
    let shipped = running.engine.map("intersection").unwrap();
    // The same net rasterises to the same X1: the same version, the same static features.
    assert_eq!(info.version, shipped.version);

    let on_shipped = running
        .engine
        .predict(scene_on("intersection", 5), None)
        .await
        .unwrap();
    let on_registered = running
        .engine
        .predict(scene_on("district-7", 5), None)
        .await
        .unwrap();
    assert_eq!(on_registered.map_version, info.version);
    assert_eq!(futures(on_registered.clone()), futures(on_shipped));

    // Over HTTP, the net itself gzipped, the rest in the query (groups named by their links).
    let t = registration("t-junction", "tee");
    let res = common::http()
        .put(http_url(
            &running,
            &format!("/v1/maps/tee?junction={}&areaHalfSizeM=50", t.junction),
        ))
        .bearer_auth(TOKEN)
        .header("content-type", "application/gzip")
        .body(gzip(&t.net))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 201);
    let tee = res
        .json::<pb::RegisterMapResponse>()
        .await
        .unwrap()
        .map
        .unwrap();
    assert_ne!(tee.version, info.version);
    // Over gRPC: a third.
    let mut client = admin(&running).await;
    let g = client
        .register_map(authorised(registration("y-junction", "why"), TOKEN))
        .await
        .unwrap()
        .into_inner();
    assert!(!g.replaced);
    let listed = running.engine.maps();
    let ids: Vec<&str> = listed.maps.iter().map(|m| m.id.as_str()).collect();
    assert_eq!(ids, ["district-7", "intersection", "tee", "why"]);
    assert!(running.engine.model_info().maps.contains(&"tee".to_owned()));
    let on_file: Vec<_> = std::fs::read_dir(store.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(on_file.len(), 3, "{on_file:?}");
    running.shutdown().await;

    // A damaged entry (a crash cannot leave one, a disk can) and a stale temporary beside them.
    std::fs::write(store.path().join("broken.map"), b"\x0a\xff\xff").unwrap();
    std::fs::write(store.path().join(".tee.map.1-0.tmp"), b"half").unwrap();

    // A restart serves them again, with the same answers and registration times, and skips the
    // damaged entry.
    let running = start(&s).await;
    assert!(running.engine.map("broken").is_err());
    assert!(!store.path().join(".tee.map.1-0.tmp").exists());
    assert_eq!(running.engine.maps().maps.len(), 4);
    let again = running
        .engine
        .predict(scene_on("district-7", 5), None)
        .await
        .unwrap();
    assert_eq!(futures(again), futures(on_registered));
    let info_again = running.engine.map("district-7").unwrap().info();
    assert_eq!(info_again.registered_at, info.registered_at);
    assert_eq!(info_again.version, info.version);

    // Deleted: 404 over HTTP, NOT_FOUND over gRPC, and gone from the store.
    let res = common::http()
        .delete(http_url(&running, "/v1/maps/district-7"))
        .bearer_auth(TOKEN)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 200);
    let deleted: pb::DeleteMapResponse = res.json().await.unwrap();
    assert_eq!(deleted.map.unwrap().version, info.version);
    let res = common::http()
        .post(http_url(&running, "/v1/predict"))
        .json(&scene_on("district-7", 5))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 404);
    let mut predictor = grpc(&running).await;
    let e = predictor
        .predict(scene_on("district-7", 5))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::NotFound);
    let mut client = admin(&running).await;
    let e = client
        .delete_map(authorised(
            pb::DeleteMapRequest {
                map_id: "district-7".into(),
            },
            TOKEN,
        ))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::NotFound);
    running.shutdown().await;

    let running = start(&s).await;
    assert!(running.engine.map("district-7").is_err());
    assert!(running.engine.map("tee").is_ok());
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn administration_needs_the_token_and_leaves_shipped_maps_alone() {
    // Off: no token configured.
    let running = start(&settings()).await;
    let res = put(&running, "x")
        .json(&registration("t-junction", "x"))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 403);
    let body: pb::ErrorBody = res.json().await.unwrap();
    assert_eq!(body.code, "PERMISSION_DENIED");
    assert!(body.message.contains("--admin-token"), "{}", body.message);
    let e = admin(&running)
        .await
        .register_map(authorised(registration("t-junction", "x"), TOKEN))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::PermissionDenied);
    running.shutdown().await;

    let store = tempfile::tempdir().unwrap();
    let running = start(&admin_settings(store.path())).await;
    let url = http_url(&running, "/v1/maps/x");
    let http = common::http();
    // No token: 401 with a challenge; another: 403. Checked before the body is read.
    let res = http
        .put(&url)
        .json(&registration("t-junction", "x"))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 401);
    assert!(
        res.headers()["www-authenticate"]
            .to_str()
            .unwrap()
            .starts_with("Bearer")
    );
    let res = http.delete(&url).bearer_auth("wrong").send().await.unwrap();
    assert_eq!(res.status(), 403);
    let mut client = admin(&running).await;
    let e = client
        .register_map(tonic::Request::new(registration("t-junction", "x")))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated);
    let e = client
        .register_map(authorised(registration("t-junction", "x"), "wrong"))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::PermissionDenied);
    // Shipped maps are read-only: 409 / FAILED_PRECONDITION, and still served.
    let res = put(&running, "intersection")
        .json(&registration("t-junction", "intersection"))
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 409);
    let e = client
        .delete_map(authorised(
            pb::DeleteMapRequest {
                map_id: "intersection".into(),
            },
            TOKEN,
        ))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::FailedPrecondition);
    assert_eq!(
        running.engine.map("intersection").unwrap().source,
        maip::serve::maps::Source::Shipped
    );
    // A replacement answers 200 and says so.
    let first = put(&running, "x")
        .json(&registration("t-junction", "x"))
        .send()
        .await
        .unwrap();
    assert_eq!(first.status(), 201);
    let second = put(&running, "x")
        .json(&registration("y-junction", "x"))
        .send()
        .await
        .unwrap();
    assert_eq!(second.status(), 200);
    let second: pb::RegisterMapResponse = second.json().await.unwrap();
    assert!(second.replaced);
    let got: pb::MapInfo = common::get_json(&url).await;
    assert_eq!(got.version, second.map.unwrap().version);
    running.shutdown().await;
}

/// Nets and registrations a server must refuse, each with the field its message names.
fn bad_registrations() -> Vec<(String, pb::RegisterMapRequest, &'static str)> {
    let good = registration("intersection", "bad");
    let net = String::from_utf8(good.net.clone()).unwrap();
    let with = |what: &str, f: &dyn Fn(&mut pb::RegisterMapRequest)| {
        let mut r = good.clone();
        f(&mut r);
        (what.to_owned(), r)
    };
    let mut cases: Vec<(String, pb::RegisterMapRequest, &str)> = Vec::new();
    let mut push =
        |(what, r): (String, pb::RegisterMapRequest), field| cases.push((what, r, field));
    // Truncated anywhere: 40 cuts through the file.
    for i in 0..40 {
        let cut = net.len() * i / 40;
        let bytes = net.as_bytes()[..cut].to_vec();
        push(
            with(&format!("cut at {cut}"), &|r| r.net = bytes.clone()),
            "net",
        );
    }
    for i in 0..4 {
        let bytes = gzip(net.as_bytes());
        let cut = bytes.len() * (i + 1) / 5;
        push(
            with(&format!("gzip cut at {cut}"), &|r| {
                r.net = bytes[..cut].to_vec()
            }),
            "net",
        );
    }
    let laughs = {
        let mut s = String::from("<?xml version=\"1.0\"?><!DOCTYPE net [<!ENTITY l0 \"ha\">");
        for i in 1..10 {
            let prev = format!("&l{};", i - 1).repeat(10);
            s.push_str(&format!("<!ENTITY l{i} \"{prev}\">"));
        }
        s + "]><net>&l9;</net>"
    };
    let deep = format!(
        "<net>{}{}</net>",
        "<e>".repeat(100_000),
        "</e>".repeat(100_000)
    );
    let wide = format!("<net>{}</net>", "<edge/>".repeat(600_000));
    let garbage: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
        .collect();
    let huge = format!("<net>{}</net>", " ".repeat(17 << 20));
    let bomb = gzip(&vec![b' '; 64 << 20]);
    let junction_at = |x: &str| {
        let from = "<junction id=\"C\" type=\"traffic_light\" x=\"0.00\"";
        assert!(
            net.contains(from),
            "the shipped net's junction line changed"
        );
        net.replace(
            from,
            &format!("<junction id=\"C\" type=\"traffic_light\" x=\"{x}\""),
        )
    };
    let (nan, far) = (junction_at("NaN"), junction_at("9e99"));
    for (what, bytes) in [
        ("empty", Vec::new()),
        ("billion laughs", laughs.into_bytes()),
        ("deep nesting", deep.into_bytes()),
        ("600 000 elements", wide.into_bytes()),
        ("binary garbage", garbage.clone()),
        ("gzip of garbage", gzip(&garbage)),
        (
            "gzip magic then garbage",
            [&[0x1f, 0x8b][..], &garbage].concat(),
        ),
        ("over 16 MiB", huge.into_bytes()),
        ("gzip bomb", bomb),
        (
            "an HTML page",
            b"<!doctype html><html><body>hi</body></html>".to_vec(),
        ),
        (
            "another root",
            b"<routes><vehicle id=\"a\"/></routes>".to_vec(),
        ),
        ("two roots", b"<net></net><net></net>".to_vec()),
        ("no elements", b"just text".to_vec()),
        (
            "UTF-16",
            net.encode_utf16().flat_map(u16::to_le_bytes).collect(),
        ),
        ("latin-1 bytes", b"<net>\xe9\xe8</net>".to_vec()),
        ("a NaN coordinate", nan.into_bytes()),
        ("a junction at 9e99 m", far.into_bytes()),
        (
            "a processing instruction only",
            b"<?xml version=\"1.0\"?>".to_vec(),
        ),
        ("unclosed attribute", b"<net><edge id=\"a/></net>".to_vec()),
    ] {
        push(with(what, &|r| r.net = bytes.clone()), "net");
    }
    push(
        with("no such junction", &|r| r.junction = "nowhere".into()),
        "junction",
    );
    push(
        with("a net with no junction", &|r| {
            r.net = b"<net></net>".to_vec()
        }),
        "junction",
    );
    push(with("no junction", &|r| r.junction.clear()), "junction");
    push(
        with("a long junction id", &|r| r.junction = "j".repeat(10_000)),
        "junction",
    );
    push(
        with("area of 30 m", &|r| r.area_half_size_m = 30.0),
        "areaHalfSizeM",
    );
    push(
        with("area NaN", &|r| r.area_half_size_m = f64::NAN),
        "areaHalfSizeM",
    );
    push(
        with("area negative", &|r| r.area_half_size_m = -50.0),
        "areaHalfSizeM",
    );
    push(
        with("area infinite", &|r| r.area_half_size_m = f64::INFINITY),
        "areaHalfSizeM",
    );
    push(
        with("a group of unknown edges", &|r| {
            r.signal_groups = vec![pb::SignalGroupName {
                id: "ns".into(),
                links: vec!["nowhere".into()],
            }]
        }),
        "signalGroups",
    );
    push(
        with("a group without links", &|r| {
            r.signal_groups = vec![pb::SignalGroupName {
                id: "ns".into(),
                links: vec![],
            }]
        }),
        "signalGroups[0].links",
    );
    push(
        with("a group with a bad name", &|r| {
            r.signal_groups = vec![pb::SignalGroupName {
                id: "n s".into(),
                links: vec!["E2J".into()],
            }]
        }),
        "signalGroups[0].id",
    );
    push(
        with("a junction without lanes nearby", &|r| {
            // A net of one junction, far from any road.
            r.net = br#"<net><junction id="lonely" type="priority" x="0" y="0" incLanes="" intLanes="" shape=""/></net>"#.to_vec();
            r.junction = "lonely".into();
            r.signal_groups.clear();
        }),
        "net",
    );
    for id in [
        "",
        ".hidden",
        "a/b",
        "a b",
        "é",
        &"x".repeat(65),
        "..",
        "a\u{0}b",
    ] {
        push(
            with(&format!("map id {id:?}"), &|r| r.map_id = id.into()),
            "mapId",
        );
    }
    cases
}

fn rss_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(0.0, |kb| kb / 1024.0)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_nets_are_refused_with_reasons_while_predictions_go_on() {
    let store = tempfile::tempdir().unwrap();
    let running = start(&admin_settings(store.path())).await;
    let cases = bad_registrations();
    assert!(cases.len() >= 50, "{} cases", cases.len());

    // Predictions at full speed meanwhile, every one of which must succeed.
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let predicting = {
        let engine = running.engine.clone();
        let stop = stop.clone();
        tokio::spawn(async move {
            let mut n = 0;
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                engine
                    .predict(scene_on("intersection", n), None)
                    .await
                    .unwrap();
                n += 1;
            }
            n
        })
    };
    let before = rss_mb();
    let mut peak = before;
    let mut client = admin(&running).await;
    for (i, (what, req, field)) in cases.iter().enumerate() {
        // Alternate the transports; the HTTP body is the JSON mapping.
        // Over HTTP the path's id replaces an empty one in the body: the id cases go over gRPC.
        let (code, message) = if i % 2 == 0 && *field != "mapId" {
            let res = put(&running, "bad").json(req).send().await.unwrap();
            let status = res.status();
            let body: pb::ErrorBody = res.json().await.unwrap();
            assert!(status.is_client_error(), "{what}: HTTP {status}");
            (body.code, body.message)
        } else {
            let e = client
                .register_map(authorised(req.clone(), TOKEN))
                .await
                .expect_err(what);
            (format!("{:?}", e.code()), e.message().to_owned())
        };
        assert!(
            matches!(
                code.as_str(),
                "INVALID_ARGUMENT" | "InvalidArgument" | "RESOURCE_EXHAUSTED" | "OutOfRange"
            ),
            "{what}: {code} {message}"
        );
        assert!(message.len() <= 1024, "{what}: {} bytes", message.len());
        // Over the size limit the transport refuses before the registration is read.
        if code.contains("INVALID") || code.contains("Invalid") {
            assert!(
                message.starts_with(field),
                "{what}: expected {field}, got {message}"
            );
        }
        peak = peak.max(rss_mb());
        // A good request after each bad one, on the transport the bad one took.
        let good = scene_on("intersection", i as u64);
        if i % 2 == 0 && *field != "mapId" {
            let res = common::http()
                .post(http_url(&running, "/v1/predict"))
                .json(&good)
                .send()
                .await
                .unwrap();
            assert_eq!(res.status(), 200, "after {what}");
        } else {
            grpc(&running).await.predict(good).await.expect(what);
        }
    }
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    let predicted = predicting.await.unwrap();
    assert!(predicted > 0);
    assert_eq!(
        running.engine.maps().maps.len(),
        1,
        "nothing half-registered"
    );
    assert_eq!(std::fs::read_dir(store.path()).unwrap().count(), 0);
    let after = rss_mb();
    // The process (tests included) stays bounded: nothing of the refused nets is kept.
    assert!(
        peak - before < 600.0,
        "peak {peak:.0} MB from {before:.0} MB"
    );
    tracing::info!(
        before,
        peak,
        after,
        predicted,
        cases = cases.len(),
        "bad registrations"
    );
    running.shutdown().await;
}

/// A scene of one vehicle standing at (x, y) on map `id`, T_h frames.
fn standing(id: &str, x: f64, y: f64) -> pb::PredictRequest {
    pb::PredictRequest {
        map_id: id.into(),
        frames: (0..10)
            .map(|i| pb::Frame {
                timestamp: 0.2 * i as f64,
                vehicles: vec![pb::Vehicle {
                    id: "v".into(),
                    x,
                    y,
                    yaw: 0.0,
                    speed: 0.0,
                    acceleration: 0.0,
                    length: None,
                    width: None,
                }],
                ..Default::default()
            })
            .collect(),
        options: Some(pb::PredictOptions {
            samples: 2,
            seed: Some(1),
            ..Default::default()
        }),
    }
}

fn centre(m: &pb::MapInfo) -> (f64, f64) {
    let half = 0.5 * m.resolution_m * m.cells as f64;
    (m.origin_x + half, m.origin_y + half)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_static_cache_holds_its_bound_and_rebuilds_what_it_evicted() {
    let store = tempfile::tempdir().unwrap();
    let mut s = admin_settings(store.path());
    s.max_cached_maps = 2;
    let running = start(&s).await;
    let mut client = admin(&running).await;
    let mut infos = Vec::new();
    for name in ["t-junction", "y-junction", "five-arm", "compact"] {
        let r = client
            .register_map(authorised(
                registration(name, &format!("cache-{name}")),
                TOKEN,
            ))
            .await
            .unwrap()
            .into_inner();
        infos.push(r.map.unwrap());
    }
    let metric = |text: &str, name: &str| -> f64 {
        text.lines()
            .filter(|l| l.starts_with(name))
            .filter_map(|l| l.rsplit(' ').next()?.parse::<f64>().ok())
            .sum()
    };
    let scrape = || crate::serve::metrics_text(&running);
    let before = scrape().await;
    // Round-robin over four maps with room for two: every request is a miss and evicts one.
    for round in 0..3 {
        for m in &infos {
            let (x, y) = centre(m);
            let p = running
                .engine
                .predict(standing(&m.id, x, y), None)
                .await
                .unwrap();
            assert_eq!(p.vehicles.len(), 1, "round {round}, {}", m.id);
            assert_eq!(p.map_version, m.version);
        }
    }
    let after = scrape().await;
    let delta = |name| metric(&after, name) - metric(&before, name);
    // Cached at start: intersection; then 4 misses a round, and all but the first two
    // evict. (The counters are the process's: other tests' servers evict nothing.)
    let evicted = delta("maip_static_cache_evictions_total");
    assert!(evicted >= 11.0, "{evicted} evictions");
    assert!(delta("maip_static_cache_misses_total") >= 12.0);
    assert!(metric(&after, "maip_static_cache_bytes ") > 0.0);
    assert!(after.contains("maip_static_build_duration_seconds"));
    // The same map twice: a hit.
    let (x, y) = centre(&infos[3]);
    running
        .engine
        .predict(standing("cache-compact", x, y), None)
        .await
        .unwrap();
    let again = scrape().await;
    let hits = "maip_static_cache_hits_total{map=\"cache-compact\"}";
    assert_eq!(metric(&again, hits) - metric(&after, hits), 1.0);
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn vehicles_off_the_map_are_named_not_predicted_on_both_transports() {
    let running = start(&settings()).await;
    let info = running.engine.map("intersection").unwrap().info();
    let mut req = scene(crate::serve::busiest(), Some(3));
    let inside = req.frames[9].vehicles.len();
    // A vehicle 300 m east of the raster square, in every frame.
    for (i, f) in req.frames.iter_mut().enumerate() {
        f.vehicles.push(pb::Vehicle {
            id: "far".into(),
            x: info.origin_x + 400.0 + 2.0 * i as f64,
            y: info.origin_y + 50.0,
            yaw: 0.0,
            speed: 10.0,
            acceleration: 0.0,
            length: None,
            width: None,
        });
    }
    let http: pb::PredictResponse = common::http()
        .post(http_url(&running, "/v1/predict"))
        .json(&req)
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let g = grpc(&running)
        .await
        .predict(req.clone())
        .await
        .unwrap()
        .into_inner();
    for p in [&http, &g] {
        assert_eq!(p.vehicles_outside_map, ["far"]);
        assert_eq!(p.vehicles.len(), inside);
        assert!(p.vehicles.iter().all(|v| v.vehicle_id != "far"));
    }
    // Asked for by id: refused, naming it.
    req.options.as_mut().unwrap().vehicle_ids = vec!["far".into()];
    let res = common::http()
        .post(http_url(&running, "/v1/predict"))
        .json(&req)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), 422);
    let body: pb::ErrorBody = res.json().await.unwrap();
    assert!(
        body.message.contains("outside the map's raster square"),
        "{}",
        body.message
    );
    let e = grpc(&running).await.predict(req.clone()).await.unwrap_err();
    assert_eq!(e.code(), Code::InvalidArgument);
    // Only vehicles off the map: an answer without predictions.
    let far = standing("intersection", info.origin_x - 200.0, info.origin_y);
    let p = running.engine.predict(far, None).await.unwrap();
    assert!(p.vehicles.is_empty());
    assert_eq!(p.vehicles_outside_map, ["v"]);
    running.shutdown().await;
}

/// 8 clients predicting while one map is replaced in a loop, alternating two nets: no failed
/// prediction, and every answer names a version that was registered. `MAIP_REPLACE_S` sets
/// the duration (CI: 5 s; the issue's figure: 60).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn replacing_a_map_under_load_fails_no_prediction() {
    let seconds: f64 = std::env::var("MAIP_REPLACE_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5.0);
    let store = tempfile::tempdir().unwrap();
    let running = start(&admin_settings(store.path())).await;
    let mut client = admin(&running).await;
    let nets = [
        registration("intersection", "live"),
        registration("offset", "live"),
    ];
    let first = client
        .register_map(authorised(nets[0].clone(), TOKEN))
        .await
        .unwrap()
        .into_inner()
        .map
        .unwrap();
    let versions = std::sync::Arc::new(std::sync::Mutex::new(std::collections::BTreeSet::from([
        first.version.clone(),
    ])));
    let until = Instant::now() + Duration::from_secs_f64(seconds);
    let mut clients = Vec::new();
    for c in 0..8u64 {
        let engine = running.engine.clone();
        clients.push(tokio::spawn(async move {
            let mut answers = Vec::new();
            let mut n = 0;
            while Instant::now() < until {
                let mut req = scene_on("live", c * 1_000_000 + n);
                // The two nets name their groups differently: no signals.
                req.frames.iter_mut().for_each(|f| f.signals.clear());
                let p = engine
                    .predict(req, None)
                    .await
                    .unwrap_or_else(|e| panic!("client {c}: {e}"));
                answers.push(p.map_version);
                n += 1;
            }
            answers
        }));
    }
    let mut replacements = 0;
    while Instant::now() < until {
        let r = client
            .register_map(authorised(nets[(replacements + 1) % 2].clone(), TOKEN))
            .await
            .unwrap()
            .into_inner();
        assert!(r.replaced);
        versions.lock().unwrap().insert(r.map.unwrap().version);
        replacements += 1;
    }
    let versions = versions.lock().unwrap().clone();
    assert_eq!(versions.len(), 2, "two nets, two versions");
    let mut total = 0;
    for c in clients {
        for v in c.await.unwrap() {
            assert!(versions.contains(&v), "{v} was never registered");
            total += 1;
        }
    }
    assert!(
        replacements >= 2 && total >= 8,
        "{replacements} replacements, {total} predictions"
    );
    tracing::info!(
        replacements,
        predictions = total,
        seconds,
        "replaced under load"
    );
    running.shutdown().await;
}

/// Waits up to 5 s for `check` to hold.
async fn eventually(what: &str, check: impl Fn() -> bool) {
    let until = Instant::now() + Duration::from_secs(5);
    while !check() {
        assert!(Instant::now() < until, "{what}: not within 5 s");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn replicas_sharing_a_store_pick_up_each_others_changes() {
    let store = tempfile::tempdir().unwrap();
    let mut s = admin_settings(store.path());
    s.map_store_rescan_s = 0.2;
    let (a, b) = (start(&s).await, start(&s).await);
    let mut client = admin(&a).await;
    let version = |r: &server::Running| r.engine.map("shared").ok().map(|m| m.version.clone());
    let first = client
        .register_map(authorised(registration("t-junction", "shared"), TOKEN))
        .await
        .unwrap()
        .into_inner()
        .map
        .unwrap();
    eventually("registered", || version(&b) == Some(first.version.clone())).await;
    let (x, y) = centre(&first);
    let p = b
        .engine
        .predict(standing("shared", x, y), None)
        .await
        .unwrap();
    assert_eq!(p.map_version, first.version);
    let second = client
        .register_map(authorised(registration("y-junction", "shared"), TOKEN))
        .await
        .unwrap()
        .into_inner()
        .map
        .unwrap();
    eventually("replaced", || version(&b) == Some(second.version.clone())).await;
    assert_eq!(
        b.engine.map("shared").unwrap().info().registered_at,
        second.registered_at
    );
    client
        .delete_map(authorised(
            pb::DeleteMapRequest {
                map_id: "shared".into(),
            },
            TOKEN,
        ))
        .await
        .unwrap();
    eventually("deleted", || version(&b).is_none()).await;
    // The writer's own changes are not applied twice, and shipped maps are left alone.
    assert!(a.engine.map("intersection").is_ok() && b.engine.map("intersection").is_ok());
    a.shutdown().await;
    b.shutdown().await;
}
