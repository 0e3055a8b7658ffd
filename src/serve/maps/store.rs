//! The map store: one file per registered map, `<id>.map`, holding its registration as it
//! came (protobuf) and when it was registered. Written atomically — a temporary file beside it,
//! fsync'd, renamed over the old one, the directory fsync'd — so a crash leaves the old entry or
//! the new one, never half of either. A restart registers every entry again; an entry that no
//! longer reads or builds is skipped with a warning naming it, and the rest are served.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use maip_api::v1 as pb;
use prost::Message;

/// What one store file holds. Not part of the API (its messages are), so it is declared here.
#[derive(Clone, PartialEq, prost::Message)]
pub struct StoredMap {
    #[prost(message, optional, tag = "1")]
    pub request: Option<pb::RegisterMapRequest>,
    /// Milliseconds since the Unix epoch.
    #[prost(uint64, tag = "2")]
    pub registered_unix_ms: u64,
}

impl StoredMap {
    pub fn new(request: pb::RegisterMapRequest, at: SystemTime) -> Self {
        Self {
            request: Some(request),
            registered_unix_ms: at
                .duration_since(UNIX_EPOCH)
                .map_or(0, |d| d.as_millis() as u64),
        }
    }

    pub fn registered_at(&self) -> SystemTime {
        UNIX_EPOCH + Duration::from_millis(self.registered_unix_ms)
    }
}

#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("map store {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("map store entry {path}: {what}")]
    Entry { path: String, what: String },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> StoreError + '_ {
    move |source| StoreError::Io {
        path: path.display().to_string(),
        source,
    }
}

const SUFFIX: &str = ".map";

/// What tells one version of an entry's file from another without reading it: a write renames
/// a new file over the old, so its inode changes (and its time and length with it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stamp {
    inode: u64,
    len: u64,
    modified: Option<SystemTime>,
}

impl Stamp {
    fn of(meta: &std::fs::Metadata) -> Self {
        #[cfg(unix)]
        let inode = std::os::unix::fs::MetadataExt::ino(meta);
        #[cfg(not(unix))]
        let inode = 0;
        Self {
            inode,
            len: meta.len(),
            modified: meta.modified().ok(),
        }
    }
}

#[derive(Debug)]
pub struct MapStore {
    dir: PathBuf,
    /// Numbers temporary files, so two writes never share one.
    temporaries: AtomicU64,
}

impl MapStore {
    /// The store in `dir`, created if missing; temporaries a crash left behind are removed.
    pub fn open(dir: &Path) -> Result<Self, StoreError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        for e in std::fs::read_dir(dir).map_err(io(dir))?.flatten() {
            let name = e.file_name();
            let name = name.to_string_lossy();
            if name.starts_with('.') && name.ends_with(".tmp") {
                let _ = std::fs::remove_file(e.path());
            }
        }
        Ok(Self {
            dir: dir.to_owned(),
            temporaries: AtomicU64::new(0),
        })
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    fn path(&self, id: &str) -> PathBuf {
        self.dir.join(format!("{id}{SUFFIX}"))
    }

    /// Each entry's id (from its file name) and stamp.
    pub fn stamps(&self) -> Result<std::collections::BTreeMap<String, Stamp>, StoreError> {
        let mut out = std::collections::BTreeMap::new();
        for e in std::fs::read_dir(&self.dir)
            .map_err(io(&self.dir))?
            .flatten()
        {
            let name = e.file_name();
            let Some(id) = name
                .to_str()
                .filter(|n| !n.starts_with('.'))
                .and_then(|n| n.strip_suffix(SUFFIX))
            else {
                continue;
            };
            if let Ok(meta) = e.metadata() {
                out.insert(id.to_owned(), Stamp::of(&meta));
            }
        }
        Ok(out)
    }

    /// Entry `id` and the stamp it had when read.
    pub fn get(&self, id: &str) -> Result<(StoredMap, Stamp), StoreError> {
        let path = self.path(id);
        let stamp = std::fs::metadata(&path).map_err(io(&path))?;
        Ok((self.read(&path)?, Stamp::of(&stamp)))
    }

