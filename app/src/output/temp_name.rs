use std::path::Path;

/// Where a file's temporary twin goes while it is written: in the same
/// directory (so that the final rename stays on one file system), hidden,
/// named `.<name>.<random>.tmp`.
pub struct TempName<'a> {
    /// The destination's directory (`.` for a bare file name).
    pub dir: &'a Path,
    /// `.<name>.`.
    pub prefix: String,
}

impl<'a> TempName<'a> {
    /// The temporary name for `path`.
    pub fn of(path: &'a Path) -> Self {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        Self {
            dir,
            prefix: format!(".{name}."),
        }
    }

    /// A builder of temporary files with this name (its directory is
    /// [`Self::dir`], given when creating).
    pub fn builder(&self) -> tempfile::Builder<'_, 'static> {
        let mut builder = tempfile::Builder::new();
        builder.prefix(&self.prefix).suffix(".tmp");
        builder
    }
}
