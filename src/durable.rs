//! Writes that survive a crash: a file flushed to disk before a rename makes it visible, and the
//! directory flushed after, so that the rename is on disk too. The scenario writer
//! (`scenario::init`, a whole directory staged and renamed into place) and the map store (one
//! file replaced) both write this way.

use std::io::Write;
use std::path::Path;

/// Writes `body` to a new file at `path` and flushes it to disk.
pub fn write_synced(path: &Path, body: &[u8]) -> std::io::Result<()> {
    let mut file = std::fs::File::create(path)?;
    file.write_all(body)?;
    file.sync_all()
}

/// Flushes a directory's entries (a rename or removal in it) to disk.
pub fn sync_dir(dir: &Path) -> std::io::Result<()> {
    std::fs::File::open(dir)?.sync_all()
}

/// Replaces `path` with `body` atomically: written to `tmp` (in the same directory) and flushed,
/// renamed over `path`, the directory flushed. A crash leaves the old file or the new one; on
/// failure `tmp` is removed.
pub fn replace_file(tmp: &Path, path: &Path, body: &[u8]) -> std::io::Result<()> {
    if let Err(e) = write_synced(tmp, body).and_then(|()| std::fs::rename(tmp, path)) {
        let _ = std::fs::remove_file(tmp);
        return Err(e);
    }
    sync_dir(path.parent().unwrap_or(Path::new(".")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_replaced_file_holds_the_new_body_and_no_temporary_is_left() {
        let dir = tempfile::tempdir().unwrap();
        let (tmp, path) = (dir.path().join(".a.tmp"), dir.path().join("a"));
        replace_file(&tmp, &path, b"old").unwrap();
        replace_file(&tmp, &path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        assert!(!tmp.exists());
        // A rename that cannot happen (the target is a non-empty directory) leaves the old
        // target and no temporary.
        let blocked = dir.path().join("d");
        std::fs::create_dir(&blocked).unwrap();
        std::fs::write(blocked.join("x"), b"x").unwrap();
        assert!(replace_file(&tmp, &blocked, b"y").is_err());
        assert!(!tmp.exists() && blocked.join("x").exists());
    }
}