    /// Every entry, in file-name order; the ones that cannot be read, apart, with why.
    pub fn entries(&self) -> Result<(Vec<StoredMap>, Vec<StoreError>), StoreError> {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(&self.dir)
            .map_err(io(&self.dir))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.ends_with(SUFFIX) && !n.starts_with('.'))
            })
            .collect();
        paths.sort();
        let (mut good, mut bad) = (Vec::new(), Vec::new());
        for path in paths {
            match self.read(&path) {
                Ok(m) => good.push(m),
                Err(e) => bad.push(e),
            }
        }
        Ok((good, bad))
    }

    fn read(&self, path: &Path) -> Result<StoredMap, StoreError> {
        let entry = |what: String| StoreError::Entry {
            path: path.display().to_string(),
            what,
        };
        let bytes = std::fs::read(path).map_err(io(path))?;
        let stored = StoredMap::decode(bytes.as_slice())
            .map_err(|e| entry(format!("does not decode: {e}")))?;
        let id = stored.request.as_ref().map(|r| r.map_id.as_str());
        let name = path.file_name().and_then(|n| n.to_str());
        if id.map(|id| format!("{id}{SUFFIX}")).as_deref() != name {
            return Err(entry(format!(
                "holds map {:?}, not the one its name says",
                id.unwrap_or_default()
            )));
        }
        Ok(stored)
    }

    /// Writes `map`'s entry atomically, replacing any before it; the new file's stamp.
    pub fn put(&self, map: &StoredMap) -> Result<Stamp, StoreError> {
        let id = map.request.as_ref().map_or("", |r| r.map_id.as_str());
        let path = self.path(id);
        let n = self.temporaries.fetch_add(1, Ordering::Relaxed);
        let tmp = self
            .dir
            .join(format!(".{id}{SUFFIX}.{}-{n}.tmp", std::process::id()));
        crate::durable::replace_file(&tmp, &path, &map.encode_to_vec()).map_err(io(&path))?;
        let meta = std::fs::metadata(&path).map_err(io(&path))?;
        Ok(Stamp::of(&meta))
    }

    /// Removes `id`'s entry; `false` if it had none.
    pub fn remove(&self, id: &str) -> Result<bool, StoreError> {
        let path = self.path(id);
        match std::fs::remove_file(&path) {
            Ok(()) => self.sync_dir().map(|()| true),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
            Err(e) => Err(io(&path)(e)),
        }
    }

    /// A rename or removal is durable once the directory is.
    fn sync_dir(&self) -> Result<(), StoreError> {
        crate::durable::sync_dir(&self.dir).map_err(io(&self.dir))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(id: &str) -> pb::RegisterMapRequest {
        pb::RegisterMapRequest {
            map_id: id.into(),
            net: b"<net/>".to_vec(),
            junction: "C".into(),
            area_half_size_m: 50.0,
            signal_groups: vec![],
        }
    }

    #[test]
    fn entries_survive_reopening_and_damaged_ones_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let store = MapStore::open(dir.path()).unwrap();
        let at = UNIX_EPOCH + Duration::from_millis(1_700_000_000_123);
        store.put(&StoredMap::new(request("b"), at)).unwrap();
        store.put(&StoredMap::new(request("a"), at)).unwrap();
        std::fs::write(dir.path().join("c.map"), b"\xff\xff\xff").unwrap();
        std::fs::write(
            dir.path().join("d.map"),
            StoredMap::new(request("e"), at).encode_to_vec(),
        )
        .unwrap();
        std::fs::write(dir.path().join(".a.map.1-0.tmp"), b"half").unwrap();

        let store = MapStore::open(dir.path()).unwrap();
        assert!(!dir.path().join(".a.map.1-0.tmp").exists());
        let (good, bad) = store.entries().unwrap();
        let ids: Vec<_> = good
            .iter()
            .map(|m| m.request.as_ref().unwrap().map_id.clone())
            .collect();
        assert_eq!(ids, ["a", "b"]);
        assert_eq!(good[0].registered_at(), at);
        assert_eq!(bad.len(), 2);
        assert!(bad[0].to_string().contains("c.map"), "{}", bad[0]);
        assert!(
            bad[1].to_string().contains("not the one its name says"),
            "{}",
            bad[1]
        );

        assert!(store.remove("a").unwrap());
        assert!(!store.remove("a").unwrap());
        let (good, _) = store.entries().unwrap();
        assert_eq!(good.len(), 1);
    }
}
