//! On-disk format of episodes: gzip-compressed NDJSON, one [`Frame`] per line, oldest first,
//! beside a pretty-printed JSON file with the episode's [`EpisodeMeta`].
//!
//! `<name>.frames.ndjson.gz` and `<name>.meta.json`. From Python:
//! `pandas.read_json("seed-0001.frames.ndjson.gz", lines=True)` or
//! `[json.loads(l) for l in gzip.open(path, "rt")]`. Frames are stored, never tensors:
//! features are computed from frames by one code path.

use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

use flate2::Compression;
use flate2::read::GzDecoder;
use flate2::write::GzEncoder;

use crate::scene::{Episode, EpisodeMeta, Frame};

#[derive(Debug, thiserror::Error)]
pub enum FormatError {
    #[error("I/O on {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}, line {line}: {source}")]
    Json {
        path: String,
        line: usize,
        source: serde_json::Error,
    },
    #[error("{path}: frames are not consecutive at line {line} (step {step} after {previous})")]
    Gap {
        path: String,
        line: usize,
        step: u32,
        previous: u32,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> FormatError + '_ {
    move |source| FormatError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// The two files of the episode stored under `base`: a path without extension, or either
/// file's own path (`<base>.frames.ndjson.gz` as `maip simulate` prints it, `<base>.meta.json`).
pub fn paths(base: &Path) -> (PathBuf, PathBuf) {
    let name = base
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = [".frames.ndjson.gz", ".meta.json"]
        .iter()
        .find_map(|ext| name.strip_suffix(ext))
        .map_or_else(|| name.clone(), str::to_owned);
    (
        base.with_file_name(format!("{name}.frames.ndjson.gz")),
        base.with_file_name(format!("{name}.meta.json")),
    )
}

/// Writes the episode. The bytes depend only on the episode (gzip header without time stamp).
pub fn write_episode(base: &Path, episode: &Episode) -> Result<(), FormatError> {
    let (frames_path, meta_path) = paths(base);
    if let Some(dir) = base.parent() {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    let file = File::create(&frames_path).map_err(io(&frames_path))?;
    let gz = flate2::GzBuilder::new()
        .mtime(0)
        .write(BufWriter::new(file), Compression::new(6));
    let mut w = BufWriter::new(gz);
    for (i, f) in episode.frames.iter().enumerate() {
        serde_json::to_writer(&mut w, f).map_err(|source| FormatError::Json {
            path: frames_path.display().to_string(),
            line: i + 1,
            source,
        })?;
        w.write_all(b"\n").map_err(io(&frames_path))?;
    }
    let gz: GzEncoder<BufWriter<File>> = w.into_inner().map_err(|e| FormatError::Io {
        path: frames_path.display().to_string(),
        source: e.into_error(),
    })?;
    gz.finish()
        .and_then(|mut f| f.flush())
        .map_err(io(&frames_path))?;
    let meta = serde_json::to_string_pretty(&episode.meta).map_err(|source| FormatError::Json {
        path: meta_path.display().to_string(),
        line: 0,
        source,
    })?;
    std::fs::write(&meta_path, meta + "\n").map_err(io(&meta_path))?;
    Ok(())
}

/// Reads an episode written by [`write_episode`], checking that frames are consecutive steps.
pub fn read_episode(base: &Path) -> Result<Episode, FormatError> {
    let (frames_path, meta_path) = paths(base);
    let meta_text = std::fs::read_to_string(&meta_path).map_err(io(&meta_path))?;
    let meta: EpisodeMeta =
        serde_json::from_str(&meta_text).map_err(|source| FormatError::Json {
            path: meta_path.display().to_string(),
            line: 0,
            source,
        })?;
    let file = File::open(&frames_path).map_err(io(&frames_path))?;
    let reader = BufReader::new(GzDecoder::new(BufReader::new(file)));
    let mut frames: Vec<Frame> = Vec::new();
    for (i, line) in reader.lines().enumerate() {
        let line = line.map_err(io(&frames_path))?;
        let frame: Frame = serde_json::from_str(&line).map_err(|source| FormatError::Json {
            path: frames_path.display().to_string(),
            line: i + 1,
            source,
        })?;
        if let Some(prev) = frames.last()
            && frame.step != prev.step + 1
        {
            return Err(FormatError::Gap {
                path: frames_path.display().to_string(),
                line: i + 1,
                step: frame.step,
                previous: prev.step,
            });
        }
        frames.push(frame);
    }
    Ok(Episode { meta, frames })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_episode_is_named_by_its_base_or_either_file() {
        let want = (
            PathBuf::from("data/t/seed-9001.frames.ndjson.gz"),
            PathBuf::from("data/t/seed-9001.meta.json"),
        );
        for given in [
            "data/t/seed-9001",
            "data/t/seed-9001.frames.ndjson.gz",
            "data/t/seed-9001.meta.json",
        ] {
            assert_eq!(paths(Path::new(given)), want, "{given}");
        }
    }
}
