//! The shipped model's answer to the example scene, pinned. `docs/examples/scene.json` (seed
//! 42, K = 3) through the engine `maip serve` starts by default must give the trajectories
//! committed in `tests/golden/scene-answer.json`, to 1e-3 (m, m/s, rad: above the float
//! rounding of another CPU's kernels, far below any change of the model's inputs). The other
//! model tests compare the system with itself (server against offline pipeline, batched
//! against alone); this one fails when a feature (X1–X4, the mask), the network, the noise or
//! the decoding drifts.
//!
//! Refresh it on purpose — a new shipped model, a deliberate change of the features — with
//! `MAIP_WRITE_GOLDEN=1 cargo test --test integration golden::`, and commit the file with the
//! change that moved it.

use std::path::Path;
use std::time::Duration;

use maip::serve::{Engine, Settings, maps::MapRegistry};
use maip_api::v1 as pb;

const TOLERANCE: f64 = 1e-3;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

async fn answer() -> pb::PredictResponse {
    let s = Settings::local(root());
    let device = s.backend.device().unwrap();
    let artifact = maip::model::Artifact::load(&s.model, &device).unwrap();
    let maps = MapRegistry::load(&s.maps, &artifact.meta).unwrap();
    let engine = Engine::start(artifact, device, maps, s.engine()).unwrap();
    assert!(engine.wait_ready(Duration::from_secs(60)).await);
    let text = std::fs::read_to_string(root().join("docs/examples/scene.json")).unwrap();
    let req: pb::PredictRequest = serde_json::from_str(&text).unwrap();
    assert!(
        req.options.as_ref().and_then(|o| o.seed).is_some(),
        "the example scene carries a seed"
    );
    let mut a = engine.predict(req, None).await.unwrap();
    a.timings = Some(pb::Timings::default());
    a
}

/// Every number of `got` within [`TOLERANCE`] of `want`'s, everything else equal; the first
/// difference, named by its place, otherwise.
fn compare(got: &pb::PredictResponse, want: &pb::PredictResponse) -> Result<(), String> {
    let close = |what: String, a: f64, b: f64| {
        if (a - b).abs() <= TOLERANCE {
            Ok(())
        } else {
            Err(format!("{what}: {a} against the pinned {b}"))
        }
    };
    if (&got.map_id, &got.model_version, got.timestamp)
        != (&want.map_id, &want.model_version, want.timestamp)
    {
        return Err(format!(
            "map {:?}, model {:?}, t {} against the pinned {:?}, {:?}, {}",
            got.map_id,
            got.model_version,
            got.timestamp,
            want.map_id,
            want.model_version,
            want.timestamp
        ));
    }
    let ids = |r: &pb::PredictResponse| {
        r.vehicles
            .iter()
            .map(|v| v.vehicle_id.clone())
            .collect::<Vec<_>>()
    };
    if ids(got) != ids(want) {
        return Err(format!(
            "vehicles {:?} against the pinned {:?}",
            ids(got),
            ids(want)
        ));
    }
    for (g, w) in got.vehicles.iter().zip(&want.vehicles) {
        let id = &g.vehicle_id;
        if g.history_frames != w.history_frames
            || g.samples.len() != w.samples.len()
            || g.stats.len() != w.stats.len()
        {
            return Err(format!("{id}: history, samples or steps differ"));
        }
        for (k, (gs, ws)) in g.samples.iter().zip(&w.samples).enumerate() {
            if gs.points.len() != ws.points.len() {
                return Err(format!(
                    "{id} sample {k}: {} points against {}",
                    gs.points.len(),
                    ws.points.len()
                ));
            }
            for (i, (a, b)) in gs.points.iter().zip(&ws.points).enumerate() {
                let at = |f: &str| format!("{id} sample {k} point {i} {f}");
                close(at("t"), a.t, b.t)?;
                close(at("speed"), a.speed, b.speed)?;
                close(at("yaw"), a.yaw, b.yaw)?;
                close(at("x"), a.x, b.x)?;
                close(at("y"), a.y, b.y)?;
            }
        }
        for (i, (a, b)) in g.stats.iter().zip(&w.stats).enumerate() {
            let at = |f: &str| format!("{id} step {i} {f}");
            close(at("speedMean"), a.speed_mean, b.speed_mean)?;
            close(at("speedStd"), a.speed_std, b.speed_std)?;
            close(at("yawMean"), a.yaw_mean, b.yaw_mean)?;
            close(at("yawStd"), a.yaw_std, b.yaw_std)?;
        }
    }
    Ok(())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_shipped_model_answers_the_example_scene_as_pinned() {
    let path = root().join("tests/golden/scene-answer.json");
    let got = answer().await;
    if std::env::var_os("MAIP_WRITE_GOLDEN").is_some() {
        std::fs::write(&path, serde_json::to_string_pretty(&got).unwrap() + "\n").unwrap();
    }
    let want: pb::PredictResponse = serde_json::from_str(
        &std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}; MAIP_WRITE_GOLDEN=1 writes it", path.display())),
    )
    .unwrap();
    assert_eq!(got.vehicles.len(), 7);
    assert!(
        got.vehicles
            .iter()
            .all(|v| v.samples.iter().all(|s| s.points.len() == 15))
    );
    if let Err(e) = compare(&got, &want) {
        panic!(
            "the example scene's answer moved — {e}. If the change is meant (a new model, new \
             features), refresh it: MAIP_WRITE_GOLDEN=1 cargo test --test integration golden::"
        );
    }
}

#[test]
fn a_difference_beyond_the_tolerance_is_found_and_named() {
    let point = |x: f64| pb::TrajectoryPoint {
        t: 0.2,
        speed: 1.0,
        yaw: 0.5,
        x,
        y: 2.0,
    };
    let answer = |x: f64| pb::PredictResponse {
        map_id: "m".into(),
        model_version: "v".into(),
        timestamp: 1.0,
        vehicles: vec![pb::VehiclePrediction {
            vehicle_id: "a".into(),
            samples: vec![pb::Trajectory {
                points: vec![point(1.0), point(x)],
            }],
            history_frames: 10,
            ..Default::default()
        }],
        timings: Some(pb::Timings::default()),
        ..Default::default()
    };
    assert_eq!(
        compare(&answer(3.0), &answer(3.0 + 0.5 * TOLERANCE)),
        Ok(())
    );
    let e = compare(&answer(3.0), &answer(3.0 + 2.0 * TOLERANCE)).unwrap_err();
    assert!(e.starts_with("a sample 0 point 1 x"), "{e}");
}

/// The wire format itself: the pinned answer, written by the hand-written JSON types this
/// service had before its wire layer was generated (pbjson), reads and writes back byte for
/// byte — same keys, order, number formatting — so that clients see no change.
#[test]
fn the_pinned_answer_reads_and_writes_back_byte_for_byte() {
    let path = root().join("tests/golden/scene-answer.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let parsed: pb::PredictResponse = serde_json::from_str(&text).unwrap();
    assert_eq!(serde_json::to_string_pretty(&parsed).unwrap() + "\n", text);
}
