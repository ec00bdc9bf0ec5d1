use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use quakesway_sim::injury::Severity;
use quakesway_sim::runner::Frame;
use quakesway_sim::scenario::ResolvedScenario;

use super::{Command, RunHandle, RunProgress, RunRequest, RunResult, WorkerMessage};

/// Where the current run stands, as the UI shows it.
#[derive(Clone, Debug, PartialEq)]
pub enum RunStatus {
    /// No run yet.
    Idle,
    /// The worker is loading the ground motion and building controllers.
    Preparing,
    /// Stepping.
    Running,
    /// Paused.
    Paused,
    /// Completed; the results are in [`RunView::result`].
    Finished,
    /// Cancelled; nothing was written.
    Cancelled,
    /// Could not start, or failed; the message says why.
    Failed(String),
}

impl RunStatus {
    /// Whether a worker is alive.
    pub fn is_active(&self) -> bool {
        matches!(self, Self::Preparing | Self::Running | Self::Paused)
    }
}

/// The UI side of runs: the handle to the worker, the latest progress and
/// snapshot, the finished result and the time cursor. Runtime state only.
#[derive(Debug)]
pub struct RunView {
    handle: Option<RunHandle>,
    /// Where the run stands.
    pub status: RunStatus,
    /// The latest progress.
    pub progress: Option<RunProgress>,
    /// The latest snapshot while running.
    pub live_frame: Option<Frame>,
    /// The scenario being run or last run.
    pub scenario: Option<Arc<ResolvedScenario>>,
    /// The last completed run.
    pub result: Option<RunResult>,
    /// The time shown in the plan view when scrubbing, s.
    pub cursor_secs: f64,
    /// Whether the plan view shows the run (rather than only the design).
    pub show_run: bool,
    /// Whether the cursor advances by itself.
    pub playing: bool,
    /// Simulated seconds per wall second while playing: 0.01 to 1, so that
    /// a contact of a few milliseconds can be watched.
    pub playback_speed: f64,
    /// The scratch folder of the current run, removed unless it completes.
    pub scratch_dir: Option<PathBuf>,
    /// Snapshots received in this run.
    pub snapshots: u64,
    /// When the last snapshot came.
    pub last_snapshot_at: Option<Instant>,
    /// When Cancel was pressed, to report how quickly the worker stopped.
    pub cancel_requested_at: Option<Instant>,
    /// How long the last cancel took, s.
    pub cancel_latency_secs: Option<f64>,
    /// Optional outputs of the current run that could not be set up.
    pub notes: Vec<String>,
}

impl Default for RunView {
    fn default() -> Self {
        Self {
            handle: None,
            status: RunStatus::Idle,
            progress: None,
            live_frame: None,
            scenario: None,
            result: None,
            cursor_secs: 0.0,
            show_run: true,
            playing: false,
            playback_speed: 1.0,
            scratch_dir: None,
            snapshots: 0,
            last_snapshot_at: None,
            cancel_requested_at: None,
            cancel_latency_secs: None,
            notes: Vec::new(),
        }
    }
}

impl RunView {
    /// Starts a run; any previous run is shut down first.
    pub fn start(&mut self, request: RunRequest, repaint: impl Fn() + Send + Sync + 'static) {
        self.handle = None;
        self.live_frame = None;
        self.progress = None;
        self.snapshots = 0;
        self.scratch_dir = None;
        self.cancel_requested_at = None;
        self.cancel_latency_secs = None;
        self.notes.clear();
        self.playing = false;
        self.show_run = true;
        match RunHandle::spawn(request, repaint) {
            Ok(handle) => {
                self.handle = Some(handle);
                self.status = RunStatus::Preparing;
            }
            Err(e) => self.status = RunStatus::Failed(format!("cannot start the run thread: {e}")),
        }
    }

    /// Sends a command to the worker.
    pub fn command(&mut self, command: Command) {
        let Some(handle) = &self.handle else {
            return;
        };
        handle.send(command);
        match command {
            Command::Pause => self.status = RunStatus::Paused,
            Command::Resume => self.status = RunStatus::Running,
            Command::Cancel | Command::Shutdown => {
                self.cancel_requested_at.get_or_insert_with(Instant::now);
            }
        }
    }

    /// Takes in whatever the worker sent since the last frame.
    pub fn poll(&mut self) {
        let mut done = false;
        while let Some(message) = self.handle.as_ref().and_then(RunHandle::try_recv) {
            match message {
                WorkerMessage::Started {
                    scenario,
                    scratch_dir,
                    notes,
                } => {
                    self.notes = notes;
                    self.scenario = Some(scenario);
                    self.scratch_dir = Some(scratch_dir);
                    if self.status == RunStatus::Preparing {
                        self.status = RunStatus::Running;
                    }
                }
                WorkerMessage::Progress(p) => {
                    if self.status.is_active() && self.status != RunStatus::Paused {
                        self.status = RunStatus::Running;
                    }
                    self.progress = Some(p);
                }
                WorkerMessage::Snapshot(frame) => {
                    self.snapshots += 1;
                    self.last_snapshot_at = Some(Instant::now());
                    self.cursor_secs = frame.time_secs;
                    self.live_frame = Some(*frame);
                }
                WorkerMessage::Finished(result) => {
                    // The last report came before the end: show the whole
                    // run, at its overall speed, with nothing left.
                    let duration_secs = result.summary.duration_secs;
                    self.progress = Some(RunProgress {
                        sim_secs: duration_secs,
                        duration_secs,
                        speed: duration_secs / result.wall_secs.max(f64::MIN_POSITIVE),
                        eta_secs: 0.0,
                        paused: false,
                    });
                    self.cursor_secs = result.frames.end_secs();
                    self.scenario = Some(result.scenario.clone());
                    self.result = Some(*result);
                    self.status = RunStatus::Finished;
                    done = true;
                }
                // A stopped run has no speed or ETA any more.
                WorkerMessage::Cancelled => {
                    self.status = RunStatus::Cancelled;
                    self.progress = None;
                    done = true;
                }
                WorkerMessage::Failed(e) => {
                    self.status = RunStatus::Failed(e);
                    self.progress = None;
                    done = true;
                }
            }
        }
        if done {
            // Joins the worker, which has sent its last message.
            self.handle = None;
            self.live_frame = None;
            if let Some(at) = self.cancel_requested_at.take() {
                self.cancel_latency_secs = Some(at.elapsed().as_secs_f64());
            }
        } else if self.handle.as_ref().is_some_and(RunHandle::is_finished) && self.status.is_active() {
            self.handle = None;
            self.status = RunStatus::Failed("the run thread stopped unexpectedly".to_owned());
        }
    }

    /// The frame the plan view shows: the live one while running, else the
    /// finished run's frame at the cursor.
    pub fn frame_to_show(&self) -> Option<&Frame> {
        if !self.show_run {
            return None;
        }
        if self.status.is_active() {
            return self.live_frame.as_ref();
        }
        self.result.as_ref().and_then(|r| r.frames.at(self.cursor_secs))
    }

    /// Each operator's injury severity, in scenario order, while the plan
    /// view shows a finished run (during a run the findings are not known
    /// yet).
    pub fn severities_to_show(&self) -> Option<Vec<Severity>> {
        if !self.show_run || self.status.is_active() {
            return None;
        }
        let result = self.result.as_ref()?;
        Some(result.summary.operators.iter().map(|o| o.injury.severity).collect())
    }
}
