use std::sync::Arc;
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, SendTimeoutError, Sender, bounded};
use rerun::log::{ChunkBatcherConfig, LogMsg};
use rerun::sink::{GrpcSink, GrpcSinkConnectionState, LogSink, SinkFlushError};

use super::grpc_link::GrpcLink;

/// The recording's way to a live viewer, which never stalls the run.
///
/// The SDK's [`GrpcSink`] blocks its caller when its queue is full: forever
/// when nothing listens, or when something listens that never reads. So the
/// guard puts a bounded queue and a thread of its own
/// (`quakesway-rerun-grpc`) in front of it. The thread waits at most
/// [`Self::CONNECT_TIMEOUT`] for the first connection; a queue that stays
/// full for [`Self::STALL_TIMEOUT`] marks the viewer as stalled, and from
/// then on messages are dropped and counted in the [`GrpcLink`]. At the end,
/// the thread flushes for at most [`Self::FLUSH_TIMEOUT`] and reports.
#[derive(Clone)]
pub(crate) struct GrpcGuard {
    tx: Sender<LogMsg>,
    link: Arc<GrpcLink>,
}

impl GrpcGuard {
    /// How long to wait for the first connection.
    pub(crate) const CONNECT_TIMEOUT: Duration = Duration::from_secs(5);
    /// How long the queue may stay full before the viewer counts as stalled.
    pub(crate) const STALL_TIMEOUT: Duration = Duration::from_secs(10);
    /// How long the final flush may take.
    pub(crate) const FLUSH_TIMEOUT: Duration = Duration::from_secs(30);
    /// Messages queued at most.
    const QUEUE: usize = 256;

    /// Starts connecting to the viewer at `url` (a `rerun+http://…/proxy`
    /// URL); the link reports how it went.
    pub(crate) fn connect(url: &str) -> anyhow::Result<(Self, Arc<GrpcLink>)> {
        let uri: rerun::external::re_uri::ProxyUri = url
            .parse()
            .map_err(|err| anyhow::anyhow!("not a Rerun viewer URL: {url}: {err}"))?;
        let link = Arc::new(GrpcLink::new(url));
        let (tx, rx) = bounded(Self::QUEUE);
        let thread_link = link.clone();
        std::thread::Builder::new()
            .name("quakesway-rerun-grpc".to_owned())
            .spawn(move || forward(GrpcSink::new(uri), &rx, &thread_link))
            .map_err(|err| anyhow::anyhow!("cannot start the viewer connection thread: {err}"))?;
        Ok((Self { tx, link: link.clone() }, link))
    }
}

/// The connection thread: forwards until every guard is gone, then flushes.
fn forward(sink: GrpcSink, rx: &Receiver<LogMsg>, link: &GrpcLink) {
    let started = Instant::now();
    let mut connected = false;
    for msg in rx.iter() {
        if !connected {
            connected = loop {
                match sink.status() {
                    GrpcSinkConnectionState::Connected => break true,
                    GrpcSinkConnectionState::Connecting { .. } if started.elapsed() < GrpcGuard::CONNECT_TIMEOUT => {
                        std::thread::sleep(Duration::from_millis(10));
                    }
                    _ => break false,
                }
            };
            if connected {
                link.set_connected();
            }
        }
        if connected && matches!(sink.status(), GrpcSinkConnectionState::Connected) {
            sink.send(msg);
            link.forward_one();
        } else {
            link.drop_one();
        }
    }
    let outcome = if !link.connected() {
        Err("it never connected".to_owned())
    } else {
        sink.flush_blocking(GrpcGuard::FLUSH_TIMEOUT).map_err(|e| e.to_string())
    };
    if outcome.is_ok() {
        // Closes the stream and waits until the viewer has taken all of it.
        drop(sink);
    } else {
        // Dropping the SDK's sink waits for a flush that cannot finish
        // (nothing listens, or nothing reads): let it go instead.
        std::mem::forget(sink);
    }
    link.finish(outcome);
}

impl LogSink for GrpcGuard {
    fn send(&self, msg: LogMsg) {
        if self.link.stalled() {
            self.link.drop_one();
            return;
        }
        match self.tx.send_timeout(msg, Self::STALL_TIMEOUT) {
            Ok(()) => {}
            Err(SendTimeoutError::Timeout(_)) => {
                self.link.set_stalled();
                self.link.drop_one();
            }
            Err(SendTimeoutError::Disconnected(_)) => self.link.drop_one(),
        }
    }

    fn flush_blocking(&self, _timeout: Duration) -> Result<(), SinkFlushError> {
        // Delivery is confirmed once, at the end of the recording
        // ([`GrpcLink::wait_finished`]).
        if self.link.stalled() {
            return Err(SinkFlushError::failed(format!(
                "the Rerun viewer at {} stopped taking data",
                self.link.url()
            )));
        }
        Ok(())
    }

    fn default_batcher_config(&self) -> ChunkBatcherConfig {
        ChunkBatcherConfig::LOW_LATENCY
    }
}
