use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context as _;

use super::TempName;

/// A file written under a temporary name beside its destination and renamed
/// into place only when complete, so a crash or a failed run never leaves a
/// half-written file or destroys an earlier result. Dropped without
/// [`Self::commit`], it leaves nothing behind.
pub struct AtomicFile {
    temp: tempfile::NamedTempFile,
    path: PathBuf,
}

impl AtomicFile {
    /// Starts writing `path`; its directory must exist.
    pub fn create(path: &Path) -> anyhow::Result<Self> {
        let name = TempName::of(path);
        let dir = name.dir;
        let mut builder = name.builder();
        // Temporary files are private by default; results are ordinary files.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            builder.permissions(std::fs::Permissions::from_mode(0o644));
        }
        let temp = builder
            .tempfile_in(dir)
            .with_context(|| format!("cannot create a temporary file in {}", dir.display()))?;
        Ok(Self {
            temp,
            path: path.to_owned(),
        })
    }

    /// The file being written.
    pub fn writer(&mut self) -> &mut std::fs::File {
        self.temp.as_file_mut()
    }

    /// Flushes to disk and renames into place.
    pub fn commit(mut self) -> anyhow::Result<()> {
        let path = self.path.clone();
        self.temp
            .as_file_mut()
            .sync_all()
            .with_context(|| format!("cannot flush {}", path.display()))?;
        self.temp
            .persist(&path)
            .map_err(|e| e.error)
            .with_context(|| format!("cannot rename the finished file to {}", path.display()))?;
        Ok(())
    }
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let mut file = AtomicFile::create(path)?;
    file.writer()
        .write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    file.commit()
}
