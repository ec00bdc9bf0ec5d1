use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, TryRecvError, sync_channel};

use crate::recording::ContactCurve;

/// The contact inspector's curve: read from the run's recording on a named
/// thread of its own, since decoding a long run's `.rrd` takes up to a
/// second and the editor must not stall meanwhile.
#[derive(Debug, Default)]
pub struct CurveLoader {
    /// What is wanted: the recording, the episode's base name and start.
    wanted: Option<(PathBuf, String, u64)>,
    state: CurveState,
}

/// Where the curve of the selected contact is.
#[derive(Debug, Default)]
pub enum CurveState {
    /// No contact is selected, or its run has no recording.
    #[default]
    None,
    /// Being read.
    Loading(Receiver<Result<Option<ContactCurve>, String>>),
    /// Read.
    Ready(ContactCurve),
    /// The recording has no such episode.
    Missing,
    /// The recording could not be read: why.
    Failed(String),
}

impl CurveLoader {
    /// Asks for the curve of the episode `base` that began at `started_secs`
    /// in the recording `rrd`; reads it unless it is the one already asked
    /// for.
    pub fn want(&mut self, rrd: &Path, base: &str, started_secs: f64) {
        let key = (rrd.to_owned(), base.to_owned(), started_secs.to_bits());
        if self.wanted.as_ref() == Some(&key) {
            return;
        }
        self.wanted = Some(key);
        let (tx, rx) = sync_channel(1);
        let (rrd, base) = (rrd.to_owned(), base.to_owned());
        let spawned = std::thread::Builder::new()
            .name("quakesway-contact-curve".to_owned())
            .spawn(move || {
                let curve = ContactCurve::read(&rrd, &base, started_secs).map_err(|e| format!("{e:#}"));
                // The editor may have moved on to another contact: then no one listens.
                let _ = tx.send(curve);
            });
        self.state = match spawned {
            Ok(_) => CurveState::Loading(rx),
            Err(e) => CurveState::Failed(format!("cannot start a thread to read the recording: {e}")),
        };
    }

    /// Forgets the curve: no contact is selected.
    pub fn clear(&mut self) {
        self.wanted = None;
        self.state = CurveState::None;
    }

    /// The curve's state, taking in a finished read.
    pub fn poll(&mut self) -> &CurveState {
        if let CurveState::Loading(rx) = &self.state {
            self.state = match rx.try_recv() {
                Ok(Ok(Some(curve))) => CurveState::Ready(curve),
                Ok(Ok(None)) => CurveState::Missing,
                Ok(Err(e)) => CurveState::Failed(e),
                Err(TryRecvError::Empty) => return &self.state,
                Err(TryRecvError::Disconnected) => CurveState::Failed("the reading thread stopped".to_owned()),
            };
        }
        &self.state
    }
}
