use std::path::PathBuf;

use anyhow::Context;
use maip::dataset::format;
use maip::features::{FeatureBuilder, InputFrame, Normalizer, mask::mask};
use maip::infer::{Convolver, Sampler};
use maip::render::{grid, scene};
use maip::scenario::Scenario;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Episode base path (without .frames.ndjson.gz).
    #[arg(long, default_value = "data/default/test/seed-9001")]
    episode: PathBuf,
    /// Frame index within the episode (the current frame t).
    #[arg(long, default_value_t = 300)]
    frame: usize,
    /// Vehicle whose mask and X3 are drawn; default: the one attending to most cells.
    #[arg(long)]
    vehicle: Option<String>,
    /// Scenario directory; by default the one of the data set the episode lies in, else
    /// `scenarios/<the map the episode was recorded at>`. Another map's is refused.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Grid resolution, m per cell.
    #[arg(long, default_value_t = maip::map::DEFAULT_RESOLUTION)]
    resolution: f64,
    /// History T_h in frames.
    #[arg(long, default_value_t = maip::dataset::WindowSpec::DEFAULT.history)]
    history: usize,
    /// A trained model: also draw its K sampled futures of every vehicle (red; the recorded
    /// future white) at the frame and 1 s and 2 s later, as `predictions-<frame>.png` (Fig. 6).
    #[arg(long)]
    model: Option<PathBuf>,
    /// K: samples per vehicle for `--model`.
    #[arg(long, default_value_t = 20)]
    k: usize,
    /// Output directory for the PNG files.
    #[arg(long, default_value = "out/render")]
    out: PathBuf,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let episode = format::read_episode(&a.episode)?;
    // Drawn on another map, the episode's entities would fall off it or onto the wrong lanes.
    let scenario = super::data_map::scenario_of_episode(
        &a.episode,
        &episode.meta.scenario,
        a.scenario.as_deref(),
    )?;
    let (_, _, map) = maip::map::load(&scenario, a.resolution)?;
    // The rasters as the model reads them: a left-hand map and its scene mirrored
    // (docs/service.md, "Left-hand traffic"); `--model`'s futures are drawn in the map's frame.
    let layout = map.for_model();
    let frames: std::borrow::Cow<[maip::scene::Frame]> = match map.mirror_axis() {
        Some(axis) => episode
            .frames
            .iter()
            .take(a.frame + 1)
            .map(|f| f.mirrored(axis))
            .collect(),
        None => episode.frames.as_slice().into(),
    };
    let frame = frames
        .get(a.frame)
        .with_context(|| format!("the episode has {} frames", episode.frames.len()))?;
    let vehicle = match &a.vehicle {
        Some(id) => frame
            .vehicle(id)
            .with_context(|| format!("vehicle {id} is not in frame {}", a.frame))?,
        None => frame
            .vehicles
            .iter()
            .max_by_key(|v| {
                attended(layout, v, &frame.signals)
                    .iter()
                    .filter(|m| **m > 0.0)
                    .count()
            })
            .context("the frame has no vehicles")?,
    };
    // Exactly what the model is fed: the batch builder's X̂2 and X3 of the current slot.
    let builder = FeatureBuilder::new(layout, a.history, Normalizer::identity())?;
    let batch = builder.build(&frames[..=a.frame], &[vehicle.id.as_str()])?;
    let current = a.history - 1;
    let x2 = maip::features::dynamic::draw_x2(layout, frame);
    let m = attended(layout, vehicle, &frame.signals);
    // The same inputs in the vehicle's own frame (`maip train --input egocentric`): its
    // windows, centred on it with its heading up, X̂2 over the window's X1.
    let ego = builder
        .clone()
        .with_frame(InputFrame::Egocentric)
        .build(&frames[..=a.frame], &[vehicle.id.as_str()])?;
    let ego_x1 = ego
        .x1
        .as_ref()
        .expect("egocentric batches carry X1")
        .dense_plane(0);
    let everywhere = vec![1.0; layout.grid.len()];

    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let g = &layout.grid;
    let pictures = [
        ("x1.png", grid::static_map(g, &layout.x1)?),
        ("x2.png", grid::dynamic_map(g, &x2)?),
        (
            "x2_masked.png",
            grid::masked_map(g, &layout.x1, &batch.x2.dense_plane(current), &m)?,
        ),
        (
            "x3.png",
            grid::dynamic_map(g, &batch.x3.dense_plane(current))?,
        ),
        (
            "scene.png",
            scene::scene_view(layout, frame, Some(&vehicle.id))?,
        ),
        ("ego-x1.png", grid::static_map(g, &ego_x1)?),
        (
            "ego-x2_masked.png",
            grid::masked_map(g, &ego_x1, &ego.x2.dense_plane(current), &everywhere)?,
        ),
        (
            "ego-x3.png",
            grid::dynamic_map(g, &ego.x3.dense_plane(current))?,
        ),
    ];
    for (name, canvas) in &pictures {
        canvas.save(&a.out.join(name))?;
    }
    tracing::info!(
        out = %a.out.display(),
        frame = a.frame,
        time = frame.time,
        vehicle = %vehicle.id,
        "wrote x1.png, x2.png, x2_masked.png, x3.png, scene.png and the egocentric ego-x1.png, ego-x2_masked.png, ego-x3.png"
    );
    if let Some(dir) = &a.model {
        predictions(&a, dir, &scenario, &episode.frames)?;
    }
    Ok(())
}

