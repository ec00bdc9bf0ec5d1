use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Condvar, Mutex, PoisonError};
use std::time::Duration;

/// What a live viewer connection reports to the sink that owns it: how many
/// messages were dropped, whether it ever connected, and how it ended.
pub(crate) struct GrpcLink {
    url: String,
    dropped: AtomicU64,
    forwarded: AtomicU64,
    connected: AtomicBool,
    stalled: AtomicBool,
    outcome: Mutex<Option<Result<(), String>>>,
    finished: Condvar,
}

impl GrpcLink {
    /// A connection to `url`, nothing sent yet.
    pub fn new(url: &str) -> Self {
        Self {
            url: url.to_owned(),
            dropped: AtomicU64::new(0),
            forwarded: AtomicU64::new(0),
            connected: AtomicBool::new(false),
            stalled: AtomicBool::new(false),
            outcome: Mutex::new(None),
            finished: Condvar::new(),
        }
    }

    /// The viewer's URL.
    pub fn url(&self) -> &str {
        &self.url
    }

    /// Messages that never reached the viewer.
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }

    /// Counts a message that did not reach the viewer.
    pub fn drop_one(&self) {
        self.dropped.fetch_add(1, Ordering::Relaxed);
    }

    /// Messages handed to the SDK's connection.
    pub fn forwarded(&self) -> u64 {
        self.forwarded.load(Ordering::Relaxed)
    }

    /// Counts a message handed to the SDK's connection.
    pub fn forward_one(&self) {
        self.forwarded.fetch_add(1, Ordering::Relaxed);
    }

    /// Whether the viewer was ever reached.
    pub fn connected(&self) -> bool {
        self.connected.load(Ordering::Relaxed)
    }

    /// Notes that the viewer was reached.
    pub fn set_connected(&self) {
        self.connected.store(true, Ordering::Relaxed);
    }

    /// Whether the viewer stopped taking data.
    pub fn stalled(&self) -> bool {
        self.stalled.load(Ordering::Relaxed)
    }

    /// Notes that the viewer stopped taking data.
    pub fn set_stalled(&self) {
        self.stalled.store(true, Ordering::Relaxed);
    }

    /// The connection has delivered all it will (or failed to).
    pub fn finish(&self, outcome: Result<(), String>) {
        *self.outcome.lock().unwrap_or_else(PoisonError::into_inner) = Some(outcome);
        self.finished.notify_all();
    }

    /// How the connection ended, waiting up to `timeout`; `None` if it is
    /// still busy (a viewer that takes no more data).
    pub fn wait_finished(&self, timeout: Duration) -> Option<Result<(), String>> {
        let guard = self.outcome.lock().unwrap_or_else(PoisonError::into_inner);
        let (guard, _) = self
            .finished
            .wait_timeout_while(guard, timeout, |o| o.is_none())
            .unwrap_or_else(PoisonError::into_inner);
        guard.clone()
    }
}
