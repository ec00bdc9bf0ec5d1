use std::path::PathBuf;
use std::sync::Arc;

use quakesway_sim::runner::{Frame, Summary};
use quakesway_sim::scenario::{ResolvedScenario, Scenario};

use super::FrameStore;

/// What the UI tells the run worker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// Stop stepping until [`Command::Resume`].
    Pause,
    /// Carry on after [`Command::Pause`].
    Resume,
    /// Stop the run; nothing is written.
    Cancel,
    /// The UI is going away: stop at once.
    Shutdown,
}

/// Options of one run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunOptions {
    /// Copy `summary.json`, `timeseries.csv` (and `run.rrd` when recorded)
    /// here when the run completes; nothing is written if it does not.
    pub out_dir: Option<PathBuf>,
    /// Stream the run to a Rerun viewer spawned for it.
    pub stream_to_rerun: bool,
    /// Record `run.rrd` for "Save .rrd" and for replaying in Rerun.
    pub record_rrd: bool,
    /// Most frames kept for scrubbing (0: [`FrameStore::DEFAULT_CAPACITY`]).
    pub max_frames: usize,
}

/// A run to do: the scenario with its room inline (so unsaved edits count),
/// and the file its relative paths are relative to.
#[derive(Clone, Debug)]
pub struct RunRequest {
    /// The scenario.
    pub scenario: Scenario,
    /// Where relative record paths start from (the scenario file, or a
    /// made-up file in the current folder for an unsaved scenario).
    pub path: PathBuf,
    /// Options.
    pub options: RunOptions,
}

/// How far a run has got.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunProgress {
    /// Simulated time reached, s.
    pub sim_secs: f64,
    /// Simulated time of the whole run, s.
    pub duration_secs: f64,
    /// Simulated seconds per wall-clock second, pauses left out.
    pub speed: f64,
    /// Wall-clock time left at this speed, s.
    pub eta_secs: f64,
    /// Whether the worker is paused.
    pub paused: bool,
}

impl RunProgress {
    /// Fraction done, 0-1.
    pub fn fraction(&self) -> f32 {
        if self.duration_secs > 0.0 {
            (self.sim_secs / self.duration_secs).clamp(0.0, 1.0) as f32
        } else {
            0.0
        }
    }
}

/// A completed run: what the results panels and exports need.
#[derive(Debug)]
pub struct RunResult {
    /// The scenario as run.
    pub scenario: Arc<ResolvedScenario>,
    /// The summary (`summary.json`).
    pub summary: Summary,
    /// Frames for the time slider.
    pub frames: FrameStore,
    /// The run's own folder holding `summary.json`, `timeseries.csv` and
    /// maybe `run.rrd`; removed when the result is dropped.
    pub scratch: tempfile::TempDir,
    /// Whether `run.rrd` was recorded.
    pub has_rrd: bool,
    /// Wall-clock time of the run, s.
    pub wall_secs: f64,
    /// Problems with the optional outputs (a viewer that did not start, say).
    pub notes: Vec<String>,
}

impl RunResult {
    /// The recording, when one was made.
    pub fn rrd_path(&self) -> Option<PathBuf> {
        self.has_rrd.then(|| self.scratch.path().join("run.rrd"))
    }
}

/// What the worker tells the UI.
#[derive(Debug)]
pub enum WorkerMessage {
    /// The scenario resolved and stepping begins.
    Started {
        /// The scenario as run.
        scenario: Arc<ResolvedScenario>,
        /// The run's scratch folder (removed if the run does not complete).
        scratch_dir: PathBuf,
        /// Optional outputs that could not be set up (a viewer that did not start).
        notes: Vec<String>,
    },
    /// Progress, a few times a second.
    Progress(RunProgress),
    /// The latest state, at most at display rate.
    Snapshot(Box<Frame>),
    /// The run completed.
    Finished(Box<RunResult>),
    /// The run was cancelled; nothing was written.
    Cancelled,
    /// The run could not start or failed.
    Failed(String),
}
