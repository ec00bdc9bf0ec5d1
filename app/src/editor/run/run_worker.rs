use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::Context as _;
use crossbeam_channel::{Receiver, RecvTimeoutError, Sender};
use quakesway_sim::runner::{Frame, FrameSink, Simulation};
use quakesway_sim::scenario::ResolvedScenario;

use super::run_output::make_outputs;
use super::{Command, FrameStore, RunProgress, RunRequest, RunResult, WorkerMessage};
use crate::output::{AtomicFile, TimeseriesSink, write_atomically};

/// Steps between looks at the command channel: well under a millisecond of
/// work for a room of operators, so Cancel and Pause act at once.
const CHECK_EVERY_STEPS: u64 = 50;
/// Progress messages at most this often.
const PROGRESS_INTERVAL: Duration = Duration::from_millis(50);
/// Snapshots at most this often: about a display's refresh rate.
const SNAPSHOT_INTERVAL: Duration = Duration::from_millis(16);

/// How a run's scratch folder in the temporary folder is named:
/// `quakesway-run-<pid>-<random>`.
pub const SCRATCH_PREFIX: &str = "quakesway-run-";

/// What a run leaves in its folder and an export copies: the summary and
/// the time series always, the recording (last) when one was made.
pub const RESULT_FILES: [&str; 3] = ["summary.json", "timeseries.csv", "run.rrd"];

/// The body of the `quakesway-run` thread.
pub(super) fn run_worker(
    request: RunRequest,
    commands: &Receiver<Command>,
    messages: &Sender<WorkerMessage>,
    repaint: &(dyn Fn() + Send + Sync),
) {
    let outcome = run(request, commands, messages, repaint);
    let message = match outcome {
        Ok(Some(result)) => WorkerMessage::Finished(Box::new(result)),
        Ok(None) => WorkerMessage::Cancelled,
        Err(e) => WorkerMessage::Failed(format!("{e:#}")),
    };
    // The UI may be gone already; then nobody needs the answer.
    let _ = messages.send(message);
    repaint();
}

/// Runs to completion (`Some`) or cancellation (`None`).
fn run(
    request: RunRequest,
    commands: &Receiver<Command>,
    messages: &Sender<WorkerMessage>,
    repaint: &(dyn Fn() + Send + Sync),
) -> anyhow::Result<Option<RunResult>> {
    let scenario = Arc::new(ResolvedScenario::resolve(request.scenario, &request.path)?);
    let mut sim = Simulation::new(scenario.clone()).context("cannot build the balance controllers")?;
    let scratch = tempfile::Builder::new()
        // The process id lets the next editor remove it if this one is killed.
        .prefix(&format!("{SCRATCH_PREFIX}{}-", std::process::id()))
        .tempdir()
        .context("cannot create the run's scratch folder")?;
    let options = request.options;
    let mut timeseries = TimeseriesSink::create(&scratch.path().join("timeseries.csv"))?;
    let (mut outputs, mut notes) = make_outputs(&options, scratch.path());
    let capacity = if options.max_frames == 0 {
        FrameStore::DEFAULT_CAPACITY
    } else {
        options.max_frames
    };
    let mut editor = EditorSink {
        frames: FrameStore::new(capacity),
        messages,
        repaint,
        last_snapshot: None,
    };
    let _ = messages.send(WorkerMessage::Started {
        scenario: scenario.clone(),
        scratch_dir: scratch.path().to_owned(),
        notes: notes.clone(),
    });
    repaint();

    let mut control = Control {
        commands,
        messages,
        repaint,
        started: Instant::now(),
        paused_for: Duration::ZERO,
        last_progress: Instant::now(),
        paused: false,
        stop: false,
        duration_secs: scenario.duration_secs,
    };
    let summary = {
        let mut sinks: Vec<&mut dyn FrameSink> = vec![&mut editor, &mut timeseries];
        sinks.extend(outputs.iter_mut().map(|o| o.as_sink()));
        let mut fan_out = crate::recording::FanOutSink::new();
        for sink in sinks {
            fan_out.push(sink);
        }
        sim.run(&mut fan_out, CHECK_EVERY_STEPS, |sim| control.keep_going(sim))
    };
    if control.stop {
        // Dropping the sinks and the scratch folder removes every partial file.
        return Ok(None);
    }
    let wall_secs = control.active_secs();
    timeseries.finish()?;
    let json = serde_json::to_string_pretty(&summary).context("cannot serialise the summary")?;
    write_atomically(&scratch.path().join("summary.json"), json.as_bytes())?;
    let mut has_rrd = false;
    for output in outputs {
        let name = output.name();
        let records = output.records_rrd();
        match output.finish() {
            Ok(()) => has_rrd |= records,
            Err(e) => notes.push(format!("{name}: {e:#}")),
        }
    }
    if let Some(out_dir) = &options.out_dir {
        export_files(scratch.path(), out_dir, has_rrd)?;
    }
    let _ = messages.try_send(WorkerMessage::Progress(control.progress(summary.duration_secs)));
    Ok(Some(RunResult {
        scenario,
        summary,
        frames: editor.frames,
        scratch,
        has_rrd,
        wall_secs,
        notes,
    }))
}

