//! The example scenes a server ships: recorded episodes in a scenario directory's `examples/`
//! (`<name>.frames.ndjson.gz` and `<name>.meta.json`, as `maip simulate` writes them), read
//! at start-up with the scenario and kept as clients send frames (`ListExamples`,
//! `GetExample`, `GET /v1/examples[/{id}]`; the viewer plays them).

use std::path::Path;

use maip_api::v1 as pb;

use crate::dataset::format;

/// At most this many frames of an example are kept (5 Hz: 2 min); a longer one is refused, so
/// that an example stays a small answer.
pub const MAX_FRAMES: usize = 600;

#[derive(Debug, thiserror::Error)]
pub enum ExampleError {
    #[error(transparent)]
    Format(#[from] format::FormatError),
    #[error("example {name}: {why}")]
    Invalid { name: String, why: String },
    #[error("cannot list {dir}: {source}")]
    Io { dir: String, source: std::io::Error },
}

/// The examples of the scenario `map` in `dir/examples/`, by name; none when it has no such
/// directory.
pub fn load(dir: &Path, map: &str) -> Result<Vec<pb::Example>, ExampleError> {
    let dir = dir.join("examples");
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let io = |source| ExampleError::Io {
        dir: dir.display().to_string(),
        source,
    };
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(io)?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            e.file_name()
                .to_str()
                .and_then(|n| n.strip_suffix(".meta.json"))
                .map(str::to_owned)
        })
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|name| {
            let episode = format::read_episode(&dir.join(&name))?;
            let invalid = |why: String| ExampleError::Invalid {
                name: name.clone(),
                why,
            };
            if episode.meta.scenario != map {
                return Err(invalid(format!(
                    "recorded at {:?}, not at this scenario's {map:?}",
                    episode.meta.scenario
                )));
            }
            if !(1..=MAX_FRAMES).contains(&episode.frames.len()) {
                return Err(invalid(format!(
                    "{} frames; an example has 1..={MAX_FRAMES}",
                    episode.frames.len()
                )));
            }
            let m = &episode.meta;
            let info = pb::ExampleInfo {
                id: format!("{map}-{name}"),
                map_id: map.to_owned(),
                description: format!(
                    "SUMO {}, seed {}, demand ×{}, {:.0} s after a {:.0} s warm-up",
                    m.sumo_version, m.seed, m.scale, m.duration_s, m.warmup_s
                ),
                frames: episode.frames.len() as u32,
                duration_s: episode.frames.len() as f64 * m.dt,
                trained_map: false,
            };
            Ok(pb::Example {
                info: Some(info),
                frames: episode.frames.iter().map(|f| f.to_wire()).collect(),
            })
        })
        .collect()
}
