//! What operators and client authors expect of an inference server, end to end on real
//! servers: API keys on both ports (health and metrics open), CORS, gzip and zstd bodies both
//! ways on HTTP and gRPC, JSON error bodies for the router's own 404 / 405, KServe's OIP v2
//! metadata and readiness, and TLS on both ports with a CA made here.

use std::io::{Read, Write};
use std::path::Path;
use std::sync::Arc;

use maip::serve::{Settings, server};
use maip_api::v1 as pb;
use pb::predictor_client::PredictorClient;
use tonic::Code;
use tonic::codec::CompressionEncoding;

use crate::common;
use crate::maps::authorised as keyed;
use crate::serve::{grpc, http_url as url, metrics_text, settings, start};

fn example() -> pb::PredictRequest {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/examples/scene.json"),
    )
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

async fn error_body(r: reqwest::Response) -> pb::ErrorBody {
    assert_eq!(
        r.headers()[reqwest::header::CONTENT_TYPE],
        "application/json",
        "an error answer is JSON"
    );
    r.json().await.unwrap()
}

/// `maip_unauthenticated_total` as the server's `/metrics` says it (0 before the first).
async fn unauthenticated(r: &server::Running) -> f64 {
    metrics_text(r)
        .await
        .lines()
        .find_map(|l| l.strip_prefix("maip_unauthenticated_total "))
        .map_or(0.0, |v| v.trim().parse().unwrap())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn api_keys_guard_prediction_on_both_ports_and_leave_health_and_metrics_open() {
    let mut s = settings();
    s.api_keys = vec!["key-one".into(), "key-two".into()];
    s.admin_token = Some("the-admin".into());
    let running = start(&s).await;
    let http = common::http();
    let before = unauthenticated(&running).await;

    // HTTP: no key, a wrong key, another scheme → 401 with a challenge; a key → 200.
    for auth in [None, Some("Bearer key-three"), Some("Basic a2V5LW9uZQ==")] {
        let mut req = http.post(url(&running, "/v1/predict")).json(&example());
        if let Some(a) = auth {
            req = req.header("authorization", a);
        }
        let r = req.send().await.unwrap();
        assert_eq!(r.status(), 401, "{auth:?}");
        assert!(
            r.headers()["www-authenticate"]
                .to_str()
                .unwrap()
                .starts_with("Bearer")
        );
        assert_eq!(error_body(r).await.code, "UNAUTHENTICATED");
    }
    for key in ["key-one", "key-two", "the-admin"] {
        let r = http
            .post(url(&running, "/v1/predict"))
            .bearer_auth(key)
            .json(&example())
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200, "{key}");
    }
    // The reads need a key too; health, readiness, metrics and the OpenAPI document do not.
    for path in [
        "/v1/maps",
        "/v1/maps/intersection",
        "/v1/model",
        "/v2/models/maip",
    ] {
        let r = http.get(url(&running, path)).send().await.unwrap();
        assert_eq!(r.status(), 401, "{path}");
        let r = http
            .get(url(&running, path))
            .bearer_auth("key-one")
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200, "{path}");
    }
    for path in [
        "/health",
        "/v2/health/live",
        "/v2/health/ready",
        "/v2",
        "/metrics",
        "/openapi.json",
    ] {
        let r = http.get(url(&running, path)).send().await.unwrap();
        assert_eq!(r.status(), 200, "{path}");
    }

    // gRPC: the same keys, as metadata; health stays open.
    let mut client = grpc(&running).await;
    let e = client.predict(example()).await.unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated, "{e:?}");
    let e = client
        .list_maps(keyed(pb::ListMapsRequest {}, "nope"))
        .await
        .unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated, "{e:?}");
    let answer = client
        .predict(keyed(example(), "key-two"))
        .await
        .unwrap()
        .into_inner();
    assert!(!answer.vehicles.is_empty());
    let channel = tonic::transport::Endpoint::from_shared(format!("http://{}", running.grpc_addr))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let health = tonic_health::pb::health_client::HealthClient::new(channel)
        .check(tonic_health::pb::HealthCheckRequest::default())
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        health.status(),
        tonic_health::pb::health_check_response::ServingStatus::Serving
    );
    // 3 HTTP predicts, 4 HTTP reads, 2 gRPC calls refused.
    let after = unauthenticated(&running).await;
    assert!(after - before >= 9.0, "{before} → {after}");
    running.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cors_answers_preflights_for_configured_origins_only() {
    let mut s = settings();
    s.cors_allow_origins = vec!["https://viewer.example".into()];
    let running = start(&s).await;
    let http = common::http();
    let preflight = |origin: &'static str| {
        http.request(reqwest::Method::OPTIONS, url(&running, "/v1/predict"))
            .header("origin", origin)
            .header("access-control-request-method", "POST")
            .header(
                "access-control-request-headers",
                "content-type,authorization,x-request-timeout-ms",
            )
            .send()
    };
    let r = preflight("https://viewer.example").await.unwrap();
    assert!(r.status().is_success(), "{}", r.status());
    let h = r.headers();
    assert_eq!(h["access-control-allow-origin"], "https://viewer.example");
    assert!(
        h["access-control-allow-methods"]
            .to_str()
            .unwrap()
            .contains("POST")
    );
    let allowed = h["access-control-allow-headers"]
        .to_str()
        .unwrap()
        .to_ascii_lowercase();
    for name in ["content-type", "authorization", "x-request-timeout-ms"] {
        assert!(allowed.contains(name), "{allowed}");
    }
    let r = preflight("https://elsewhere.example").await.unwrap();
    assert!(r.headers().get("access-control-allow-origin").is_none());

    // The answer itself carries the origin and lets the page read the request id.
    let r = http
        .post(url(&running, "/v1/predict"))
        .header("origin", "https://viewer.example")
        .json(&example())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    assert_eq!(
        r.headers()["access-control-allow-origin"],
        "https://viewer.example"
    );
    assert!(
        r.headers()["access-control-expose-headers"]
            .to_str()
            .unwrap()
            .contains("x-request-id")
    );
    running.shutdown().await;

    // Without origins configured: no CORS headers, and a preflight is a JSON 405.
    let running = start(&settings()).await;
    let r = common::http()
        .request(reqwest::Method::OPTIONS, url(&running, "/v1/predict"))
        .header("origin", "https://viewer.example")
        .header("access-control-request-method", "POST")
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 405);
    assert!(r.headers().get("access-control-allow-origin").is_none());
    assert!(r.headers()["allow"].to_str().unwrap().contains("POST"));
    assert_eq!(error_body(r).await.code, "UNIMPLEMENTED");
    running.shutdown().await;
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    e.write_all(bytes).unwrap();
    e.finish().unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn http_takes_and_gives_gzip_and_zstd_bodies_and_counts_the_limit_after_inflating() {
    let running = start(&settings()).await;
    let http = common::http();
    let json = serde_json::to_vec(&example()).unwrap();
    let plain: pb::PredictResponse = crate::serve::post(&running, &example())
        .await
        .json()
        .await
        .unwrap();
    let bodies = [
        ("gzip", gzip(&json)),
        ("zstd", zstd::encode_all(&json[..], 3).unwrap()),
    ];
    for (encoding, body) in bodies {
        assert!(body.len() < json.len() / 2, "{encoding} compresses");
        let r = http
            .post(url(&running, "/v1/predict"))
            .header("content-type", "application/json")
            .header("content-encoding", encoding)
            .header("accept-encoding", encoding)
            .body(body)
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200, "{encoding}");
        assert_eq!(r.headers()["content-encoding"], encoding);
        let raw = r.bytes().await.unwrap();
        let inflated = match encoding {
            "gzip" => {
                let mut out = Vec::new();
                flate2::read::GzDecoder::new(&raw[..])
                    .read_to_end(&mut out)
                    .unwrap();
                out
            }
            _ => zstd::decode_all(&raw[..]).unwrap(),
        };
        assert!(raw.len() < inflated.len() / 2);
        let mut answer: pb::PredictResponse = serde_json::from_slice(&inflated).unwrap();
        let mut want = plain.clone();
        answer.timings = None;
        want.timings = None;
        assert_eq!(answer, want, "{encoding}: the same answer as uncompressed");
    }
    // An encoding the server does not speak: 415, as JSON.
    let r = http
        .post(url(&running, "/v1/predict"))
        .header("content-type", "application/json")
        .header("content-encoding", "br")
        .body(json.clone())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 415);
    assert_eq!(error_body(r).await.code, "INVALID_ARGUMENT");
    // 64 MiB of spaces in 64 KiB of gzip: refused by the 4 MiB limit on the inflated body,
    // not inflated whole.
    let bomb = gzip(&vec![b' '; 64 << 20]);
    assert!(bomb.len() < 128 << 10);
    let r = http
        .post(url(&running, "/v1/predict"))
        .header("content-type", "application/json")
        .header("content-encoding", "gzip")
        .body(bomb)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 413);
    let body = error_body(r).await;
    assert_eq!(body.code, "RESOURCE_EXHAUSTED");
    // Too large is no overload: waiting would not help.
    assert_eq!(body.retry_after_ms, None, "{body:?}");
    running.shutdown().await;
}

