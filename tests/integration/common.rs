//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use maip::scenario::Scenario;
use maip::sim::Sumo;

pub fn scenario_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection")
}

pub fn scenario() -> Scenario {
    Scenario::load(&scenario_dir()).expect("the shipped scenario loads")
}

/// Every scenario under `scenarios/` (the shipped intersection and the generated family), by id.
pub fn family() -> Vec<Scenario> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut v: Vec<Scenario> = std::fs::read_dir(root)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("scenario.toml").exists())
        .map(|e| Scenario::load(&e.path()).expect("every scenario loads"))
        .collect();
    v.sort_by(|a, b| a.id.cmp(&b.id));
    v
}

/// A netconvert net without its header comment (its date and the options' paths).
pub fn without_header(xml: &str) -> &str {
    let end = xml.find("-->").expect("netconvert writes a header comment");
    &xml[end + 3..]
}

/// The SUMO the tests run. A missing SUMO fails the test: CI installs it with
/// scripts/install-sumo.sh, and the README's test command sets SUMO_HOME.
pub fn sumo() -> Sumo {
    match Sumo::locate(None) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

/// A copy of the shipped scenario's files (not its `examples/`) in a temporary directory,
/// with `edit` applied to its scenario.toml (shorter episodes, fewer seeds).
pub fn scenario_copy(edit: impl Fn(String) -> String) -> (tempfile::TempDir, Scenario) {
    let dir = tempfile::tempdir().unwrap();
    for entry in std::fs::read_dir(scenario_dir()).unwrap() {
        let entry = entry.unwrap();
        if entry.file_type().unwrap().is_file() {
            std::fs::copy(entry.path(), dir.path().join(entry.file_name())).unwrap();
        }
    }
    let toml = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&toml).unwrap();
    std::fs::write(&toml, edit(text)).unwrap();
    let s = Scenario::load(dir.path()).unwrap();
    (dir, s)
}

/// A `maip serve` child's JSON log lines (`--log-json`), read as they come: what it listens on
/// (it was started on port 0, so nothing else can take its ports between a probe and the bind),
/// and every line once it has exited. A line that is not JSON fails the test.
pub struct ServerLog {
    rx: tokio::sync::mpsc::UnboundedReceiver<serde_json::Value>,
    all: tokio::task::JoinHandle<Vec<serde_json::Value>>,
}

impl ServerLog {
    /// Follows the child's stderr (spawned with `Stdio::piped()`).
    pub fn follow(child: &mut tokio::process::Child) -> Self {
        use tokio::io::AsyncBufReadExt;
        let (tx, rx) = tokio::sync::mpsc::unbounded_channel();
        let mut lines =
            tokio::io::BufReader::new(child.stderr.take().expect("piped stderr")).lines();
        let all = tokio::spawn(async move {
            let mut all = Vec::new();
            while let Ok(Some(l)) = lines.next_line().await {
                let v: serde_json::Value = serde_json::from_str(&l)
                    .unwrap_or_else(|e| panic!("a log line not JSON ({e}): {l}"));
                let _ = tx.send(v.clone());
                all.push(v);
            }
            all
        });
        Self { rx, all }
    }

    /// The HTTP and gRPC addresses of the server's "listening" line (within 60 s).
    pub async fn listening(&mut self) -> (std::net::SocketAddr, std::net::SocketAddr) {
        let wait = async {
            while let Some(l) = self.rx.recv().await {
                if l["fields"]["message"] == "listening" {
                    let addr = |k: &str| l["fields"][k].as_str().unwrap().parse().unwrap();
                    return (addr("http"), addr("grpc"));
                }
            }
            panic!("the server exited before it listened");
        };
        tokio::time::timeout(std::time::Duration::from_secs(60), wait)
            .await
            .expect("the server logs its addresses within 60 s")
    }

    /// Every line, once the child has closed its stderr (exited).
    pub async fn lines(self) -> Vec<serde_json::Value> {
        self.all.await.unwrap()
    }
}

/// GET `url` and parse its JSON body as `T` (any failure fails the test).
pub async fn get_json<T: serde::de::DeserializeOwned>(url: impl reqwest::IntoUrl) -> T {
    http().get(url).send().await.unwrap().json().await.unwrap()
}

/// An HTTP client for the tests. The workspace build compiles reqwest with rustls and without
/// a crypto provider (maip-client's choice, unified across the workspace), and such a reqwest
/// panics building a client while the process has no default provider: ring is installed as
/// this test process's, once.
pub fn http() -> reqwest::Client {
    static PROVIDER: std::sync::Once = std::sync::Once::new();
    PROVIDER.call_once(|| {
        // Err only where one is installed already, which is as good. (ring is deprecated for
        // lacking post-quantum key exchange; `src/serve/tls.rs` says why it is kept.)
        #[allow(deprecated)]
        let _ = rustls::crypto::ring::default_provider().install_default();
    });
    reqwest::Client::new()
}

/// The `maip` binary this test build made, to run as a user runs it.
pub fn maip() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_maip"))
}

/// Runs `cmd` and asserts it succeeded (its stderr in the message otherwise); its stdout.
pub fn succeeds(cmd: &mut std::process::Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Runs `cmd` and asserts it failed; its stderr.
pub fn fails(cmd: &mut std::process::Command) -> String {
    let out = cmd.output().unwrap();
    assert!(!out.status.success(), "{cmd:?} succeeded");
    String::from_utf8_lossy(&out.stderr).into_owned()
}
