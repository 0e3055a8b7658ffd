//! `/viewer` in a real browser: Debian's Chromium, headless, driven through WebDriver
//! (chromedriver, with fantoccini) against a live server on every shipped map. The page is
//! picked through its own controls; what it drew is read from its `window.maip.drawn`, which
//! the drawing code fills as it strokes each future (not from the server's answer).
//!
//! scripts/test.sh installs `chromium` and `chromium-driver`; without them this test fails.

use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

use fantoccini::actions::InputSource;
use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{Value, json};

use crate::serve::{http_url, settings, start};

const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
const CHROMIUM: &str = "/usr/bin/chromium";
/// What the test plays: the shipped example at a training map with the busiest traffic (15
/// vehicles in the area on average).
const EXAMPLE: &str = "five-arm-seed-7001";
const FRAMES: u64 = 20;
/// The viewer's default K.
const K: u64 = 6;

/// chromedriver on a free port, killed with the test.
struct Driver {
    child: tokio::process::Child,
    port: u16,
    _profile: tempfile::TempDir,
}

impl Driver {
    async fn start() -> Self {
        assert!(
            Path::new(CHROMEDRIVER).exists() && Path::new(CHROMIUM).exists(),
            "{CHROMEDRIVER} and {CHROMIUM} are missing: scripts/test.sh installs Debian's \
             chromium and chromium-driver"
        );
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let child = tokio::process::Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .kill_on_drop(true)
            .spawn()
            .expect("chromedriver starts");
        let started = Instant::now();
        while tokio::net::TcpStream::connect(("127.0.0.1", port))
            .await
            .is_err()
        {
            assert!(
                started.elapsed() < Duration::from_secs(30),
                "chromedriver listening"
            );
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        Self {
            child,
            port,
            _profile: tempfile::tempdir().unwrap(),
        }
    }

    /// A headless Chromium session. The flags keep it off the network (this machine has none
    /// beyond loopback, and Chromium's background requests would be refused).
    async fn session(&self) -> Client {
        let profile = self._profile.path().display().to_string();
        let mut caps = serde_json::Map::new();
        caps.insert(
            "goog:chromeOptions".into(),
            json!({
                "binary": CHROMIUM,
                "args": [
                    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    "--disable-background-networking", "--disable-component-update",
                    "--disable-sync", "--disable-quic", "--no-first-run",
                    "--window-size=1440,900", "--force-device-scale-factor=1",
                    format!("--user-data-dir={profile}"),
                ],
            }),
        );
        ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
            .capabilities(caps)
            .connect(&format!("http://127.0.0.1:{}", self.port))
            .await
            .expect("a Chromium session")
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.start_kill();
    }
}

async fn eval(c: &Client, script: &str) -> Value {
    c.execute(script, Vec::new()).await.expect(script)
}

/// Polls `script` until it returns true (the page's state, never a fixed sleep).
async fn until(c: &Client, script: &str, within: Duration) {
    let started = Instant::now();
    loop {
        if eval(c, script).await == Value::Bool(true) {
            return;
        }
        let error = eval(c, "return document.getElementById('error').textContent").await;
        assert!(
            started.elapsed() < within,
            "waited {within:?} for `{script}`; the page's error line: {error}"
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

async fn select(c: &Client, id: &str, value: &str) {
    c.find(Locator::Id(id))
        .await
        .unwrap()
        .select_by_value(value)
        .await
        .unwrap();
}

/// Opens `file` through the page's file input, as a user picking it would.
async fn open_file(c: &Client, file: &Path) {
    c.find(Locator::Id("file"))
        .await
        .unwrap()
        .send_keys(&file.display().to_string())
        .await
        .unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_viewer_draws_every_vehicles_futures_and_shows_bad_files() {
    let mut s = settings();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // Beside the shipped maps, the OpenStreetMap example in its UTM frame (5.8e6 m north).
    s.maps = vec![root.join("scenarios"), root.join("docs/examples/osm")];
    let running = start(&s).await;
    let driver = Driver::start().await;
    let c = driver.session().await;

    c.goto(&http_url(&running, "/viewer")).await.unwrap();
    until(
        &c,
        "return document.body.dataset.ready === 'true'",
        Duration::from_secs(30),
    )
    .await;
    // Every served map is offered; picking one draws its geometry.
    let offered = eval(
        &c,
        "return [...document.getElementById('map').options].map(o => o.value)",
    )
    .await;
    let served: Vec<String> = running
        .engine
        .maps()
        .maps
        .into_iter()
        .map(|m| m.id)
        .collect();
    assert_eq!(offered, json!(served));
    select(&c, "map", "far-origin").await;
    until(
        &c,
        "return document.body.dataset.map === 'far-origin' && window.maip.state.geometry.map.id === 'far-origin'",
        Duration::from_secs(10),
    )
    .await;

    // An example, picked in its list, brings its map; play it for 20 frames.
    // A map in a UTM frame is drawn in metres from the view's centre: the canvas's matrix
    // (single precision in Chromium) gets no world coordinates, which it would resolve to half
    // a metre there. And a link with the map in its query keeps it through `/viewer`'s
    // redirect to the page.
    c.goto(&http_url(&running, "/viewer?map=osm-example"))
        .await
        .unwrap();
    until(
        &c,
        "return document.body.dataset.ready === 'true' && document.body.dataset.map === 'osm-example'",
        Duration::from_secs(30),
    )
    .await;
    let drawn = eval(
        &c,
        "const c = document.getElementById('canvas'), m = c.getContext('2d').getTransform();
         return [m.e, m.f, c.width, c.height, window.maip.state.geometry.map.originY];",
    )
    .await;
    let [e, f, w, h, origin_y] = std::array::from_fn(|i| drawn[i].as_f64().unwrap());
    assert!(origin_y > 5.8e6, "{drawn}");
    assert!(
        e.abs() <= w && f.abs() <= h,
        "the canvas translates by {e}, {f}"
    );

    select(&c, "example", EXAMPLE).await;
    until(
        &c,
        "return window.maip.state.mapId === 'five-arm' && window.maip.state.scene !== null \
         && window.maip.drawn.history.length === 1",
        Duration::from_secs(30),
    )
    .await;
    c.find(Locator::Id("play"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    until(
        &c,
        &format!("return window.maip.state.played >= {FRAMES}"),
        Duration::from_secs(120),
    )
    .await;
    c.find(Locator::Id("play"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    until(
        &c,
        "return !window.maip.state.playing && window.maip.state.inFlight === null",
        Duration::from_secs(10),
    )
    .await;

    let history = eval(&c, "return window.maip.drawn.history").await;
    let history = history.as_array().unwrap();
    assert!(
        history.len() as u64 > FRAMES,
        "{} frames drawn",
        history.len()
    );
    let mut futures_drawn = 0;
    for entry in &history[history.len() - FRAMES as usize..] {
        let frame = &entry["frame"];
        let outside: Vec<&Value> = entry["outside"].as_array().unwrap().iter().collect();
        for id in entry["vehicles"].as_array().unwrap() {
            if outside.contains(&id) {
                continue;
            }
            let n = entry["futures"][id.as_str().unwrap()].as_u64();
            assert_eq!(n, Some(K), "frame {frame}: futures drawn for vehicle {id}");
            futures_drawn += 1;
        }
    }
    assert!(futures_drawn >= FRAMES, "{futures_drawn} vehicles' futures");

    // Click the busiest vehicle on the canvas: its panel shows its prediction.
    let target = eval(
        &c,
        "const s = window.maip.state, f = s.scene.frames[s.index];
         const c = document.getElementById('canvas'), v = s.view;
         const out = new Set(s.predictions.get(s.index).response.vehiclesOutsideMap || []);
         const inside = f.vehicles.filter(x => !out.has(x.id));
         const x = inside[Math.floor(inside.length / 2)];
         return { id: x.id, dx: Math.round((x.x - v.cx) * v.scale), dy: Math.round(-(x.y - v.cy) * v.scale) };",
    )
    .await;
    let canvas = c.find(Locator::Id("canvas")).await.unwrap();
    let click = fantoccini::actions::MouseActions::new("mouse".into())
        .then(fantoccini::actions::PointerAction::MoveToElement {
            element: canvas,
            duration: None,
            x: target["dx"].as_i64().unwrap() as f64,
            y: target["dy"].as_i64().unwrap() as f64,
        })
        .then(fantoccini::actions::PointerAction::Down {
            button: fantoccini::actions::MOUSE_BUTTON_LEFT,
        })
        .then(fantoccini::actions::PointerAction::Up {
            button: fantoccini::actions::MOUSE_BUTTON_LEFT,
        });
    c.perform_actions(click).await.unwrap();
    until(
        &c,
        &format!(
            "return window.maip.state.selected === {} && document.querySelectorAll('#vehicle tbody tr').length === window.maip.state.model.horizonFrames",
            target["id"]
        ),
        Duration::from_secs(10),
    )
    .await;

    // Ids are labelled without overlapping one another, the selected vehicle's first.
    let labels = eval(&c, "return window.maip.drawn.labels").await;
    let labels = labels.as_array().unwrap();
    let vehicles = eval(&c, "return window.maip.drawn.vehicles").await;
    assert!(!labels.is_empty(), "no ids drawn");
    let rect = |l: &Value| -> [f64; 4] {
        let r = l["rect"].as_array().unwrap();
        std::array::from_fn(|i| r[i].as_f64().unwrap())
    };
    for (i, a) in labels.iter().enumerate() {
        assert!(vehicles.as_array().unwrap().contains(&a["id"]), "{a}");
        for b in &labels[i + 1..] {
            let (p, q) = (rect(a), rect(b));
            let apart = p[2] <= q[0] || q[2] <= p[0] || p[3] <= q[1] || q[3] <= p[1];
            assert!(apart, "labels overlap: {a} and {b}");
        }
    }
    assert_eq!(
        labels[0]["id"], target["id"],
        "the selected vehicle's id comes first"
    );

    let png = c.screenshot().await.unwrap();
    assert!(png.starts_with(b"\x89PNG"), "a PNG");
    let shot = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer.png");
    std::fs::write(&shot, &png).unwrap();

    // Bad files: the page says what is wrong, and goes on.
    let dir = tempfile::tempdir().unwrap();
    let not_a_scene = dir.path().join("not-a-scene.json");
    std::fs::write(&not_a_scene, r#"{"frames": 3}"#).unwrap();
    open_file(&c, &not_a_scene).await;
    until(
        &c,
        "const e = document.getElementById('error'); return !e.hidden && e.textContent.includes('not-a-scene.json')",
        Duration::from_secs(10),
    )
    .await;
    let broken = dir.path().join("broken.ndjson");
    std::fs::write(&broken, "{\"time\": 1.0, \"vehicles\": []}\n{oops\n").unwrap();
    open_file(&c, &broken).await;
    until(
        &c,
        "const e = document.getElementById('error'); return !e.hidden && e.textContent.includes('broken.ndjson, line 2')",
        Duration::from_secs(10),
    )
    .await;
    // A scene at a map the server does not serve: the server's 404, in the page.
    let elsewhere = dir.path().join("elsewhere.json");
    std::fs::write(
        &elsewhere,
        r#"{"mapId": "nowhere", "frames": [{"timestamp": 1.0, "vehicles": []}]}"#,
    )
    .unwrap();
    open_file(&c, &elsewhere).await;
    until(
        &c,
        "const e = document.getElementById('error').textContent; return e.includes('404') && e.includes('NOT_FOUND') && e.includes('nowhere')",
        Duration::from_secs(10),
    )
    .await;
    // The scene the page had is still there.
    assert_eq!(
        eval(&c, "return window.maip.state.scene.name").await,
        json!(EXAMPLE)
    );

    c.close().await.unwrap();
    running.shutdown().await;
}