/// Fig. 6: every vehicle's K sampled futures at three successive times.
fn predictions(
    a: &Args,
    dir: &std::path::Path,
    scenario: &Scenario,
    frames: &[maip::scene::Frame],
) -> anyhow::Result<()> {
    #[allow(deprecated)] // NdArray is the service's CPU backend
    let device = burn::tensor::Device::ndarray();
    let art = maip::model::Artifact::load(dir, &device)?;
    let (_, _, layout) = maip::map::load(scenario, art.meta.model.resolution_m)?;
    let fb = art.feature_builder(&layout)?;
    let st = art.model.static_features(fb.x1_tensor(&device));
    let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(1);
    let horizon = art.meta.model.horizon;
    for t in [a.frame, a.frame + 5, a.frame + 10] {
        let Some(frame) = frames.get(t) else { break };
        let ids: Vec<&str> = frame
            .vehicles
            .iter()
            .filter(|v| !v.flagged)
            .map(|v| v.id.as_str())
            .collect();
        let mut futures = Vec::new();
        if !ids.is_empty() {
            let p = Sampler::new(&art, Convolver::Device).sample(
                &st,
                fb.build(&frames[..=t], &ids)?,
                a.k,
                &mut rng,
                &device,
            );
            for (b, id) in ids.iter().enumerate() {
                let v = frame.vehicle(id).expect("listed from this frame");
                let lines = (0..p.samples)
                    .map(|j| {
                        maip::infer::trajectory::integrate(v.x, v.y, p.speed(b, j), p.yaw(b, j))
                            .into_iter()
                            .map(|(x, y)| [x, y])
                            .collect()
                    })
                    .collect();
                futures.push((id.to_string(), lines));
            }
        }
        let canvas = scene::predictions_view(&layout, frames, t, &futures, horizon)?;
        let name = format!("predictions-{t}.png");
        canvas.save(&a.out.join(&name))?;
        tracing::info!(file = %name, vehicles = ids.len(), "wrote");
    }
    Ok(())
}

fn attended(
    layout: &maip::map::Layout,
    v: &maip::scene::Vehicle,
    signals: &std::collections::BTreeMap<String, maip::scene::SignalColour>,
) -> Vec<f32> {
    mask(
        layout,
        v,
        layout.locate(v.x, v.y, v.yaw),
        &layout.colours(signals),
    )
}
