//! deploy/ checked as far as a machine without Docker or Kubernetes can: the image's exact
//! entrypoint, environment and health check run as a plain process against the repository's
//! model and map, and the Compose and Kubernetes files are parsed and their ports, probes and
//! timings checked against the server's real ones.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use serde_json::Value;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// What the tests read from the Dockerfile's runtime stage.
#[derive(Debug, Default)]
struct Image {
    env: BTreeMap<String, String>,
    expose: Vec<u16>,
    entrypoint: Vec<String>,
    healthcheck: Vec<String>,
    workdir: String,
    user: String,
    /// `COPY <src> <dst>` from the build context (not `--from`).
    copies: Vec<(String, String)>,
}

/// The Dockerfile's logical lines (continuations joined), comments dropped.
fn instructions(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with('#') || (t.is_empty() && cur.is_empty()) {
            continue;
        }
        match t.strip_suffix('\\') {
            Some(head) => {
                cur.push_str(head);
                cur.push(' ');
            }
            None => {
                cur.push_str(t);
                out.push(std::mem::take(&mut cur));
            }
        }
    }
    out
}

fn image() -> Image {
    let text = std::fs::read_to_string(root().join("deploy/Dockerfile")).unwrap();
    let lines = instructions(&text);
    // The last stage is the runtime image.
    let last = lines.iter().rposition(|l| l.starts_with("FROM ")).unwrap();
    let mut img = Image::default();
    let json = |s: &str| -> Vec<String> { serde_json::from_str(s.trim()).unwrap() };
    for l in &lines[last..] {
        let (op, rest) = l.split_once(' ').unwrap_or((l, ""));
        match op {
            "ENV" => {
                for kv in rest.split_whitespace() {
                    let (k, v) = kv.split_once('=').expect("ENV key=value");
                    img.env.insert(k.into(), v.into());
                }
            }
            "EXPOSE" => {
                img.expose = rest
                    .split_whitespace()
                    .map(|p| p.parse().unwrap())
                    .collect()
            }
            "ENTRYPOINT" => img.entrypoint = json(rest),
            "HEALTHCHECK" => img.healthcheck = json(rest.split_once("CMD").unwrap().1),
            "WORKDIR" => img.workdir = rest.trim().into(),
            "USER" => img.user = rest.trim().into(),
            "COPY" if !rest.starts_with("--from") => {
                let parts: Vec<&str> = rest.split_whitespace().collect();
                img.copies.push((parts[0].into(), parts[1].into()));
            }
            _ => {}
        }
    }
    img
}

/// A path inside the image, as the repository holds it (through the image's COPY lines).
fn in_repo(img: &Image, path: &str) -> PathBuf {
    let rel = path
        .strip_prefix(&format!("{}/", img.workdir))
        .unwrap_or(path);
    let (src, _) = img
        .copies
        .iter()
        .find(|(_, dst)| rel.starts_with(dst.as_str()))
        .unwrap_or_else(|| panic!("{path} is not copied into the image"));
    root().join(src).join(
        rel.strip_prefix(src.as_str())
            .unwrap()
            .trim_start_matches('/'),
    )
}

fn yaml_docs(path: &str) -> Vec<Value> {
    let text = std::fs::read_to_string(root().join(path)).unwrap();
    text.split("\n---")
        .map(|d| serde_yaml_ng::from_str::<Value>(d).unwrap_or_else(|e| panic!("{path}: {e}")))
        .collect()
}

