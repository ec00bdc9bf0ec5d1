use std::path::PathBuf;

/// Where a recording goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RecordingTarget {
    /// An `.rrd` file, written atomically: it appears, complete with its
    /// footer, only when the recording is finished.
    File(PathBuf),
    /// Standard output, as an `.rrd` stream (e.g. `| rerun -`).
    Stdout,
    /// A newly spawned viewer (`rerun` on PATH), or one already listening on
    /// the default port.
    Spawn,
    /// A running viewer, at a URL such as `rerun+http://127.0.0.1:9876/proxy`
    /// (or `host:port`); the default viewer address when `None`.
    Connect(Option<String>),
}

impl RecordingTarget {
    /// Whether the target is a live viewer rather than a file or stream.
    pub fn is_live(&self) -> bool {
        matches!(self, Self::Spawn | Self::Connect(_))
    }

    /// The proxy URL a [`Self::Connect`] target means: `host:port` becomes
    /// `rerun+http://host:port/proxy`, and no URL the default viewer address.
    pub fn connect_url(url: Option<&str>) -> String {
        match url.map(str::trim) {
            None | Some("") => rerun::DEFAULT_CONNECT_URL.to_owned(),
            Some(u) if u.contains("://") => u.to_owned(),
            Some(host_port) => format!("rerun+http://{host_port}/proxy"),
        }
    }
}

impl std::fmt::Display for RecordingTarget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::File(path) => write!(f, "{}", path.display()),
            Self::Stdout => write!(f, "standard output"),
            Self::Spawn => write!(f, "a spawned Rerun viewer"),
            Self::Connect(url) => write!(f, "the Rerun viewer at {}", Self::connect_url(url.as_deref())),
        }
    }
}
