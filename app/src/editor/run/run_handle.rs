use std::thread::JoinHandle;

use crossbeam_channel::{Receiver, Sender, bounded};

use super::run_worker::run_worker;
use super::{Command, RunRequest, WorkerMessage};

/// The UI's end of a run on its background thread. Dropping it shuts the
/// worker down and waits for it, so no run outlives its window.
#[derive(Debug)]
pub struct RunHandle {
    commands: Sender<Command>,
    messages: Receiver<WorkerMessage>,
    thread: Option<JoinHandle<()>>,
}

impl RunHandle {
    /// Commands waiting at most; the UI sends a handful per click.
    const COMMAND_CAPACITY: usize = 16;
    /// Messages waiting at most: the worker drops progress and snapshots
    /// when the UI falls behind, rather than queueing without end.
    const MESSAGE_CAPACITY: usize = 64;

    /// Starts `request` on a thread named `quakesway-run`. `repaint` is
    /// called whenever the worker has news, to wake the UI.
    pub fn spawn(request: RunRequest, repaint: impl Fn() + Send + Sync + 'static) -> std::io::Result<Self> {
        let (command_tx, command_rx) = bounded(Self::COMMAND_CAPACITY);
        let (message_tx, message_rx) = bounded(Self::MESSAGE_CAPACITY);
        let thread = std::thread::Builder::new()
            .name("quakesway-run".to_owned())
            .spawn(move || run_worker(request, &command_rx, &message_tx, &repaint))?;
        Ok(Self {
            commands: command_tx,
            messages: message_rx,
            thread: Some(thread),
        })
    }

    /// Sends a command; a worker that has ended ignores it.
    pub fn send(&self, command: Command) {
        // Full means a burst of clicks the worker has not read yet; it stops
        // on the first Cancel it reads anyway.
        let _ = self.commands.try_send(command);
    }

    /// The next message, if one is waiting.
    pub fn try_recv(&self) -> Option<WorkerMessage> {
        // Empty or disconnected alike: nothing to show.
        self.messages.try_recv().ok()
    }

    /// Whether the worker thread has ended.
    pub fn is_finished(&self) -> bool {
        self.thread.as_ref().is_none_or(JoinHandle::is_finished)
    }
}

impl Drop for RunHandle {
    fn drop(&mut self) {
        let _ = self.commands.try_send(Command::Shutdown);
        // Disconnect the messages so a worker blocked on sending one wakes up.
        self.messages = crossbeam_channel::never();
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}