#[test]
fn every_stage_of_the_image_starts_from_a_base_pinned_by_digest() {
    let text = std::fs::read_to_string(root().join("deploy/Dockerfile")).unwrap();
    let lines = instructions(&text);
    // The build arguments' defaults, for `FROM ${ARG}`.
    let args: BTreeMap<&str, &str> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("ARG ")?.split_once('='))
        .collect();
    let bases: Vec<&str> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("FROM ")?.split_whitespace().next())
        .map(
            |b| match b.strip_prefix("${").and_then(|b| b.strip_suffix('}')) {
                Some(arg) => args[arg],
                None => b,
            },
        )
        .collect();
    assert_eq!(bases.len(), 2, "{bases:?}");
    for base in &bases {
        let (tag, digest) = base
            .split_once("@sha256:")
            .unwrap_or_else(|| panic!("{base} is not pinned by digest"));
        assert!(
            tag.contains(':'),
            "{base}: a tag beside the digest says what it is"
        );
        assert!(
            digest.len() == 64 && digest.bytes().all(|b| b.is_ascii_hexdigit()),
            "{base}"
        );
    }
    // The build stage's Rust is at least the workspace's rust-version.
    let version = |v: &str| -> Vec<u32> { v.split('.').map(|n| n.parse().unwrap()).collect() };
    let rust = bases[0]
        .strip_prefix("rust:")
        .and_then(|t| t.split('-').next())
        .unwrap();
    let manifest: toml::Value =
        toml::from_str(&std::fs::read_to_string(root().join("Cargo.toml")).unwrap()).unwrap();
    let needed = manifest["workspace"]["package"]["rust-version"]
        .as_str()
        .unwrap();
    assert!(version(rust) >= version(needed), "{rust} < {needed}");
}