/// Copies a completed run's files into `out_dir`, each atomically.
pub fn export_files(scratch: &Path, out_dir: &Path, with_rrd: bool) -> anyhow::Result<()> {
    std::fs::create_dir_all(out_dir).with_context(|| format!("cannot create {}", out_dir.display()))?;
    let names = if with_rrd {
        &RESULT_FILES[..]
    } else {
        &RESULT_FILES[..2]
    };
    for name in names {
        copy_atomically(&scratch.join(name), &out_dir.join(name))?;
    }
    Ok(())
}

/// Copies a file so that the destination appears only when complete.
pub fn copy_atomically(from: &Path, to: &Path) -> anyhow::Result<()> {
    let mut source = std::fs::File::open(from).with_context(|| format!("cannot read {}", from.display()))?;
    let mut file = AtomicFile::create(to)?;
    std::io::copy(&mut source, file.writer()).with_context(|| format!("cannot write {}", to.display()))?;
    file.commit()
}

/// Pause, resume and cancel between chunks of steps, and progress.
struct Control<'a> {
    commands: &'a Receiver<Command>,
    messages: &'a Sender<WorkerMessage>,
    repaint: &'a (dyn Fn() + Send + Sync),
    started: Instant,
    paused_for: Duration,
    last_progress: Instant,
    paused: bool,
    stop: bool,
    duration_secs: f64,
}

impl Control<'_> {
    fn apply(&mut self, command: Command) {
        match command {
            Command::Pause => self.paused = true,
            Command::Resume => self.paused = false,
            Command::Cancel | Command::Shutdown => self.stop = true,
        }
    }

    fn keep_going(&mut self, sim: &Simulation) -> bool {
        while let Ok(command) = self.commands.try_recv() {
            self.apply(command);
        }
        if self.paused && !self.stop {
            let since = Instant::now();
            self.send_progress(sim.time_secs());
            while self.paused && !self.stop {
                match self.commands.recv_timeout(Duration::from_millis(200)) {
                    Ok(command) => self.apply(command),
                    Err(RecvTimeoutError::Timeout) => {}
                    // The handle is gone without a word: nobody wants the run.
                    Err(RecvTimeoutError::Disconnected) => self.stop = true,
                }
            }
            self.paused_for += since.elapsed();
        }
        if self.stop {
            return false;
        }
        if self.last_progress.elapsed() >= PROGRESS_INTERVAL {
            self.send_progress(sim.time_secs());
        }
        true
    }

    fn active_secs(&self) -> f64 {
        (self.started.elapsed().saturating_sub(self.paused_for)).as_secs_f64()
    }

    fn progress(&self, sim_secs: f64) -> RunProgress {
        let wall = self.active_secs();
        let speed = if wall > 0.0 { sim_secs / wall } else { 0.0 };
        let eta_secs = if speed > 0.0 {
            (self.duration_secs - sim_secs).max(0.0) / speed
        } else {
            f64::INFINITY
        };
        RunProgress {
            sim_secs,
            duration_secs: self.duration_secs,
            speed,
            eta_secs,
            paused: self.paused,
        }
    }

    fn send_progress(&mut self, sim_secs: f64) {
        self.last_progress = Instant::now();
        if self
            .messages
            .try_send(WorkerMessage::Progress(self.progress(sim_secs)))
            .is_ok()
        {
            (self.repaint)();
        }
    }
}

/// Keeps frames for scrubbing and sends throttled snapshots to the UI.
struct EditorSink<'a> {
    frames: FrameStore,
    messages: &'a Sender<WorkerMessage>,
    repaint: &'a (dyn Fn() + Send + Sync),
    last_snapshot: Option<Instant>,
}

impl FrameSink for EditorSink<'_> {
    fn frame(&mut self, frame: &Frame) {
        if !frame.on_output_rate {
            return;
        }
        self.frames.push(frame);
        if self.last_snapshot.is_none_or(|t| t.elapsed() >= SNAPSHOT_INTERVAL) {
            self.last_snapshot = Some(Instant::now());
            // A full queue means the UI is behind: skip this one, a newer one follows.
            if self
                .messages
                .try_send(WorkerMessage::Snapshot(Box::new(frame.clone())))
                .is_ok()
            {
                (self.repaint)();
            }
        }
    }
}
