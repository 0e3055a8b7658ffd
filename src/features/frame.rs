//! Tests that the features, and so the predictions, do not depend on the map's frame: the same
//! junction and scene in a city's coordinates (moved by hundreds of metres or kilometres) give
//! the same inputs and, through the shipped model, the same futures.

#[cfg(test)]
mod tests {
    use std::path::Path;

    use rand::SeedableRng;

    use crate::features::FeatureBuilder;
    use crate::map::layout::{Layout, Role, Strip};
    use crate::map::{Net, SignalGroups};
    use crate::model::Artifact;
    use crate::scene::{Frame, Pedestrian, SignalColour, Vehicle};

    fn layout(name: &str, shift: [f64; 2]) -> (Layout, SignalGroups) {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name);
        let s = crate::scenario::Scenario::load(&dir).unwrap();
        let mut net = Net::from_file(&s.net).unwrap();
        net.translate(shift[0], shift[1]);
        let groups = SignalGroups::new(&net, &s.junction, &s.signal_groups).unwrap();
        let l = Layout::new(
            &s.id,
            &net,
            &s.junction,
            &groups,
            2.0 * s.aoi_half_size_m,
            1.0,
        );
        (l.unwrap(), groups)
    }

    /// Ten frames: a vehicle driving down each incoming lane (1 m a frame, from 30 m before
    /// its end) and a pedestrian walking along each crosswalk; groups alternate in colour.
    fn scene(l: &Layout, groups: &SignalGroups) -> (Vec<Frame>, Vec<String>) {
        let lanes: Vec<&Strip> = l
            .lanes
            .iter()
            .filter(|x| matches!(x.role, Role::Incoming { .. }))
            .map(|x| &x.strip)
            .collect();
        let point = |line: &[[f64; 2]], back: f64| {
            let (end, before) = (line[line.len() - 1], line[line.len() - 2]);
            let h = (end[1] - before[1]).atan2(end[0] - before[0]);
            ([end[0] - back * h.cos(), end[1] - back * h.sin()], h)
        };
        let frames = (0..10)
            .map(|t| Frame {
                step: t,
                time: f64::from(t) * 0.2,
                vehicles: lanes
                    .iter()
                    .enumerate()
                    .map(|(i, id)| {
                        let ([x, y], yaw) = point(&id.line, 30.0 - f64::from(t));
                        Vehicle {
                            id: format!("v{i}"),
                            x,
                            y,
                            yaw,
                            speed: 5.0,
                            accel: 0.3,
                            length: 4.5,
                            width: 1.8,
                            ..crate::dataset::windows::tests::vehicle("")
                        }
                    })
                    .collect(),
                pedestrians: l
                    .crosswalks
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        let cw = &c.strip;
                        let ([x, y], _) = point(&cw.line, 2.0 + 0.3 * f64::from(t));
                        Pedestrian {
                            id: format!("p{i}"),
                            x,
                            y,
                            edge: String::new(),
                        }
                    })
                    .collect(),
                signals: groups
                    .ids()
                    .enumerate()
                    .map(|(i, g)| {
                        let c = [SignalColour::Green, SignalColour::Red, SignalColour::Yellow];
                        (g.to_owned(), c[i % 3])
                    })
                    .collect(),
            })
            .collect();
        let ids = (0..lanes.len()).map(|i| format!("v{i}")).collect();
        (frames, ids)
    }

    fn moved(frames: &[Frame], [dx, dy]: [f64; 2]) -> Vec<Frame> {
        let mut f = frames.to_vec();
        for fr in &mut f {
            for v in &mut fr.vehicles {
                (v.x, v.y) = (v.x + dx, v.y + dy);
            }
            for p in &mut fr.pedestrians {
                (p.x, p.y) = (p.x + dx, p.y + dy);
            }
        }
        f
    }

    #[test]
    fn a_map_and_its_scene_moved_together_give_the_same_predictions() {
        #[allow(deprecated)]
        let device = burn::tensor::Device::ndarray();
        let art = Artifact::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("models/maip-family"),
            &device,
        )
        .unwrap();
        let sampler = crate::infer::Sampler::new(&art, crate::infer::Convolver::host(&art));
        let history = art.meta.model.history;
        // The far-origin map moved back to the origin, the others out to a city's frame.
        for (name, shift) in [
            ("intersection", [500.0, -500.0]),
            ("skewed", [-500.0, 500.0]),
            ("side-road", [3217.5, 1250.25]),
            ("far-origin", [-5240.0, 3170.0]),
        ] {
            let (a, groups) = layout(name, [0.0, 0.0]);
            let (b, _) = layout(name, shift);
            assert_eq!(a.x1, b.x1, "{name}: X1");
            let (frames, ids) = scene(&a, &groups);
            let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
            let fa = FeatureBuilder::new(&a, history, art.meta.normalizer.clone()).unwrap();
            let fb = FeatureBuilder::new(&b, history, art.meta.normalizer.clone()).unwrap();
            let ba = fa.build(&frames, &ids).unwrap();
            let bb = fb.build(&moved(&frames, shift), &ids).unwrap();
            assert_eq!(ba.x2, bb.x2, "{name}: X̂2");
            assert_eq!(ba.x3, bb.x3, "{name}: X3");
            for (p, q) in ba.x4.iter().zip(&bb.x4) {
                assert!((p - q).abs() < 1e-4, "{name}: X4 {p} vs {q}");
            }
            // Through the shipped model, with the same noise.
            let st = |fb: &FeatureBuilder<'_>| art.model.static_features(fb.x1_tensor(&device));
            let rng = || rand::rngs::StdRng::seed_from_u64(7);
            let pa = sampler.sample(&st(&fa), ba, 4, &mut rng(), &device);
            let pb = sampler.sample(&st(&fb), bb, 4, &mut rng(), &device);
            for (p, q) in pa
                .speed
                .iter()
                .chain(&pa.yaw)
                .zip(pb.speed.iter().chain(&pb.yaw))
            {
                assert!((p - q).abs() < 1e-4, "{name}: prediction {p} vs {q}");
            }
        }
    }
}