/// A stage's `RUN` commands as the shell gets them (BuildKit's `--mount=` flags dropped).
fn runs(lines: &[String]) -> Vec<String> {
    lines
        .iter()
        .filter_map(|l| l.strip_prefix("RUN "))
        .map(|cmd| {
            cmd.split_whitespace()
                .skip_while(|w| w.starts_with("--mount="))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

/// The build arg FEATURES through both stages' `RUN` commands, run by `sh` (the shell Docker
/// runs them with) with every command they call but `tr` replaced by one that writes its
/// arguments to a log: what cargo is asked to build and whether the runtime installs Vulkan.
#[test]
fn the_features_build_arg_takes_a_list() {
    let text = std::fs::read_to_string(root().join("deploy/Dockerfile")).unwrap();
    let lines = instructions(&text);
    let runtime = lines.iter().rposition(|l| l.starts_with("FROM ")).unwrap();
    let (build, run) = (runs(&lines[..runtime]), runs(&lines[runtime..]));
    assert_eq!((build.len(), run.len()), (1, 1), "{build:?} {run:?}");
    // Under target/ (where cargo runs what it builds), not /tmp, which may be mounted noexec.
    let stubs = tempfile::tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let log = stubs.path().join("log");
    for cmd in [
        "cargo", "cp", "apt-get", "rm", "groupadd", "useradd", "mkdir", "chown",
    ] {
        let path = stubs.path().join(cmd);
        std::fs::write(
            &path,
            format!("#!/bin/sh\necho \"{cmd} $*\" >> '{}'\n", log.display()),
        )
        .unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let path = format!(
        "{}:{}",
        stubs.path().display(),
        std::env::var("PATH").unwrap()
    );
    let called = |features: &str| -> Vec<String> {
        let _ = std::fs::remove_file(&log);
        for cmd in build.iter().chain(&run) {
            let status = Command::new("sh")
                .args(["-c", cmd])
                .env("FEATURES", features)
                .env("PATH", &path)
                .status()
                .unwrap();
            assert!(status.success(), "FEATURES={features}: {cmd}");
        }
        std::fs::read_to_string(&log)
            .unwrap()
            .lines()
            .map(String::from)
            .collect()
    };
    let cargo = |calls: &[String]| -> String {
        let c: Vec<_> = calls.iter().filter(|c| c.starts_with("cargo ")).collect();
        assert_eq!(c.len(), 1, "{calls:?}");
        c[0].clone()
    };
    let vulkan = |calls: &[String]| calls.iter().any(|c| c.contains("mesa-vulkan-drivers"));

    let plain = called("");
    assert!(!cargo(&plain).contains("--features"), "{plain:?}");
    assert!(!vulkan(&plain));
    let gpu = called("wgpu");
    assert!(cargo(&gpu).ends_with("--features maip/wgpu"), "{gpu:?}");
    assert!(vulkan(&gpu));
    let both = called("wgpu,flex");
    assert!(
        cargo(&both).ends_with("--features maip/wgpu,maip/flex"),
        "{both:?}"
    );
    assert!(vulkan(&both));
    let flex = called("flex");
    assert!(cargo(&flex).ends_with("--features maip/flex"), "{flex:?}");
    assert!(!vulkan(&flex), "{flex:?}");
    // The user is made whatever the features.
    assert!(flex.iter().any(|c| c.starts_with("useradd ")), "{flex:?}");
}

#[test]
fn the_image_is_non_root_and_serves_the_shipped_defaults() {
    let img = image();
    assert_eq!(img.entrypoint, ["maip", "serve"]);
    assert!(!img.user.is_empty() && img.user != "0" && img.user != "root");
    let defaults = maip::serve::Settings::defaults();
    let port = |k: &str| img.env[k].parse::<u16>().unwrap();
    assert_eq!(port("MAIP_HTTP_PORT"), defaults.http_port);
    assert_eq!(port("MAIP_GRPC_PORT"), defaults.grpc_port);
    let mut exposed = img.expose.clone();
    exposed.sort();
    assert_eq!(exposed, [defaults.http_port, defaults.grpc_port]);
    // The check takes its port and TLS from the server's variables, so it has no address of
    // its own to go stale.
    assert_eq!(img.healthcheck, ["maip", "health"]);
    // Every setting the image sets is one `maip serve` knows.
    let help = Command::new(env!("CARGO_BIN_EXE_maip"))
        .args(["serve", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8(help.stdout).unwrap();
    for k in img.env.keys() {
        assert!(
            help.contains(&format!("{k}=")),
            "{k} is not a maip serve setting"
        );
    }
    for (src, _) in &img.copies {
        assert!(root().join(src).exists(), "COPY {src}");
    }
}

/// `maip health` speaks TLS to a server with TLS on, where `MAIP_TLS_CERT` says so (as the
/// container's HEALTHCHECK runs it), and fails a plaintext check against it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_health_check_follows_the_servers_tls() {
    let dir = tempfile::tempdir().unwrap();
    crate::conventions::test_pki(dir.path());
    let mut s = crate::serve::settings();
    s.tls_cert = Some(dir.path().join("server.pem"));
    s.tls_key = Some(dir.path().join("server.key"));
    let running = crate::serve::start(&s).await;
    let port = running.grpc_addr.port().to_string();
    let check = |tls_cert: Option<&std::path::Path>| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_maip"));
        c.arg("health")
            .env_remove("MAIP_HEALTH_ADDR")
            .env_remove("MAIP_TLS_CERT")
            .env("MAIP_GRPC_PORT", &port);
        if let Some(cert) = tls_cert {
            c.env("MAIP_TLS_CERT", cert);
        }
        tokio::task::block_in_place(|| c.output().unwrap())
    };
    let mut passed = false;
    for _ in 0..120 {
        let out = check(s.tls_cert.as_deref());
        if out.status.success() {
            assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "SERVING");
            passed = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(250)).await;
    }
    assert!(passed, "SERVING over TLS within 30 s");
    let plain = check(None);
    assert!(!plain.status.success());
    running.shutdown().await;
}

/// The container's process exactly, but on ports the OS picks (read from its log): its entrypoint with its environment
/// (paths mapped from the image to the repository), then its HEALTHCHECK command until it
/// passes, the Kubernetes probes' paths, the metrics Prometheus scrapes, and SIGTERM.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_containers_entrypoint_runs_and_its_checks_pass() {
    let img = image();
    let mut env = img.env.clone();
    for k in ["MAIP_MODEL", "MAIP_MAPS"] {
        let mapped = in_repo(&img, &env[k]);
        assert!(mapped.exists(), "{k}: {}", mapped.display());
        env.insert(k.into(), mapped.display().to_string());
    }
    env.insert("MAIP_HTTP_PORT".into(), "0".into());
    env.insert("MAIP_GRPC_PORT".into(), "0".into());
    env.insert("MAIP_HOST".into(), "127.0.0.1".into());
    // The image's volume for registered maps.
    let store = tempfile::tempdir().unwrap();
    assert!(env.contains_key("MAIP_MAP_STORE"));
    env.insert("MAIP_MAP_STORE".into(), store.path().display().to_string());
    let mut child = tokio::process::Command::new(env!("CARGO_BIN_EXE_maip"))
        .args(&img.entrypoint[1..])
        .env_clear()
        .envs(&env)
        .current_dir(std::env::temp_dir())
        .stderr(std::process::Stdio::piped())
        .kill_on_drop(true)
        .spawn()
        .unwrap();
    let mut log = crate::common::ServerLog::follow(&mut child);
    let (http_addr, grpc_addr) = log.listening().await;

    // The HEALTHCHECK as the container runs it: its environment, the port the server got.
    let health = |img: &Image| {
        Command::new(env!("CARGO_BIN_EXE_maip"))
            .args(&img.healthcheck[1..])
            .env_clear()
            .envs(&img.env)
            .env("MAIP_GRPC_PORT", grpc_addr.port().to_string())
            .output()
            .unwrap()
    };
    let mut passed = false;
    for _ in 0..120 {
        let out = tokio::task::block_in_place(|| health(&img));
        if out.status.success() {
            assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "SERVING");
            passed = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(250)).await;
    }
    assert!(passed, "the HEALTHCHECK passed within 30 s");

    let deployment = &yaml_docs("deploy/k8s/base/deployment.yaml")[0];
    let container = &deployment["spec"]["template"]["spec"]["containers"][0];
    let http = crate::common::http();
    for probe in ["startupProbe", "readinessProbe", "livenessProbe"] {
        let path = container[probe]["httpGet"]["path"].as_str().unwrap();
        assert_eq!(container[probe]["httpGet"]["port"], "http", "{probe}");
        let r = http
            .get(format!("http://{http_addr}{path}"))
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200, "{probe} {path}");
    }
    // One prediction, so that the request series exist too.
    let scene = std::fs::read_to_string(root().join("docs/examples/scene.json")).unwrap();
    let r = http
        .post(format!("http://{http_addr}/v1/predict"))
        .header("content-type", "application/json")
        .body(scene)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    let prometheus = yaml_docs("deploy/prometheus.yml");
    let path = prometheus[0]["scrape_configs"][0]["metrics_path"]
        .as_str()
        .unwrap();
    let metrics = http
        .get(format!("http://{http_addr}{path}"))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    for series in ["maip_ready 1", "maip_requests_total{"] {
        assert!(metrics.contains(series), "{series} in {metrics}");
    }

    let pid = child.id().unwrap().to_string();
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let grace: f64 = img.env["MAIP_GRACE_PERIOD_S"].parse().unwrap();
    let status = tokio::time::timeout(Duration::from_secs_f64(grace + 5.0), child.wait())
        .await
        .expect("exits within the grace period")
        .unwrap();
    assert!(status.success(), "{status:?}");
    // MAIP_LOG_JSON: every log line is JSON (ServerLog fails on one that is not).
    let lines = log.lines().await;
    assert!(lines.len() > 2);
    // A clean start, serve and drain of the shipped service warns of nothing (an operator's
    // alert on WARN stays quiet); the held-out maps, unseen by design, are named at info.
    let warnings: Vec<_> = lines.iter().filter(|l| l["level"] != "INFO").collect();
    assert!(warnings.is_empty(), "{warnings:?}");
    let unseen = lines
        .iter()
        .find(|l| {
            l["fields"]["message"]
                .as_str()
                .is_some_and(|m| m.starts_with("maps the model was not trained on"))
        })
        .expect("the unseen maps named");
    assert_eq!(
        unseen["fields"]["maps"],
        r#"["far-origin", "offset", "protected-t", "wide-y", "y-junction"]"#
    );
    // And once it is gone, the health check fails.
    assert!(
        !tokio::task::block_in_place(|| health(&img))
            .status
            .success()
    );
}