/// Compressed requests are read; answers are compressed only with the encoding the server was
/// told to use (`--grpc-answer-compression`), and only for a client that accepts it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_takes_compressed_messages_and_compresses_answers_where_told() {
    use maip::serve::settings::AnswerCompression;
    let plain_server = start(&settings()).await;
    let plain = grpc(&plain_server)
        .await
        .predict(example())
        .await
        .unwrap()
        .into_inner();
    let name = |e: CompressionEncoding| match e {
        CompressionEncoding::Gzip => "gzip",
        _ => "zstd",
    };
    let encoding_of = |r: &tonic::Response<pb::PredictResponse>| {
        r.metadata()
            .get("grpc-encoding")
            .map(|v| v.to_str().unwrap().to_owned())
    };
    let same = |r: tonic::Response<pb::PredictResponse>, what: &str| {
        let (mut answer, mut want) = (r.into_inner(), plain.clone());
        answer.timings = None;
        want.timings = None;
        assert_eq!(answer, want, "{what}");
    };
    // The default: a client accepting both gets the answer plain.
    for encoding in [CompressionEncoding::Gzip, CompressionEncoding::Zstd] {
        let mut client = grpc(&plain_server)
            .await
            .send_compressed(encoding)
            .accept_compressed(CompressionEncoding::Gzip)
            .accept_compressed(CompressionEncoding::Zstd);
        let r = client.predict(example()).await.unwrap();
        assert_eq!(encoding_of(&r), None, "a {} request", name(encoding));
        same(r, name(encoding));
    }
    plain_server.shutdown().await;
    for (setting, encoding) in [
        (AnswerCompression::Gzip, CompressionEncoding::Gzip),
        (AnswerCompression::Zstd, CompressionEncoding::Zstd),
    ] {
        let mut s = settings();
        s.grpc_answer_compression = setting;
        let running = start(&s).await;
        let mut client = grpc(&running)
            .await
            .send_compressed(encoding)
            .accept_compressed(encoding);
        let r = client.predict(example()).await.unwrap();
        assert_eq!(encoding_of(&r).as_deref(), Some(name(encoding)));
        same(r, name(encoding));
        // A client that accepts nothing gets it plain.
        let r = grpc(&running).await.predict(example()).await.unwrap();
        assert_eq!(encoding_of(&r), None);
        running.shutdown().await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn unknown_routes_and_methods_answer_json_and_kserve_v2_describes_the_model() {
    let running = start(&settings()).await;
    let http = common::http();
    let r = http.get(url(&running, "/v1/nothing")).send().await.unwrap();
    assert_eq!(r.status(), 404);
    let e = error_body(r).await;
    assert_eq!(e.code, "NOT_FOUND");
    assert!(e.message.contains("/v1/nothing"), "{}", e.message);
    let r = http
        .delete(url(&running, "/v1/predict"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 405);
    assert!(r.headers()["allow"].to_str().unwrap().contains("POST"));
    assert_eq!(error_body(r).await.code, "UNIMPLEMENTED");

    // OIP v2: the server, the model (by /v1/model's name and version), readiness.
    let server: serde_json::Value = http
        .get(url(&running, "/v2"))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(server["name"], "maip");
    assert!(server["version"].is_string() && server["extensions"].is_array());
    let model: pb::GetModelInfoResponse = http
        .get(url(&running, "/v1/model"))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    // The host loops' instruction set, one this CPU runs.
    let simd = maip::model::simd::Simd::all_available();
    assert!(
        simd.iter().any(|s| s.name() == model.host_simd),
        "{} of {simd:?}",
        model.host_simd
    );
    let meta: serde_json::Value = http
        .get(url(&running, &format!("/v2/models/{}", model.name)))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(meta["name"], model.name.as_str());
    assert_eq!(meta["versions"][0], model.version.as_str());
    assert_eq!(meta["platform"], "burn_cpu");
    assert_eq!(meta["inputs"][0]["shape"][0], model.history_frames);
    assert_eq!(
        meta["outputs"][0]["shape"],
        serde_json::json!([-1, -1, model.horizon_frames, 5])
    );
    assert_eq!(
        meta["parameters"]["maps"],
        serde_json::json!(["intersection"])
    );
    for (path, status) in [
        (format!("/v2/models/{}/ready", model.name), 200),
        (
            format!("/v2/models/{}/versions/{}/ready", model.name, model.version),
            200,
        ),
        (
            format!("/v2/models/{}/versions/{}", model.name, model.version),
            200,
        ),
        ("/v2/models/resnet50/ready".into(), 404),
        (format!("/v2/models/{}/versions/0/ready", model.name), 404),
    ] {
        let r = http.get(url(&running, &path)).send().await.unwrap();
        assert_eq!(r.status(), status, "{path}");
        if status == 404 {
            let body: serde_json::Value = r.json().await.unwrap();
            assert!(body["error"].is_string(), "OIP's error body: {body}");
        }
    }
    running.shutdown().await;
}

/// `POST path` over HTTPS (HTTP/1.1, ALPN) to the server's HTTP port as `localhost`, trusting
/// `roots` only: the status and body, or where it failed.
async fn https_post(
    r: &server::Running,
    roots: rustls::RootCertStore,
    path: &str,
    body: &[u8],
) -> Result<(u16, Vec<u8>), String> {
    use http_body_util::BodyExt;
    let config = rustls::ClientConfig::builder_with_provider(Arc::new(ring()))
        .with_safe_default_protocol_versions()
        .unwrap()
        .with_root_certificates(roots)
        .with_no_client_auth();
    let tcp = tokio::net::TcpStream::connect(r.http_addr)
        .await
        .map_err(|e| e.to_string())?;
    let tls = tokio_rustls::TlsConnector::from(Arc::new(config))
        .connect("localhost".try_into().unwrap(), tcp)
        .await
        .map_err(|e| e.to_string())?;
    let (mut send, conn) = hyper::client::conn::http1::handshake(hyper_util::rt::TokioIo::new(tls))
        .await
        .map_err(|e| e.to_string())?;
    tokio::spawn(conn);
    let req = hyper::Request::post(path)
        .header("host", "localhost")
        .header("content-type", "application/json")
        .body(http_body_util::Full::new(bytes::Bytes::copy_from_slice(
            body,
        )))
        .unwrap();
    let answer = send.send_request(req).await.map_err(|e| e.to_string())?;
    let status = answer.status().as_u16();
    let body = answer
        .into_body()
        .collect()
        .await
        .map_err(|e| e.to_string())?
        .to_bytes();
    Ok((status, body.to_vec()))
}

/// rustls's ring provider, as the server uses it (deprecated in 0.23.48 for lacking
/// post-quantum key exchange; `src/serve/tls.rs` says why it is kept).
#[allow(deprecated)]
fn ring() -> rustls::crypto::CryptoProvider {
    rustls::crypto::ring::default_provider()
}

/// A CA, and a certificate it signs for `localhost` and 127.0.0.1, as PEM files in `dir`;
/// the CA's PEM.
pub(crate) fn test_pki(dir: &Path) -> String {
    use rcgen::{BasicConstraints, CertificateParams, IsCa, KeyPair, SanType};
    let ca_key = KeyPair::generate().unwrap();
    let mut ca = CertificateParams::new(Vec::<String>::new()).unwrap();
    ca.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
    ca.distinguished_name
        .push(rcgen::DnType::CommonName, "maip test CA");
    let ca_cert = ca.self_signed(&ca_key).unwrap();
    let issuer = rcgen::Issuer::new(ca, ca_key);
    let key = KeyPair::generate().unwrap();
    let mut leaf = CertificateParams::new(vec!["localhost".to_owned()]).unwrap();
    leaf.subject_alt_names
        .push(SanType::IpAddress([127, 0, 0, 1].into()));
    let cert = leaf.signed_by(&key, &issuer).unwrap();
    std::fs::write(dir.join("server.pem"), cert.pem()).unwrap();
    std::fs::write(dir.join("server.key"), key.serialize_pem()).unwrap();
    ca_cert.pem()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn tls_on_both_ports_with_certificates_from_files() {
    let dir = tempfile::tempdir().unwrap();
    let ca = test_pki(dir.path());
    let mut s: Settings = settings();
    s.tls_cert = Some(dir.path().join("server.pem"));
    s.tls_key = Some(dir.path().join("server.key"));
    let running = start(&s).await;

    // HTTPS with the test CA as the only root.
    let mut roots = rustls::RootCertStore::empty();
    use rustls::pki_types::pem::PemObject;
    roots
        .add(rustls::pki_types::CertificateDer::from_pem_slice(ca.as_bytes()).unwrap())
        .unwrap();
    let json = serde_json::to_vec(&example()).unwrap();
    let (status, body) = https_post(&running, roots, "/v1/predict", &json)
        .await
        .unwrap();
    assert_eq!(status, 200);
    let answer: pb::PredictResponse = serde_json::from_slice(&body).unwrap();
    assert!(!answer.vehicles.is_empty());
    // A client that does not trust the CA fails its handshake; plain HTTP to the TLS port
    // gets no answer.
    let e = https_post(
        &running,
        rustls::RootCertStore::empty(),
        "/v1/predict",
        &json,
    )
    .await
    .unwrap_err();
    assert!(e.contains("certificate"), "{e}");
    assert!(
        common::http()
            .get(url(&running, "/health"))
            .send()
            .await
            .is_err()
    );

    // gRPC over TLS (h2 by ALPN), tonic's client with the CA.
    let channel = tonic::transport::Endpoint::from_shared(format!(
        "https://localhost:{}",
        running.grpc_addr.port()
    ))
    .unwrap()
    .tls_config(
        tonic::transport::ClientTlsConfig::new()
            .ca_certificate(tonic::transport::Certificate::from_pem(&ca))
            .domain_name("localhost"),
    )
    .unwrap()
    .connect()
    .await
    .unwrap();
    let r = PredictorClient::new(channel)
        .predict(example())
        .await
        .unwrap()
        .into_inner();
    assert_eq!(r.vehicles.len(), answer.vehicles.len());

    // Rotation: new files under the same names (another CA) serve the next handshakes after
    // the recheck interval; clients of the old CA then fail, of the new one succeed. A broken
    // pair written over them is refused and the last good one kept.
    let renewed = tempfile::tempdir().unwrap();
    let ca2 = test_pki(renewed.path());
    for f in ["server.pem", "server.key"] {
        std::fs::copy(renewed.path().join(f), dir.path().join(f)).unwrap();
    }
    tokio::time::sleep(maip::serve::tls::RECHECK + std::time::Duration::from_millis(200)).await;
    let trusting = |pem: &str| {
        let mut roots = rustls::RootCertStore::empty();
        roots
            .add(rustls::pki_types::CertificateDer::from_pem_slice(pem.as_bytes()).unwrap())
            .unwrap();
        roots
    };
    let (status, _) = https_post(&running, trusting(&ca2), "/v1/predict", &json)
        .await
        .unwrap();
    assert_eq!(status, 200, "the renewed certificate is served");
    assert!(
        https_post(&running, trusting(&ca), "/v1/predict", &json)
            .await
            .is_err()
    );
    std::fs::write(dir.path().join("server.key"), "not a key").unwrap();
    tokio::time::sleep(maip::serve::tls::RECHECK + std::time::Duration::from_millis(200)).await;
    let (status, _) = https_post(&running, trusting(&ca2), "/v1/predict", &json)
        .await
        .unwrap();
    assert_eq!(status, 200, "a broken pair keeps the last good one");
    running.shutdown().await;

    // A key that is not the certificate's, or a missing file: the server does not start.
    let mut bad = settings();
    bad.tls_cert = Some(dir.path().join("server.pem"));
    bad.tls_key = Some(dir.path().join("missing.key"));
    let e = server::start(&bad).await.err().expect("refused");
    assert!(e.to_string().contains("missing.key"), "{e}");
    let mut half = settings();
    half.tls_cert = Some(dir.path().join("server.pem"));
    let e = server::start(&half).await.err().expect("refused");
    assert!(e.to_string().contains("--tls-key"), "{e}");
}

/// The value of the `/metrics` line that starts with `series` (name and labels), if any.
fn sample(text: &str, series: &str) -> Option<f64> {
    text.lines()
        .find_map(|l| l.strip_prefix(series)?.strip_prefix(' '))
        .map(|v| v.trim().parse().unwrap())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn metrics_have_help_build_info_and_zeros_and_count_what_the_decoder_refuses() {
    let mut s = settings();
    s.max_body_bytes = 64 * 1024;
    let running = start(&s).await;
    let scrape = || metrics_text(&running);
    let text = scrape().await;
    // Every series has its HELP and TYPE.
    let names: std::collections::BTreeSet<&str> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| l.split(['{', ' ']).next().unwrap())
        .map(|n| {
            ["_bucket", "_sum", "_count"]
                .iter()
                .find_map(|s| n.strip_suffix(s))
                .unwrap_or(n)
        })
        .collect();
    assert!(names.len() > 20, "{names:?}");
    for n in &names {
        assert!(text.contains(&format!("# HELP {n} ")), "no HELP for {n}");
        assert!(text.contains(&format!("# TYPE {n} ")), "no TYPE for {n}");
    }
    // The version, the commit (this checkout's), the model and its version.
    #[allow(deprecated)] // NdArray is the service's CPU backend
    let info = maip::model::Artifact::load(&s.model, &burn::tensor::Device::ndarray())
        .unwrap()
        .meta;
    let commit = maip::serve::telemetry::COMMIT;
    assert!(commit.len() >= 7 && commit != "unknown", "{commit}");
    assert_eq!(
        sample(
            &text,
            &format!(
                "maip_build_info{{version=\"{}\",commit=\"{commit}\",model=\"{}\",model_version=\"{}\"}}",
                env!("CARGO_PKG_VERSION"),
                info.model.kind.name(),
                info.version
            )
        ),
        Some(1.0)
    );
    // The process's own series: memory, descriptors, threads.
    for series in [
        "process_resident_memory_bytes",
        "process_open_fds",
        "process_threads",
        "process_cpu_seconds_total",
    ] {
        assert!(sample(&text, series).is_some_and(|v| v > 0.0), "{series}");
    }
    // Counters an alert would watch exist before their first event (other tests in this
    // process may have moved them: present is what is checked).
    for series in [
        "maip_requests_total{transport=\"grpc\",rpc=\"PredictStream\",code=\"OK\"}",
        "maip_rejected_total{reason=\"queue_time\"}",
        "maip_skipped_total{reason=\"deadline\"}",
        "maip_grpc_decode_rejected_total{reason=\"malformed\"}",
        "maip_grpc_answers_total{code=\"OK\"}",
        "maip_tls_handshake_failures_total{port=\"grpc\"}",
        "maip_map_registrations_total{outcome=\"refused\"}",
        "maip_unauthenticated_total",
        "maip_queue_depth",
        "maip_requests_in_flight",
    ] {
        assert!(sample(&text, series).is_some(), "{series} missing");
    }
    // Bytes that are no protobuf message are refused by the decoder, before any handler,
    // and counted.
    let key = "maip_grpc_decode_rejected_total{reason=\"malformed\"}";
    let before = sample(&text, key).unwrap();
    let status = crate::serve::raw_grpc(&running, vec![0xff; 16]).await;
    assert_eq!(status.code(), Code::InvalidArgument);
    let after = sample(&scrape().await, key).unwrap();
    assert!(after > before, "{before} → {after}");
    // The same to grpc.health.v1 (tonic-health's prost codec would say INTERNAL).
    let status =
        crate::serve::raw_grpc_at(&running, "/grpc.health.v1.Health/Check", vec![0xff; 16]).await;
    assert_eq!(status.code(), Code::InvalidArgument, "{}", status.message());
    assert!(sample(&scrape().await, key).unwrap() > after);
    // A message over the size limit is refused by tonic itself, before our decoder and any
    // handler: the port's answers are counted by status all the same.
    let over = "maip_grpc_answers_total{code=\"OUT_OF_RANGE\"}";
    let before = sample(&scrape().await, over).unwrap_or(0.0);
    let status = crate::serve::raw_grpc(&running, vec![0; s.max_body_bytes + 1]).await;
    assert_eq!(status.code(), Code::OutOfRange, "{}", status.message());
    assert!(sample(&scrape().await, over).unwrap_or(0.0) > before);
    // Answers whose status comes in their trailers (every OK one) are counted as they pass.
    let ok = "maip_grpc_answers_total{code=\"OK\"}";
    let before = sample(&scrape().await, ok).unwrap();
    grpc(&running)
        .await
        .get_model_info(pb::GetModelInfoRequest {})
        .await
        .unwrap();
    assert!(sample(&scrape().await, ok).unwrap() > before);

    // gRPC calls carry a request id: the client's, or one made for them.
    let mut client = grpc(&running).await;
    let mut req = tonic::Request::new(pb::GetModelInfoRequest {});
    req.metadata_mut()
        .insert("x-request-id", "trace-me-42".parse().unwrap());
    let r = client.get_model_info(req).await.unwrap();
    assert_eq!(r.metadata().get("x-request-id").unwrap(), "trace-me-42");
    let r = client
        .get_model_info(pb::GetModelInfoRequest {})
        .await
        .unwrap();
    let id = r.metadata().get("x-request-id").unwrap().to_str().unwrap();
    assert_eq!(id.len(), 36, "a UUID: {id}");
    running.shutdown().await;
}

/// An OTLP collector stub: the spans every export brought.
#[derive(Clone, Default)]
struct Collector(Arc<std::sync::Mutex<Vec<opentelemetry_proto::tonic::trace::v1::Span>>>);

#[tonic::async_trait]
impl opentelemetry_proto::tonic::collector::trace::v1::trace_service_server::TraceService
    for Collector
{
    async fn export(
        &self,
        req: tonic::Request<
            opentelemetry_proto::tonic::collector::trace::v1::ExportTraceServiceRequest,
        >,
    ) -> Result<
        tonic::Response<
            opentelemetry_proto::tonic::collector::trace::v1::ExportTraceServiceResponse,
        >,
        tonic::Status,
    > {
        let mut spans = self.0.lock().unwrap();
        for r in req.into_inner().resource_spans {
            for s in r.scope_spans {
                spans.extend(s.spans);
            }
        }
        Ok(tonic::Response::new(Default::default()))
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn traces_reach_an_otlp_collector_as_one_trace_under_the_clients_parent() {
    use opentelemetry_proto::tonic::collector::trace::v1::trace_service_server::TraceServiceServer;
    let collector = Collector::default();
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let otlp = listener.local_addr().unwrap();
    let serving = collector.clone();
    tokio::spawn(async move {
        tonic::transport::Server::builder()
            .add_service(TraceServiceServer::new(serving))
            .serve_with_incoming(tokio_stream::wrappers::TcpListenerStream::new(listener))
            .await
    });

    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let store = tempfile::tempdir().unwrap();
    let mut child = tokio::process::Command::new(env!("CARGO_BIN_EXE_maip"))
        .arg("serve")
        .env_clear()
        .env("MAIP_HOST", "127.0.0.1")
        .env("MAIP_HTTP_PORT", "0")
        .env("MAIP_GRPC_PORT", "0")
        .env("MAIP_MODEL", root.join("models/maip-family"))
        .env("MAIP_MAPS", root.join("scenarios/intersection"))
        .env("MAIP_MAP_STORE", store.path())
        .env("MAIP_LOG_JSON", "true")
        .env("MAIP_OTLP_ENDPOINT", format!("http://{otlp}"))
        // The SDK's batch delay (5 s by default).
        .env("OTEL_BSP_SCHEDULE_DELAY", "100")
        .stderr(std::process::Stdio::piped())
        .kill_on_drop(true)
        .spawn()
        .unwrap();
    let mut log = crate::common::ServerLog::follow(&mut child);
    let (http_addr, grpc_addr) = log.listening().await;
    let http = common::http();
    for _ in 0..240 {
        let r = http.get(format!("http://{http_addr}/health")).send().await;
        if r.is_ok_and(|r| r.status() == 200) {
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(250)).await;
    }
    // The client's trace: this span id is the parent of the server's transport span.
    let (trace_id, parent_id) = ("4bf92f3577b34da6a3ce929d0e0e4736", "00f067aa0ba902b7");
    let r = http
        .post(format!("http://{http_addr}/v1/predict"))
        .header("traceparent", format!("00-{trace_id}-{parent_id}-01"))
        .json(&example())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    // gRPC too, in another trace.
    let grpc_trace = "0af7651916cd43dd8448eb211c80319c";
    let channel = tonic::transport::Endpoint::from_shared(format!("http://{grpc_addr}"))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut req = tonic::Request::new(example());
    req.metadata_mut().insert(
        "traceparent",
        format!("00-{grpc_trace}-b7ad6b7169203331-01")
            .parse()
            .unwrap(),
    );
    PredictorClient::new(channel).predict(req).await.unwrap();

    // Every stage arrives, in the client's trace, chained to the transport span. (No `queue`:
    // on the default host path a request runs its pass on its rasterising thread, not through
    // the model worker's queue.)
    let stages = ["validate", "features", "forward", "answer"];
    let mut spans = Vec::new();
    for _ in 0..100 {
        spans = collector.0.lock().unwrap().clone();
        let arrived = |t: &str| spans.iter().filter(|s| hex(&s.trace_id) == t).count();
        if arrived(trace_id) > stages.len() && arrived(grpc_trace) > stages.len() {
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    }
    for (trace, transport, remote) in [
        (trace_id, "http", parent_id),
        (grpc_trace, "grpc", "b7ad6b7169203331"),
    ] {
        let ours: Vec<_> = spans.iter().filter(|s| hex(&s.trace_id) == trace).collect();
        let top = ours
            .iter()
            .find(|s| s.name == transport)
            .unwrap_or_else(|| {
                panic!(
                    "no {transport} span in {:?}",
                    ours.iter().map(|s| &s.name).collect::<Vec<_>>()
                )
            });
        assert_eq!(
            hex(&top.parent_span_id),
            remote,
            "{transport}: the client's span is the parent"
        );
        for stage in stages {
            let s = ours
                .iter()
                .find(|s| s.name == stage)
                .unwrap_or_else(|| panic!("{transport}: no {stage} span"));
            assert_eq!(
                s.parent_span_id, top.span_id,
                "{transport}: {stage} under the request"
            );
            assert!(s.end_time_unix_nano >= s.start_time_unix_nano);
        }
    }
    drop(child);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn oversized_grpc_metadata_refuses_that_call_and_not_the_connection() {
    use http_body_util::BodyExt;
    let running = start(&settings()).await;
    // One HTTP/2 connection, driven by hand: tonic's channel would reconnect unseen.
    let tcp = tokio::net::TcpStream::connect(running.grpc_addr)
        .await
        .unwrap();
    let (mut send, conn) = hyper::client::conn::http2::handshake(
        hyper_util::rt::TokioExecutor::new(),
        hyper_util::rt::TokioIo::new(tcp),
    )
    .await
    .unwrap();
    let driven = tokio::spawn(conn);
    let call = |padding: Option<String>| {
        let mut b = hyper::Request::post(format!(
            "http://{}/maip.v1.Predictor/GetModelInfo",
            running.grpc_addr
        ))
        .header("content-type", "application/grpc")
        .header("te", "trailers");
        if let Some(p) = padding {
            b = b.header("x-padding", p);
        }
        // An empty message: no compression flag, length 0.
        b.body(http_body_util::Full::new(bytes::Bytes::from_static(
            &[0u8; 5],
        )))
        .unwrap()
    };
    // 100 KB of metadata: over the header limit, that call alone is refused.
    let refused = send.send_request(call(Some("a".repeat(100_000)))).await;
    if let Ok(r) = &refused {
        assert_ne!(r.status(), 200, "an oversized call is not served");
    }
    // The same connection goes on serving.
    for _ in 0..3 {
        let r = send
            .send_request(call(None))
            .await
            .unwrap_or_else(|e| panic!("the connection was torn down: {e:?}"));
        assert_eq!(r.status(), 200);
        let trailers = r.into_body().collect().await.unwrap();
        let status = trailers
            .trailers()
            .and_then(|t| t.get("grpc-status"))
            .cloned();
        assert_eq!(status.as_ref().map(|v| v.to_str().unwrap()), Some("0"));
    }
    assert!(!driven.is_finished(), "the connection is open");
    running.shutdown().await;
}
