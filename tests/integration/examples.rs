//! The examples a user pastes, run against a real server: the curl script, and the Python
//! grpcio clients — one from stubs that grpcio-tools generates out of proto/ here, one that
//! knows nothing but what the server's reflection tells it (what grpcurl does; grpcio's
//! reflection client speaks v1alpha, which the server offers beside v1).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Duration;

use maip::serve::{Settings, server};
use maip_api::v1 as pb;
use serde_json::Value;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The project's Python (scripts/test.sh installs client/python/requirements.txt into it).
fn python() -> PathBuf {
    let p = root().join(".venv/bin/python");
    assert!(
        p.exists(),
        "{} is missing: run scripts/test.sh, which installs it",
        p.display()
    );
    p
}

async fn start() -> server::Running {
    let s = Settings::local(root());
    let running = server::start(&s).await.unwrap();
    assert!(running.engine.wait_ready(Duration::from_secs(60)).await);
    running
}

fn ok(o: Output, what: &str) -> String {
    assert!(
        o.status.success(),
        "{what}: {}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// The example scene's answer, from the engine itself.
async fn reference(r: &server::Running) -> pb::PredictResponse {
    let text = std::fs::read_to_string(root().join("docs/examples/scene.json")).unwrap();
    let req: pb::PredictRequest = serde_json::from_str(&text).unwrap();
    r.engine.predict(req, None).await.unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_curl_example_gets_the_seeded_prediction() {
    let running = start().await;
    let out = tokio::task::block_in_place(|| {
        Command::new("sh")
            .arg(root().join("docs/examples/predict.curl.sh"))
            .env("MAIP_HTTP", running.http_addr.to_string())
            .output()
            .unwrap()
    });
    let body: pb::PredictResponse = serde_json::from_str(&ok(out, "curl")).unwrap();
    let mut want = reference(&running).await;
    assert_eq!(body.vehicles.len(), 7);
    want.timings = body.timings;
    // The scene carries a seed: the same futures as the engine gives.
    assert_eq!(body, want);
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_python_client_from_generated_stubs_predicts() {
    let running = start().await;
    let gen_dir = tempfile::tempdir().unwrap();
    let out = Command::new(python())
        .args(["-m", "grpc_tools.protoc", "-I"])
        .arg(root().join("proto"))
        .arg(format!("--python_out={}", gen_dir.path().display()))
        .arg(format!("--grpc_python_out={}", gen_dir.path().display()))
        .arg(root().join("proto/maip/v1/predictor.proto"))
        .output()
        .unwrap();
    ok(out, "grpc_tools.protoc");
    let out = tokio::task::block_in_place(|| {
        Command::new(python())
            .arg(root().join("client/python/predict.py"))
            .args(["--addr", &running.grpc_addr.to_string(), "--scene"])
            .arg(root().join("docs/examples/scene.json"))
            .env("PYTHONPATH", gen_dir.path())
            .output()
            .unwrap()
    });
    let lines: Vec<Value> = ok(out, "predict.py")
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let want = reference(&running).await;
    assert_eq!(lines.len(), want.vehicles.len() + 1);
    for (line, v) in lines.iter().zip(&want.vehicles) {
        assert_eq!(line["vehicle"], v.vehicle_id.as_str());
        assert_eq!(line["samples"], v.samples.len());
        let mean_x = v
            .samples
            .iter()
            .map(|s| s.points.last().unwrap().x)
            .sum::<f64>()
            / v.samples.len() as f64;
        assert!(
            (line["x"].as_f64().unwrap() - mean_x).abs() < 1e-9,
            "{line}"
        );
    }
    assert_eq!(
        lines[want.vehicles.len()]["model"],
        want.model_version.as_str()
    );
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_reflection_client_lists_and_calls_without_the_proto() {
    let running = start().await;
    let addr = running.grpc_addr.to_string();
    let reflect = |args: &[&str]| {
        Command::new(python())
            .arg(root().join("client/python/reflect.py"))
            .args(["--addr", &addr])
            .args(args)
            .output()
            .unwrap()
    };
    let listed = ok(tokio::task::block_in_place(|| reflect(&[])), "reflect list");
    for s in [
        "maip.v1.Predictor",
        "grpc.health.v1.Health",
        "grpc.reflection.v1alpha.ServerReflection",
    ] {
        assert!(listed.lines().any(|l| l == s), "{s} in {listed}");
    }
    let info = ok(
        tokio::task::block_in_place(|| reflect(&["--call", "maip.v1.Predictor/GetModelInfo"])),
        "reflect call",
    );
    let info: Value = serde_json::from_str(&info).unwrap();
    assert_eq!(info["historyFrames"], 10);
    assert_eq!(info["maps"][0], "intersection");
    // A bad call through reflection gets the server's status.
    let out = tokio::task::block_in_place(|| {
        reflect(&[
            "--call",
            "maip.v1.Predictor/Predict",
            "--data",
            r#"{"mapId": "atlantis"}"#,
        ])
    });
    assert!(!out.status.success());
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(
        said.starts_with("NOT_FOUND") && said.contains("atlantis"),
        "{said}"
    );
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_python_package_calls_a_server_with_tls_and_a_key_and_retries() {
    // The package's own unit tests (its retries, without a server).
    let out = tokio::task::block_in_place(|| {
        Command::new(python())
            .args(["-m", "unittest", "discover", "-s"])
            .arg(root().join("client/python/tests"))
            .output()
            .unwrap()
    });
    assert!(
        out.status.success(),
        "the package's unit tests: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Its sdist carries the proto, so it builds away from the repository.
    let dist = tempfile::tempdir().unwrap();
    let out = tokio::task::block_in_place(|| {
        Command::new(python())
            .current_dir(root().join("client/python"))
            .args(["setup.py", "-q", "sdist", "--dist-dir"])
            .arg(dist.path())
            .output()
            .unwrap()
    });
    assert!(
        out.status.success(),
        "sdist: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(root().join("client/python/src/maip_client.egg-info"));
    let tarball = std::fs::read_dir(dist.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.to_string_lossy().ends_with(".tar.gz"))
        .expect("an sdist");
    let listing = Command::new("tar")
        .arg("-tzf")
        .arg(&tarball)
        .output()
        .unwrap();
    let names: Vec<String> = String::from_utf8_lossy(&listing.stdout)
        .lines()
        .map(str::to_owned)
        .collect();
    assert!(
        names
            .iter()
            .any(|n| n.ends_with("proto/maip/v1/predictor.proto")),
        "{names:?}"
    );
    // Installed by scripts/test.sh (`pip install client/python`), stubs generated at build.
    let dir = tempfile::tempdir().unwrap();
    let ca = crate::conventions::test_pki(dir.path());
    std::fs::write(dir.path().join("ca.pem"), &ca).unwrap();
    let mut s = crate::serve::settings();
    s.api_keys = vec!["py-key".into()];
    s.tls_cert = Some(dir.path().join("server.pem"));
    s.tls_key = Some(dir.path().join("server.key"));
    let running = crate::serve::start(&s).await;
    let out = tokio::task::block_in_place(|| {
        Command::new(python())
            .arg(root().join("client/python/tests/live.py"))
            .args(["--addr", &format!("localhost:{}", running.grpc_addr.port())])
            .args(["--api-key", "py-key", "--ca-cert"])
            .arg(dir.path().join("ca.pem"))
            .arg("--scene")
            .arg(root().join("docs/examples/scene.json"))
            .output()
            .unwrap()
    });
    let got: Value = serde_json::from_str(&ok(out, "live.py")).unwrap();
    let want = reference(&running).await;
    assert_eq!(got["without_key"], "UNAUTHENTICATED");
    assert_eq!(got["ready"], true);
    // Past grpc's default 4 MiB receive limit, received whole.
    assert_eq!(got["big_answer_vehicles"], 70);
    assert!(
        got["big_answer_bytes"].as_u64().unwrap() > 4 * 1024 * 1024,
        "{}",
        got["big_answer_bytes"]
    );
    assert_eq!(got["horizon_frames"], 15);
    assert_eq!(got["maps"], serde_json::json!(["intersection"]));
    let ids: Vec<&str> = want
        .vehicles
        .iter()
        .map(|v| v.vehicle_id.as_str())
        .collect();
    assert_eq!(got["vehicles"], serde_json::json!(ids));
    assert!(got["samples"].as_array().unwrap().iter().all(|k| k == 5));
    assert_eq!(got["points"], 15);
    // The packed layout read by `futures`: K × T_p arrays of the points' numbers.
    assert_eq!(got["packed_shape"], serde_json::json!([5, 15]));
    let worst = got["packed_max_difference"].as_f64().unwrap();
    assert!(worst <= 1e-4, "{worst}");
    assert_eq!(got["bare_shapes"], serde_json::json!([[0, 15], 0]));
    // Ten frames in: an answer for each, the broken third refused alone.
    let stream = got["stream"].as_array().unwrap();
    assert_eq!(stream.len(), 10, "{stream:?}");
    assert_eq!(stream[2], serde_json::json!([2, "INVALID_ARGUMENT"]));
    assert!(stream[9][1].as_u64().unwrap() > 0, "{stream:?}");
    assert_eq!(got["unknown_map"], "NOT_FOUND");
    assert_eq!(got["plaintext_to_tls"], "UNAVAILABLE");
    running.shutdown().await;
}