#[test]
fn the_kubernetes_manifests_match_the_server() {
    let img = image();
    let d = &yaml_docs("deploy/k8s/base/deployment.yaml")[0];
    assert_eq!(d["kind"], "Deployment");
    let labels = &d["spec"]["template"]["metadata"]["labels"];
    assert_eq!(&d["spec"]["selector"]["matchLabels"], labels);
    let pod = &d["spec"]["template"]["spec"];
    let c = &pod["containers"][0];
    let ports: BTreeMap<String, u64> = c["ports"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["name"].as_str().unwrap().to_owned(),
                p["containerPort"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        ports["http"],
        img.env["MAIP_HTTP_PORT"].parse::<u64>().unwrap()
    );
    assert_eq!(
        ports["grpc"],
        img.env["MAIP_GRPC_PORT"].parse::<u64>().unwrap()
    );
    for k in ["requests", "limits"] {
        for r in ["cpu", "memory"] {
            assert!(c["resources"][k][r].is_string(), "resources.{k}.{r}");
        }
    }
    // The drain (the pod's MAIP_GRACE_PERIOD_S, else the image's) plus preStop fits in the
    // termination grace period.
    let env_value = |name: &str| {
        c["env"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["name"] == name)
            .map(|e| e["value"].as_str().unwrap().to_owned())
    };
    let drain: f64 = env_value("MAIP_GRACE_PERIOD_S")
        .unwrap_or_else(|| img.env["MAIP_GRACE_PERIOD_S"].clone())
        .parse()
        .unwrap();
    let pre_stop: f64 = c["lifecycle"]["preStop"]["exec"]["command"][1]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    let grace = pod["terminationGracePeriodSeconds"].as_f64().unwrap();
    assert!(drain + pre_stop < grace, "{drain} + {pre_stop} < {grace}");
    let (uid, gid) = img.user.split_once(':').expect("USER uid:gid");
    assert_eq!(pod["securityContext"]["runAsUser"].to_string(), uid);
    assert_eq!(pod["securityContext"]["runAsGroup"].to_string(), gid);

    for s in yaml_docs("deploy/k8s/base/service.yaml") {
        assert_eq!(s["kind"], "Service");
        assert_eq!(&s["spec"]["selector"], labels);
        for p in s["spec"]["ports"].as_array().unwrap() {
            let target = p["targetPort"].as_str().unwrap();
            assert!(ports.contains_key(target), "{target}");
            assert_eq!(p["port"].as_u64().unwrap(), ports[target]);
        }
    }
    let hpa = &yaml_docs("deploy/k8s/base/hpa.yaml")[0];
    assert_eq!(hpa["spec"]["scaleTargetRef"]["kind"], "Deployment");
    assert_eq!(hpa["spec"]["scaleTargetRef"]["name"], d["metadata"]["name"]);
    assert!(hpa["spec"]["minReplicas"].as_u64().unwrap() >= 2);
    let pdb = &yaml_docs("deploy/k8s/base/pdb.yaml")[0];
    assert_eq!(&pdb["spec"]["selector"]["matchLabels"], labels);
    assert!(
        pdb["spec"]["minAvailable"].as_u64().unwrap()
            < hpa["spec"]["minReplicas"].as_u64().unwrap(),
        "a drain can always proceed"
    );
}

#[test]
fn compose_publishes_the_servers_ports_and_prometheus_scrapes_it() {
    let img = image();
    let compose = &yaml_docs("deploy/docker-compose.yml")[0];
    let maip = &compose["services"]["maip"];
    assert_eq!(maip["build"]["dockerfile"], "deploy/Dockerfile");
    // Hardened as the Kubernetes pod is: read-only root, no capabilities, no escalation; the
    // map store (the image's VOLUME) a volume of its own; a versioned tag.
    assert_eq!(maip["read_only"], true);
    assert_eq!(maip["cap_drop"][0], "ALL");
    assert_eq!(maip["security_opt"][0], "no-new-privileges:true");
    let store = img.env["MAIP_MAP_STORE"].as_str();
    assert!(
        maip["volumes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|v| v.as_str().unwrap().ends_with(&format!(":{store}"))),
        "{store}"
    );
    assert_eq!(
        maip["image"].as_str().unwrap(),
        format!("maip:{}", env!("CARGO_PKG_VERSION"))
    );
    let published: Vec<&str> = maip["ports"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap())
        .collect();
    for k in ["MAIP_HTTP_PORT", "MAIP_GRPC_PORT"] {
        let p = &img.env[k];
        assert!(published.contains(&format!("{p}:{p}").as_str()), "{k}");
    }
    let stop: f64 = maip["stop_grace_period"]
        .as_str()
        .unwrap()
        .trim_end_matches('s')
        .parse()
        .unwrap();
    assert!(stop > img.env["MAIP_GRACE_PERIOD_S"].parse::<f64>().unwrap());
    let prom = &yaml_docs("deploy/prometheus.yml")[0];
    let target = prom["scrape_configs"][0]["static_configs"][0]["targets"][0]
        .as_str()
        .unwrap();
    assert_eq!(target, format!("maip:{}", img.env["MAIP_HTTP_PORT"]));
    assert!(
        compose["services"]["prometheus"]["volumes"][0]
            .as_str()
            .unwrap()
            .starts_with("./prometheus.yml:")
    );
}

/// The Kubernetes resources of the base (not kustomization.yaml, which is kustomize's).
const RESOURCES: [&str; 4] = [
    "deploy/k8s/base/deployment.yaml",
    "deploy/k8s/base/service.yaml",
    "deploy/k8s/base/hpa.yaml",
    "deploy/k8s/base/pdb.yaml",
];

/// The kustomizations users apply (`kubectl apply -k`).
const KUSTOMIZATIONS: [&str; 2] = ["deploy/k8s/base", "deploy/k8s/overlays/secure"];

/// `kubernetes-validate --strict` (scripts/test.sh installs it into .venv/) on `files`.
fn kubernetes_validate(files: &[PathBuf]) -> std::process::Output {
    let bin = root().join(".venv/bin/kubernetes-validate");
    assert!(
        bin.exists(),
        "{} is missing: scripts/test.sh installs deploy/requirements-test.txt",
        bin.display()
    );
    Command::new(bin)
        .args(["--strict", "--quiet"])
        .args(files)
        .output()
        .unwrap()
}

/// `kubectl kustomize dir`: the documents `kubectl apply -k dir` would send, and their text.
/// kubectl carries kustomize (overlays' `patches:` since 1.21); it renders offline.
fn kustomize(dir: &str) -> (String, Vec<Value>) {
    let out = Command::new("kubectl")
        .arg("kustomize")
        .arg(root().join(dir))
        .output()
        .unwrap_or_else(|e| panic!("kubectl (1.21 or later) renders deploy/k8s: {e}"));
    assert!(
        out.status.success(),
        "kubectl kustomize {dir}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let docs = text
        .split("\n---\n")
        .map(|d| serde_yaml_ng::from_str::<Value>(d).unwrap_or_else(|e| panic!("{dir}: {e}")))
        .collect();
    (text, docs)
}

fn the_deployment(docs: &[Value]) -> &Value {
    docs.iter().find(|d| d["kind"] == "Deployment").unwrap()
}

#[test]
fn the_manifests_pass_the_kubernetes_schemas_and_the_restricted_pod_security_standard() {
    // What is applied is kustomize's rendering, so that is what is checked: the base and the
    // overlay, each as one file.
    let dir = tempfile::tempdir().unwrap();
    for k in KUSTOMIZATIONS {
        let (text, docs) = kustomize(k);
        let file = dir.path().join(format!("{}.yaml", k.replace('/', "-")));
        std::fs::write(&file, text).unwrap();
        let out = kubernetes_validate(&[file]);
        assert!(
            out.status.success(),
            "{k}: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        restricted(k, the_deployment(&docs));
    }
    // The validator refuses what is not the schema (a misspelt field), so its pass means
    // something.
    let typo = dir.path().join("typo.yaml");
    let text = std::fs::read_to_string(root().join(RESOURCES[0])).unwrap();
    std::fs::write(
        &typo,
        text.replace("readOnlyRootFilesystem", "readOnlyRootFileSystem"),
    )
    .unwrap();
    assert!(!kubernetes_validate(&[typo]).status.success());
}

/// The "restricted" pod security standard (kubernetes.io/docs/concepts/security/
/// pod-security-standards), every control of it on `d`'s pod and its containers, and a
/// read-only root whose one writable mount is the map store.
fn restricted(what: &str, d: &Value) {
    let pod = &d["spec"]["template"]["spec"];
    for host in ["hostNetwork", "hostPID", "hostIPC"] {
        assert_ne!(pod[host], true, "{what}: {host}");
    }
    let allowed_volumes = [
        "configMap",
        "csi",
        "downwardAPI",
        "emptyDir",
        "ephemeral",
        "persistentVolumeClaim",
        "projected",
        "secret",
    ];
    for v in pod["volumes"].as_array().into_iter().flatten() {
        let kind = v
            .as_object()
            .unwrap()
            .keys()
            .find(|k| *k != "name")
            .unwrap();
        assert!(
            allowed_volumes.contains(&kind.as_str()),
            "{what}: volume type {kind}"
        );
    }
    let seccomp_ok = |s: &Value| {
        s["seccompProfile"]["type"] == "RuntimeDefault"
            || s["seccompProfile"]["type"] == "Localhost"
    };
    let pod_sc = &pod["securityContext"];
    assert_ne!(pod_sc["runAsUser"], 0, "{what}");
    let containers = pod["containers"].as_array().unwrap();
    for c in containers
        .iter()
        .chain(pod["initContainers"].as_array().into_iter().flatten())
    {
        let sc = &c["securityContext"];
        let name = format!("{what}: {}", c["name"]);
        assert_ne!(sc["privileged"], true, "{name}: privileged");
        assert_eq!(sc["allowPrivilegeEscalation"], false, "{name}");
        assert!(
            sc["runAsNonRoot"] == true
                || (sc["runAsNonRoot"].is_null() && pod_sc["runAsNonRoot"] == true),
            "{name}: runAsNonRoot"
        );
        assert_ne!(sc["runAsUser"], 0, "{name}");
        assert!(seccomp_ok(sc) || seccomp_ok(pod_sc), "{name}: seccomp");
        let drop: Vec<&str> = sc["capabilities"]["drop"]
            .as_array()
            .map(|a| a.iter().map(|v| v.as_str().unwrap()).collect())
            .unwrap_or_default();
        assert!(drop.contains(&"ALL"), "{name}: capabilities.drop ALL");
        for add in sc["capabilities"]["add"].as_array().into_iter().flatten() {
            assert_eq!(add, "NET_BIND_SERVICE", "{name}: capabilities.add");
        }
        for port in c["ports"].as_array().into_iter().flatten() {
            assert!(port["hostPort"].is_null(), "{name}: hostPort");
        }
    }
    let c = &containers[0];
    assert_eq!(
        c["securityContext"]["readOnlyRootFilesystem"], true,
        "{what}"
    );
    let writable: Vec<&Value> = c["volumeMounts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["readOnly"] != true)
        .collect();
    assert_eq!(writable.len(), 1, "{what}: writable mounts {writable:?}");
    assert_eq!(
        writable[0]["mountPath"],
        image().env["MAIP_MAP_STORE"].as_str(),
        "{what}"
    );
    assert_eq!(pod["automountServiceAccountToken"], false, "{what}");
}

#[test]
fn kustomize_renders_the_base_and_the_secure_overlay_fits_the_server() {
    let key = |d: &Value| format!("{}/{}", d["kind"], d["metadata"]["name"]);
    let (_, base) = kustomize("deploy/k8s/base");
    let mut rendered: Vec<String> = base.iter().map(key).collect();
    let mut files: Vec<String> = RESOURCES
        .iter()
        .flat_map(|f| yaml_docs(f))
        .map(|d| key(&d))
        .collect();
    rendered.sort();
    files.sort();
    assert_eq!(rendered, files, "the base renders the four manifests");

    let (_, secure) = kustomize("deploy/k8s/overlays/secure");
    // The overlay changes the Deployment and adds the shared map store's claim.
    let others = |docs: &[Value]| -> Vec<Value> {
        let mut v: Vec<Value> = docs
            .iter()
            .filter(|d| d["kind"] != "Deployment" && d["kind"] != "PersistentVolumeClaim")
            .cloned()
            .collect();
        v.sort_by_key(key);
        v
    };
    assert_eq!(others(&secure), others(&base));
    let pod = &the_deployment(&secure)["spec"]["template"]["spec"];
    // Registration is on (an admin token), so every replica mounts one ReadWriteMany store:
    // a map registered through one is served by all.
    let claim = secure
        .iter()
        .find(|d| d["kind"] == "PersistentVolumeClaim")
        .expect("the shared map store's claim");
    assert_eq!(claim["spec"]["accessModes"][0], "ReadWriteMany");
    let store = pod["volumes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["name"] == "map-store")
        .unwrap();
    assert_eq!(
        store["persistentVolumeClaim"]["claimName"],
        claim["metadata"]["name"]
    );
    assert!(store.get("emptyDir").is_none(), "{store}");
    // A fixed image tag, never `latest`.
    let image = pod["containers"][0]["image"].as_str().unwrap();
    assert_eq!(image, format!("maip:{}", env!("CARGO_PKG_VERSION")));
    let c = &pod["containers"][0];
    // Every variable it sets is a `maip serve` setting; the TLS files are in the secret's
    // mount; every probe speaks HTTPS.
    let help = Command::new(env!("CARGO_BIN_EXE_maip"))
        .args(["serve", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8(help.stdout).unwrap();
    let env = c["env"].as_array().unwrap();
    for e in env {
        let k = e["name"].as_str().unwrap();
        assert!(
            help.contains(&format!("{k}=")) || help.contains(&format!("env: {k}")),
            "{k}"
        );
    }
    let secret_volumes: Vec<&str> = pod["volumes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|v| v["secret"]["secretName"].is_string())
        .map(|v| v["name"].as_str().unwrap())
        .collect();
    for k in ["MAIP_TLS_CERT", "MAIP_TLS_KEY"] {
        let v = env.iter().find(|e| e["name"] == k).unwrap()["value"]
            .as_str()
            .unwrap();
        let mount = c["volumeMounts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| v.starts_with(m["mountPath"].as_str().unwrap()))
            .unwrap_or_else(|| panic!("{k} = {v} is in no mount"));
        assert!(
            secret_volumes.contains(&mount["name"].as_str().unwrap()),
            "{k} = {v}: its mount is a secret's"
        );
    }
    for probe in ["startupProbe", "readinessProbe", "livenessProbe"] {
        assert_eq!(c[probe]["httpGet"]["scheme"], "HTTPS", "{probe}");
    }
}
