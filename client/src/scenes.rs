//! Scenes for the harness and the CLI, cut from recorded episodes (`maip simulate` output):
//! every window of T_h consecutive frames whose last frame has about the wanted number of
//! vehicles, as a `PredictRequest`.

use std::path::Path;

use maip::dataset::format::read_episode;
use maip::scene::Episode;
use maip_api::v1 as api;

#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("reading episode {path}: {message}")]
    Episode { path: String, message: String },
    #[error(
        "no window of {history} frames in {path} has {want} ± {tolerance} vehicles (the busiest has {max})"
    )]
    NoneAtDensity {
        path: String,
        history: usize,
        want: usize,
        tolerance: usize,
        max: usize,
    },
    #[error("reading {path}: {message}")]
    File { path: String, message: String },
}

pub fn episode(base: &Path) -> Result<Episode, SceneError> {
    read_episode(base).map_err(|e| SceneError::Episode {
        path: base.display().to_string(),
        message: e.to_string(),
    })
}

/// The frame indices `t` (the last frame of each window, so `t + 1 ≥ history`) whose vehicle
/// count is within `tolerance` of `want`.
pub fn windows_at_density(
    ep: &Episode,
    history: usize,
    want: usize,
    tolerance: usize,
) -> Vec<usize> {
    (history.saturating_sub(1)..ep.frames.len())
        .filter(|&t| ep.frames[t].vehicles.len().abs_diff(want) <= tolerance)
        .collect()
}

/// The request for the window ending at frame `t`.
pub fn request(
    ep: &Episode,
    map_id: &str,
    history: usize,
    t: usize,
    options: &api::PredictOptions,
) -> api::PredictRequest {
    let from = (t + 1).saturating_sub(history);
    api::PredictRequest {
        map_id: map_id.to_owned(),
        frames: ep.frames[from..=t]
            .iter()
            .map(maip::scene::Frame::to_wire)
            .collect(),
        options: Some(options.clone()),
    }
}

/// Every window of the episodes at the density, in episode and time order. The tolerance
/// widens (to at most `want / 4 + 1`) until some window qualifies.
pub fn at_density(
    episodes: &[(String, Episode)],
    map_id: &str,
    history: usize,
    want: usize,
    options: &api::PredictOptions,
) -> Result<Vec<api::PredictRequest>, SceneError> {
    let most = want / 4 + 1;
    for tolerance in 0..=most {
        let out: Vec<_> = episodes
            .iter()
            .flat_map(|(_, ep)| {
                windows_at_density(ep, history, want, tolerance)
                    .into_iter()
                    .map(move |t| request(ep, map_id, history, t, options))
            })
            .collect();
        if !out.is_empty() {
            return Ok(out);
        }
    }
    let max = episodes
        .iter()
        .flat_map(|(_, e)| e.frames.iter().map(|f| f.vehicles.len()))
        .max()
        .unwrap_or(0);
    Err(SceneError::NoneAtDensity {
        path: episodes
            .iter()
            .map(|(p, _)| p.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        history,
        want,
        tolerance: most,
        max,
    })
}

/// A scene written as JSON (the HTTP body's schema, as `docs/examples/scene.json`).
pub fn from_json_file(path: &Path) -> Result<api::PredictRequest, SceneError> {
    let err = |message: String| SceneError::File {
        path: path.display().to_string(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
    serde_json::from_str(&text).map_err(|e| err(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use maip::scene::{EpisodeMeta, Frame, Vehicle};

    fn vehicle(j: usize) -> Vehicle {
        Vehicle {
            id: format!("v{j}"),
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
            speed: 0.0,
            accel: 0.0,
            length: 5.0,
            width: 1.8,
            lane: String::new(),
            lane_pos: 0.0,
            movement: None,
            flagged: false,
        }
    }

    fn ep(counts: &[usize]) -> Episode {
        let frames = counts
            .iter()
            .enumerate()
            .map(|(i, &n)| Frame {
                step: i as u32,
                time: i as f64 * 0.2,
                vehicles: (0..n).map(vehicle).collect(),
                pedestrians: Vec::new(),
                signals: Default::default(),
            })
            .collect();
        Episode {
            meta: EpisodeMeta {
                scenario: "m".into(),
                seed: 0,
                scale: 1.0,
                warmup_s: 0.0,
                duration_s: counts.len() as f64 * 0.2,
                dt: 0.2,
                sumo_version: String::new(),
                flagged_vehicles: Vec::new(),
                teleports: 0,
                collisions: 0,
            },
            frames,
        }
    }

    #[test]
    fn windows_need_a_full_history_and_the_density() {
        let e = ep(&[6, 6, 6, 2, 6, 7, 9]);
        assert_eq!(windows_at_density(&e, 3, 6, 0), vec![2, 4]);
        assert_eq!(windows_at_density(&e, 3, 6, 1), vec![2, 4, 5]);
        let r = request(&e, "m", 3, 4, &api::PredictOptions::default());
        assert_eq!(r.frames.len(), 3);
        assert_eq!(r.frames[2].timestamp, 4.0 * 0.2);
    }

    #[test]
    fn the_tolerance_widens_only_as_far_as_needed() {
        let eps = vec![("e".to_owned(), ep(&[1, 1, 5, 5, 8]))];
        let o = api::PredictOptions::default();
        // 6 ± 1 finds the 5s; never the 8.
        let got = at_density(&eps, "m", 2, 6, &o).unwrap();
        assert_eq!(got.len(), 2);
        assert!(matches!(
            at_density(&eps, "m", 2, 29, &o),
            Err(SceneError::NoneAtDensity { max: 8, .. })
        ));
    }
}
