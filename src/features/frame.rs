//! Tests that the features, and so the predictions, do not depend on the map's frame: the same
//! junction and scene in a city's coordinates (moved by hundreds of metres or kilometres) give
//! the same inputs and, through the shipped model, the same futures; and that egocentric input
//! hardly changes when map and scene are also rotated, where allocentric input changes.

#[cfg(test)]
mod tests {
    use std::path::Path;

    use rand::SeedableRng;

    use crate::features::FeatureBuilder;
    use crate::map::Motion;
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

    /// `name`'s map (`a`, as [`layout`] gives it) turned by `angle` rad about its junction and
    /// moved by `shift`, with the motion.
    fn turned(name: &str, a: &Layout, angle: f64, shift: [f64; 2]) -> (Motion, Layout) {
        let motion = Motion {
            angle,
            centre: a.centre(),
            shift,
        };
        let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name);
        let s = crate::scenario::Scenario::load(&dir).unwrap();
        let (_, _, b) = crate::map::load_moved(&s, 1.0, Some(motion)).unwrap();
        (motion, b)
    }

    /// The share of two planes' non-zero cells they have in common (|A ∩ B| / |A ∪ B|).
    fn overlap(a: &crate::features::SparseRasters, b: &crate::features::SparseRasters) -> f64 {
        let (mut common, mut union) = (0usize, 0usize);
        for p in 0..a.planes() {
            let x: std::collections::HashSet<u32> = a.plane(p).0.iter().copied().collect();
            let y: std::collections::HashSet<u32> = b.plane(p).0.iter().copied().collect();
            common += x.intersection(&y).count();
            union += x.union(&y).count();
        }
        common as f64 / union.max(1) as f64
    }

    /// A map and its scene rotated about the junction (and moved): egocentric X4 is the same
    /// to float rounding, and its rasters share almost all their cells — what differs is the
    /// map grid's quantisation and the corners of the axis-aligned area of interest, which a
    /// rotation moves in and out; allocentric rasters share far fewer.
    #[test]
    fn egocentric_input_hardly_changes_when_the_map_is_rotated() {
        use crate::features::InputFrame;
        for (name, deg) in [
            ("intersection", 37.0),
            ("skewed", -110.0),
            ("five-arm", 90.0),
        ] {
            let (a, groups) = layout(name, [0.0, 0.0]);
            let (motion, b) = turned(name, &a, f64::to_radians(deg), [500.0, -250.0]);
            let (frames, ids) = scene(&a, &groups);
            let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
            let mut turned = frames.clone();
            motion.frames(&mut turned);
            let norm = crate::features::Normalizer::identity();
            let build = |l, frames: &[Frame], frame| {
                FeatureBuilder::new(l, 10, norm.clone())
                    .unwrap()
                    .with_frame(frame)
                    .build(frames, &ids)
                    .unwrap()
            };
            let (ea, eb) = (
                build(&a, &frames, InputFrame::Egocentric),
                build(&b, &turned, InputFrame::Egocentric),
            );
            for (p, q) in ea.x4.iter().zip(&eb.x4) {
                assert!((p - q).abs() < 1e-3, "{name}: egocentric X4 {p} vs {q}");
            }
            let (x1, x2, x3) = (
                overlap(ea.x1.as_ref().unwrap(), eb.x1.as_ref().unwrap()),
                overlap(&ea.x2, &eb.x2),
                overlap(&ea.x3, &eb.x3),
            );
            let (aa, ab) = (
                build(&a, &frames, InputFrame::Allocentric),
                build(&b, &turned, InputFrame::Allocentric),
            );
            let (a2, a3) = (overlap(&aa.x2, &ab.x2), overlap(&aa.x3, &ab.x3));
            tracing::info!(name, deg, x1, x2, x3, a2, a3, "cells in common");
            assert!(
                x1 > 0.8 && x2 > 0.5 && x3 > 0.5,
                "{name} turned {deg}°: egocentric cells in common X1 {x1:.3}, X̂2 {x2:.3}, X3 {x3:.3}"
            );
            assert!(
                a2 < 0.5 * x2 && a3 < 0.5 * x3,
                "{name} turned {deg}°: allocentric X̂2 {a2:.3}, X3 {a3:.3} against egocentric {x2:.3}, {x3:.3}"
            );
        }
    }

    /// Turned a quarter about the junction (the grid's centre, so map cells go to map cells)
    /// and moved, a map and its scene give a model of egocentric input the same speeds and
    /// the same yaws turned a quarter; a model of allocentric input, the same weights
    /// otherwise, gives others. Untrained weights (seeded): the property is the input's.
    #[test]
    fn egocentric_predictions_turn_with_the_map() {
        use crate::features::{InputFrame, Normalizer, TargetScale};
        use crate::infer::{Convolver, FromRng, Sampler};
        use crate::model::ModelConfig;
        #[allow(deprecated)]
        let device = burn::tensor::Device::ndarray();
        let (a, groups) = layout("intersection", [0.0, 0.0]);
        let (motion, b) = turned(
            "intersection",
            &a,
            std::f64::consts::FRAC_PI_2,
            [300.0, 200.0],
        );
        let (frames, ids) = scene(&a, &groups);
        let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
        let mut turned = frames.clone();
        motion.frames(&mut turned);
        let norm = Normalizer::identity();
        let mut worst = [0f32; 2];
        for (frame, seed) in [(InputFrame::Egocentric, 3), (InputFrame::Allocentric, 3)] {
            let config = ModelConfig::new()
                .with_horizon(15)
                .with_input_frame(Some(frame));
            let model = config.init_seeded(&device, seed);
            let branches = std::sync::Arc::new(
                model
                    .sparse_branches(100, frame == InputFrame::Egocentric)
                    .unwrap(),
            );
            let sampler = Sampler {
                model: &model,
                normalizer: &norm,
                scales: &[TargetScale::IDENTITY],
                horizon: 15,
                convolver: Convolver::Host(branches),
                model_frame: frame,
                max_curvature: None,
            };
            let predict = |l, frames: &[Frame]| {
                let fb = FeatureBuilder::new(l, 10, norm.clone())
                    .unwrap()
                    .with_frame(frame);
                let st = model.static_features(fb.x1_tensor(&device));
                let mut rng = rand::rngs::StdRng::seed_from_u64(11);
                let batch = fb.build(frames, &ids).unwrap();
                sampler.sample_with(&st, batch, 3, &mut FromRng::new(&mut rng), &device)
            };
            let (p, q) = (predict(&a, &frames), predict(&b, &turned));
            let i = usize::from(frame == InputFrame::Allocentric);
            for (u, v) in p.speed.iter().zip(&q.speed) {
                worst[i] = worst[i].max((u - v).abs());
            }
            for (u, v) in p.yaw.iter().zip(&q.yaw) {
                let d = crate::scene::wrap_angle(f64::from(v - u) - motion.angle) as f32;
                worst[i] = worst[i].max(d.abs());
            }
        }
        assert!(
            worst[0] < 1e-3,
            "egocentric: futures differ by up to {}",
            worst[0]
        );
        assert!(
            worst[1] > 1e-2,
            "allocentric: futures differ by only {}",
            worst[1]
        );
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
            // The shipped model's inputs, in its frame.
            let fa = art.feature_builder(&a).unwrap();
            let fb = art.feature_builder(&b).unwrap();
            let ba = fa.build(&frames, &ids).unwrap();
            let bb = fb.build(&moved(&frames, shift), &ids).unwrap();
            assert_eq!(ba.x1, bb.x1, "{name}: X1 windows");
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

    /// A left-hand map is read as its right-hand mirror image: a map mirrored about its
    /// junction's x (a left-hand junction, turns swapped) and its scene mirrored give the
    /// unmirrored map's inputs and, through the shipped model, its speeds and its headings
    /// mirrored (θ → π − θ).
    #[test]
    fn a_left_hand_map_and_its_scene_read_as_their_mirror_image() {
        #[allow(deprecated)]
        let device = burn::tensor::Device::ndarray();
        let art = Artifact::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("models/maip-family"),
            &device,
        )
        .unwrap();
        let sampler = crate::infer::Sampler::new(&art, crate::infer::Convolver::host(&art));
        for (name, shift) in [("intersection", [0.0, 0.0]), ("skewed", [391_779.25, 0.0])] {
            let crate::map::mirror_tests::Pair {
                axis,
                right: (groups, a),
                left: (left_groups, b),
            } = crate::map::mirror_tests::pair(name, shift);
            assert!(b.left_hand() && !a.left_hand());
            assert_eq!(b.mirror_axis(), Some(axis));
            // As many groups (named by the left-hand net's own turns, so a left there is the
            // mirror's right); the left-hand map's own X1 is another.
            assert_eq!(groups.ids().count(), left_groups.ids().count(), "{name}");
            assert_eq!(b.for_model().x1, a.x1, "{name}: the X1 the model reads");
            assert_ne!(b.x1, a.x1, "{name}: the left-hand map's own X1");
            let (frames, ids) = scene(&a, &groups);
            let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
            // Colours by the left-hand map's group names (the same links' groups).
            let rename: std::collections::BTreeMap<&str, &str> = (0..1024)
                .filter_map(|i| Some((groups.group_of_link(i)?, left_groups.group_of_link(i)?)))
                .collect();
            let mirrored: Vec<Frame> = frames
                .iter()
                .map(|f| {
                    let mut m = f.mirrored(axis);
                    m.signals = f
                        .signals
                        .iter()
                        .map(|(g, c)| (rename[g.as_str()].to_owned(), *c))
                        .collect();
                    m
                })
                .collect();
            let fa = art.feature_builder(&a).unwrap();
            let fb = art.feature_builder(&b).unwrap();
            let ba = fa.build(&frames, &ids).unwrap();
            let bb = fb.build(&mirrored, &ids).unwrap();
            assert_eq!(ba.x2, bb.x2, "{name}: X̂2");
            assert_eq!(ba.x3, bb.x3, "{name}: X3");
            for (p, q) in ba.x4.iter().zip(&bb.x4) {
                assert!((p - q).abs() < 1e-4, "{name}: X4 {p} vs {q}");
            }
            assert!(bb.mirrored.iter().all(|m| *m) && ba.mirrored.iter().all(|m| !*m));
            let st = |fb: &FeatureBuilder<'_>| art.model.static_features(fb.x1_tensor(&device));
            let rng = || rand::rngs::StdRng::seed_from_u64(7);
            let pa = sampler.sample(&st(&fa), ba, 4, &mut rng(), &device);
            let pb = sampler.sample(&st(&fb), bb, 4, &mut rng(), &device);
            for (p, q) in pa.speed.iter().zip(&pb.speed) {
                assert!((p - q).abs() < 1e-4, "{name}: speed {p} vs {q}");
            }
            for (p, q) in pa.yaw.iter().zip(&pb.yaw) {
                let back = crate::scene::mirrored_yaw(f64::from(*q));
                let d = crate::scene::wrap_angle(back - f64::from(*p));
                assert!(d.abs() < 1e-4, "{name}: yaw {p} vs {q} mirrored");
            }
        }
    }
}
