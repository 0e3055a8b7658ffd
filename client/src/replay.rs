//! `maip-client replay`: streams a recorded episode through `PredictStream` at 5 Hz, as a
//! vehicle would, and draws the answers: the scene with every vehicle's K sampled futures in
//! red and, from the recording, what it actually did in white (the paper's Fig. 6 style).

use std::path::{Path, PathBuf};
use std::time::Duration;

use maip::map::Layout;
use maip::render::scene::{Futures, predictions_view};
use maip::scene::Episode;
use tokio::time::{Instant, sleep_until};

use crate::{GrpcClient, api};

#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    #[error(transparent)]
    Client(#[from] crate::Error),
    #[error("drawing frame {frame}: {message}")]
    Render { frame: usize, message: String },
    #[error("frames {from}..{to} are outside the episode's {len}")]
    Range { from: usize, to: usize, len: usize },
    #[error("the server answered {answered} of {sent} frames")]
    Short { sent: usize, answered: usize },
}

#[derive(Debug, Clone)]
pub struct ReplayConfig {
    pub from: usize,
    pub frames: usize,
    /// Frames per second sent (5: real time); 0 sends each frame once the last is answered.
    pub rate_hz: f64,
    pub options: api::PredictOptions,
    /// A picture every this many frames (0: none).
    pub every: usize,
    pub out: PathBuf,
}

#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct ReplaySummary {
    pub frames: usize,
    pub pictures: Vec<PathBuf>,
    /// Per frame, the server's total time, ms.
    pub server_ms: Vec<f64>,
    pub vehicles: usize,
}

pub async fn replay(
    client: &GrpcClient,
    map_id: &str,
    layout: &Layout,
    ep: &Episode,
    cfg: &ReplayConfig,
) -> Result<ReplaySummary, ReplayError> {
    let to = cfg.from + cfg.frames;
    if cfg.frames == 0 || to > ep.frames.len() {
        return Err(ReplayError::Range {
            from: cfg.from,
            to,
            len: ep.frames.len(),
        });
    }
    if cfg.every > 0 {
        std::fs::create_dir_all(&cfg.out).map_err(|e| ReplayError::Render {
            frame: cfg.from,
            message: format!("{}: {e}", cfg.out.display()),
        })?;
    }
    let (mut tx, mut rx) = client.open_stream(map_id, &cfg.options).await?;
    let period = (cfg.rate_hz > 0.0).then(|| Duration::from_secs_f64(1.0 / cfg.rate_hz));
    let start = Instant::now();
    let mut summary = ReplaySummary::default();
    for (i, t) in (cfg.from..to).enumerate() {
        if let Some(p) = period {
            sleep_until(start + p.mul_f64(i as f64)).await;
        }
        tx.send(&ep.frames[t].to_wire()).await?;
        let Some(answer) = rx.next().await else {
            return Err(ReplayError::Short {
                sent: i + 1,
                answered: i,
            });
        };
        let (_, prediction) = answer?;
        summary
            .server_ms
            .push(prediction.timings.as_ref().map_or(0.0, |t| t.total_ms));
        summary.vehicles += prediction.vehicles.len();
        summary.frames += 1;
        if cfg.every > 0 && i % cfg.every == 0 {
            let path = cfg.out.join(format!("frame-{t:05}.png"));
            draw(layout, ep, t, &prediction, &path)
                .map_err(|message| ReplayError::Render { frame: t, message })?;
            summary.pictures.push(path);
        }
    }
    Ok(summary)
}

/// The scene at frame `t`, each vehicle's sampled futures (red) and its recorded one (white).
pub fn draw(
    layout: &Layout,
    ep: &Episode,
    t: usize,
    p: &api::PredictResponse,
    path: &Path,
) -> Result<(), String> {
    // Either layout.
    let mut steps = 0;
    let futures: Vec<Futures> = p
        .vehicles
        .iter()
        .map(|v| {
            let f = v.futures();
            steps = f.steps;
            let lines = (0..f.samples)
                .map(|k| {
                    let (x, y) = (f.sample(&f.x, k), f.sample(&f.y, k));
                    x.iter().zip(y).map(|(&x, &y)| [x, y]).collect()
                })
                .collect();
            (v.vehicle_id.clone(), lines)
        })
        .collect();
    let canvas =
        predictions_view(layout, &ep.frames, t, &futures, steps).map_err(|e| e.to_string())?;
    canvas.save(path).map_err(|e| e.to_string())
}
