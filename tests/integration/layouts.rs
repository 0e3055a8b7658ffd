//! The answer's layouts: the PACKED arrays carry the POINTS answer's numbers (to f32 and the
//! points' rounding), over gRPC, HTTP and the stream, and what the options leave out is left out.

use crate::serve::{busiest, grpc, post, scene, settings, start};

use maip_api::futures::Futures;
use maip_api::v1 as pb;
use pb::predict_stream_response::Outcome;

fn with(
    mut req: pb::PredictRequest,
    f: impl FnOnce(&mut pb::PredictOptions),
) -> pb::PredictRequest {
    f(req.options.get_or_insert_default());
    req
}

fn packed(o: &mut pb::PredictOptions) {
    o.layout = pb::AnswerLayout::Packed as i32;
}

/// The points round to 0.1 mm (/s) and 1e-5 rad; a float of a displacement under 100 m is
/// within 4 µm, of a speed or yaw within 1e-6.
const TOLERANCE: f64 = 1e-4;

fn close(what: &str, a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= TOLERANCE, "{what}[{i}]: {x} against {y}");
    }
}

fn same_futures(id: &str, points: &Futures, packed: &Futures) {
    assert_eq!(
        (points.samples, points.steps, points.dt),
        (packed.samples, packed.steps, packed.dt),
        "{id}"
    );
    close(&format!("{id} speed"), &points.speed, &packed.speed);
    close(&format!("{id} x"), &points.x, &packed.x);
    close(&format!("{id} y"), &points.y, &packed.y);
    // Yaw in (−π, π]: compared on the circle, where rounding may cross the seam.
    let turned: Vec<f64> = points
        .yaw
        .iter()
        .zip(&packed.yaw)
        .map(|(a, b)| maip::scene::wrap_angle(a - b))
        .collect();
    close(&format!("{id} yaw"), &turned, &vec![0.0; turned.len()]);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_packed_answer_carries_the_points_numbers_over_grpc_http_and_the_stream() {
    let running = start(&settings()).await;
    let req = scene(busiest(), Some(7));
    let mut client = grpc(&running).await;
    let points = client.predict(req.clone()).await.unwrap().into_inner();
    let packed_req = with(req.clone(), packed);
    let g = client
        .predict(packed_req.clone())
        .await
        .unwrap()
        .into_inner();
    let res = post(&running, &packed_req).await;
    assert_eq!(res.status().as_u16(), 200);
    let h: pb::PredictResponse = res.json().await.unwrap();
    assert!(points.vehicles.len() >= 5, "{}", points.vehicles.len());
    assert_eq!(g.vehicles.len(), points.vehicles.len());
    for (p, q) in points.vehicles.iter().zip(&g.vehicles) {
        assert_eq!(p.vehicle_id, q.vehicle_id);
        assert_eq!(p.history_frames, q.history_frames);
        assert!(p.packed.is_none() && q.samples.is_empty() && q.stats.is_empty());
        let arrays = q.packed.as_ref().expect("a packed answer");
        assert_eq!((arrays.samples, arrays.steps), (20, 15));
        assert_eq!(arrays.speed.len(), 20 * 15);
        same_futures(&p.vehicle_id, &p.futures(), &q.futures());
        let (a, b) = (p.step_stats(), q.step_stats());
        assert_eq!(a.len(), 15);
        for (s, t) in a.iter().zip(&b) {
            assert_eq!(s.t, t.t);
            close(
                &format!("{} stats", p.vehicle_id),
                &[s.speed_mean, s.speed_std, s.yaw_std],
                &[t.speed_mean, t.speed_std, t.yaw_std],
            );
            let d = maip::scene::wrap_angle(s.yaw_mean - t.yaw_mean);
            assert!(d.abs() <= TOLERANCE, "{} yaw mean {d}", p.vehicle_id);
        }
    }
    // JSON carries the same floats as protobuf.
    let bare = |mut r: pb::PredictResponse| {
        r.timings = None;
        r
    };
    assert_eq!(bare(h), bare(g.clone()));

    // The stream takes the layout from its first message's options.
    let first = &packed_req;
    let messages: Vec<pb::PredictStreamRequest> = first
        .frames
        .iter()
        .enumerate()
        .map(|(i, f)| pb::PredictStreamRequest {
            map_id: if i == 0 {
                first.map_id.clone()
            } else {
                String::new()
            },
            frame: Some(f.clone()),
            options: (i == 0).then(|| first.options.clone().unwrap()),
        })
        .collect();
    let mut answers = client
        .predict_stream(tokio_stream::iter(messages))
        .await
        .unwrap()
        .into_inner();
    let mut last = None;
    while let Some(a) = answers.message().await.unwrap() {
        last = a.outcome;
    }
    let Some(Outcome::Prediction(s)) = last else {
        panic!("the last frame was not answered: {last:?}")
    };
    assert_eq!(bare(s), bare(g));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn what_the_options_leave_out_is_left_out() {
    let running = start(&settings()).await;
    let req = scene(busiest(), Some(3));
    let mut client = grpc(&running).await;
    let mut ask = async |f: fn(&mut pb::PredictOptions)| {
        let r = client
            .predict(with(req.clone(), f))
            .await
            .unwrap()
            .into_inner();
        r.vehicles.into_iter().next().unwrap()
    };
    let full = ask(packed).await;
    let full = full.packed.unwrap();

    let v = ask(|o| {
        packed(o);
        o.omit_positions = true;
    })
    .await
    .packed
    .unwrap();
    assert!(v.dx.is_empty() && v.dy.is_empty());
    assert_eq!((v.speed, v.yaw), (full.speed.clone(), full.yaw.clone()));
    assert_eq!(v.speed_mean, full.speed_mean);

    let v = ask(|o| {
        packed(o);
        o.omit_samples = true;
    })
    .await
    .packed
    .unwrap();
    assert!(v.speed.is_empty() && v.yaw.is_empty() && v.dx.is_empty());
    assert_eq!(
        (v.speed_mean, v.yaw_std),
        (full.speed_mean.clone(), full.yaw_std.clone())
    );

    let v = ask(|o| {
        packed(o);
        o.omit_stats = true;
    })
    .await
    .packed
    .unwrap();
    assert!(v.speed_mean.is_empty() && v.yaw_std.is_empty());
    assert_eq!((v.dx, v.speed), (full.dx.clone(), full.speed.clone()));

    // The points layout leaves out its messages.
    let v = ask(|o| o.omit_stats = true).await;
    assert!(v.stats.is_empty() && v.samples.len() == 20 && v.packed.is_none());
    let v = ask(|o| o.omit_samples = true).await;
    assert!(v.samples.is_empty() && v.stats.len() == 15);
}

/// The packed answer is the smaller: measured on the wire, for the README's claim.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_packed_answer_is_a_third_of_the_points_bytes() {
    use prost::Message;
    let running = start(&settings()).await;
    let req = scene(busiest(), Some(5));
    let mut client = grpc(&running).await;
    let size = async |r: pb::PredictRequest,
                      client: &mut pb::predictor_client::PredictorClient<
        tonic::transport::Channel,
    >| { client.predict(r).await.unwrap().into_inner().encoded_len() as f64 };
    let points = size(req.clone(), &mut client).await;
    let packed_bytes = size(with(req.clone(), packed), &mut client).await;
    let bare = size(
        with(req, |o| {
            packed(o);
            o.omit_positions = true;
        }),
        &mut client,
    )
    .await;
    assert!(
        packed_bytes < 0.4 * points,
        "{packed_bytes} against {points}"
    );
    assert!(bare < 0.22 * points, "{bare} against {points}");
}
