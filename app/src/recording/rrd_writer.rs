use std::fs::File;
use std::io::{BufWriter, Seek as _, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::Duration;

use anyhow::Context as _;
use rerun::external::re_log_encoding::{CrateVersion, Encoder, EncodingOptions};
use rerun::log::LogMsg;
use rerun::sink::{LogSink, SinkFlushError};

use crate::output::{AtomicFile, TempName};

/// The `.rrd` encoder behind a recording to a file or to standard output:
/// a Rerun [`LogSink`] whose failures are kept and reported, not only logged.
///
/// A file recording is spooled into an anonymous temporary file (`O_TMPFILE`)
/// in the destination's directory: it has no name, so a run that is killed,
/// even by SIGKILL, leaves nothing behind. [`Self::finish`] writes the footer,
/// and only then links it under a temporary name and renames that into place,
/// so an earlier recording of the same name survives any failure.
#[derive(Clone)]
pub(crate) struct RrdWriter {
    state: Arc<Mutex<State>>,
}

struct State {
    encoder: Option<Encoder<BufWriter<Spool>>>,
    destination: Option<PathBuf>,
    error: Option<String>,
}

/// Where the encoded bytes go. A file is synced to disk as it grows (on
/// flushes, every [`Spool::SYNC_EVERY`] bytes), on the recording's thread, so
/// that the final sync before the rename, on the caller's, has little left.
enum Spool {
    File { file: File, unsynced: u64 },
    Stdout(std::io::Stdout),
}

impl Spool {
    const SYNC_EVERY: u64 = 4 << 20;
}

impl Write for Spool {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self {
            Self::File { file, unsynced } => {
                let n = file.write(buf)?;
                *unsynced += n as u64;
                Ok(n)
            }
            Self::Stdout(s) => s.write(buf),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match self {
            Self::File { file, unsynced } => {
                if *unsynced >= Self::SYNC_EVERY {
                    file.sync_data()?;
                    *unsynced = 0;
                }
                Ok(())
            }
            Self::Stdout(s) => s.flush(),
        }
    }
}

impl RrdWriter {
    /// Starts a recording to `path`; its directory must exist. With
    /// `compress`, every message is LZ4-compressed (smaller, slower).
    pub(crate) fn file(path: &Path, compress: bool) -> anyhow::Result<Self> {
        let dir = TempName::of(path).dir;
        let spool = tempfile::tempfile_in(dir)
            .with_context(|| format!("cannot create a temporary file for the recording in {}", dir.display()))?;
        Self::new(
            Spool::File {
                file: spool,
                unsynced: 0,
            },
            Some(path.to_owned()),
            compress,
        )
    }

    /// Starts a recording to standard output.
    pub(crate) fn stdout(compress: bool) -> anyhow::Result<Self> {
        Self::new(Spool::Stdout(std::io::stdout()), None, compress)
    }

    fn new(spool: Spool, destination: Option<PathBuf>, compress: bool) -> anyhow::Result<Self> {
        let name = Self::describe(destination.as_deref());
        let options = if compress {
            EncodingOptions::PROTOBUF_COMPRESSED
        } else {
            EncodingOptions::PROTOBUF_UNCOMPRESSED
        };
        let encoder = Encoder::new_eager(CrateVersion::LOCAL, options, BufWriter::with_capacity(1 << 20, spool))
            .with_context(|| format!("cannot start the recording to {name}"))?;
        Ok(Self {
            state: Arc::new(Mutex::new(State {
                encoder: Some(encoder),
                destination,
                error: None,
            })),
        })
    }

    fn describe(destination: Option<&Path>) -> String {
        destination.map_or_else(|| "standard output".to_owned(), |p| p.display().to_string())
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Writes the footer and puts the recording in place (or flushes
    /// standard output). The recording stream must have been dropped, so
    /// that every message has arrived.
    pub(crate) fn finish(&self) -> anyhow::Result<()> {
        let mut state = self.lock();
        let name = Self::describe(state.destination.as_deref());
        if let Some(error) = state.error.take() {
            state.encoder = None;
            anyhow::bail!("{error}");
        }
        let Some(mut encoder) = state.encoder.take() else {
            anyhow::bail!("the recording to {name} was already finished");
        };
        encoder
            .finish()
            .with_context(|| format!("cannot write the end of the recording to {name}"))?;
        let spool = encoder
            .into_inner()
            .with_context(|| format!("cannot close the recording to {name}"))?
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write the recording to {name}"))?;
        match (spool, &state.destination) {
            (Spool::File { file, .. }, Some(path)) => Self::put_in_place(file, path),
            (mut spool, _) => spool
                .flush()
                .with_context(|| format!("cannot write the recording to {name}")),
        }
    }

    /// Gives the finished anonymous spool file the name `path`: linked
    /// under a temporary name beside it, then renamed over it. Where the
    /// spool cannot be linked (not Linux, or no `O_TMPFILE` on that file
    /// system) it is copied into a temporary file instead.
    fn put_in_place(mut spool: File, path: &Path) -> anyhow::Result<()> {
        spool
            .sync_all()
            .with_context(|| format!("cannot flush the recording for {}", path.display()))?;
        #[cfg(target_os = "linux")]
        if let Ok(linked) = Self::link_spool(&spool, path) {
            return linked
                .persist(path)
                .map(|_| ())
                .map_err(|e| e.error)
                .with_context(|| format!("cannot rename the finished recording to {}", path.display()));
        }
        spool
            .rewind()
            .with_context(|| format!("cannot read back the recording for {}", path.display()))?;
        let mut file = AtomicFile::create(path)?;
        std::io::copy(&mut spool, file.writer())
            .with_context(|| format!("cannot write the recording to {}", path.display()))?;
        file.commit()
    }

    /// Links the anonymous spool under a fresh temporary name beside `path`.
    #[cfg(target_os = "linux")]
    fn link_spool(spool: &File, path: &Path) -> std::io::Result<tempfile::NamedTempFile<()>> {
        use std::os::fd::AsRawFd as _;
        let name = TempName::of(path);
        let source = format!("/proc/self/fd/{}", spool.as_raw_fd());
        name.builder().make_in(name.dir, |temp| {
            rustix::fs::linkat(
                rustix::fs::CWD,
                source.as_str(),
                rustix::fs::CWD,
                temp,
                rustix::fs::AtFlags::SYMLINK_FOLLOW,
            )
            .map_err(std::io::Error::from)
        })
    }
}

impl LogSink for RrdWriter {
    fn send(&self, msg: LogMsg) {
        let mut state = self.lock();
        if state.error.is_some() {
            return;
        }
        let Some(encoder) = state.encoder.as_mut() else {
            return;
        };
        if let Err(err) = encoder.append(&msg) {
            let name = Self::describe(state.destination.as_deref());
            state.error = Some(format!("cannot write the recording to {name}: {err}"));
        }
    }

    fn flush_blocking(&self, _timeout: Duration) -> Result<(), SinkFlushError> {
        let mut state = self.lock();
        if let Some(error) = &state.error {
            return Err(SinkFlushError::failed(error.clone()));
        }
        match state.encoder.as_mut().map(Encoder::flush_blocking) {
            Some(Err(err)) => Err(SinkFlushError::failed(err.to_string())),
            _ => Ok(()),
        }
    }

    fn defers_finalization_to_shutdown(&self) -> bool {
        true
    }
}
