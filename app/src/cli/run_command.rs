use std::path::PathBuf;
use std::sync::Arc;

use anyhow::Context as _;
use quakesway_sim::runner::FrameSink;
use quakesway_sim::scenario::ResolvedScenario;

use super::scenario_run::simulate;

use crate::output::{RunProgress, TimeseriesSink, text_summary, write_atomically};
use crate::recording::{FanOutSink, RecordingOptions, RecordingTarget, RerunSink, ViewerUnavailable};

/// Arguments of `quakesway run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// The scenario file (RON, or JSON for .json).
    pub scenario: PathBuf,
    /// Where to write summary.json and timeseries.csv [default: out/<scenario file stem>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Do not write timeseries.csv (large for big crowds).
    #[arg(long)]
    pub no_timeseries: bool,
    /// Worker threads for large crowds [default: all cores]; results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// No progress bar and no text summary.
    #[arg(long, short)]
    pub quiet: bool,
    /// Save a Rerun recording to FILE (`-` for standard output), written
    /// atomically when the run ends; open it with `rerun FILE`.
    #[arg(long, value_name = "FILE", help_heading = "Recording")]
    pub rrd: Option<PathBuf>,
    /// Stream the run live to a newly spawned Rerun viewer (`rerun` on PATH).
    #[arg(long, help_heading = "Recording")]
    pub spawn: bool,
    /// Stream the run live to a running Rerun viewer (put it after the scenario, or write
    /// --connect=URL) [default URL: rerun+http://127.0.0.1:9876/proxy; host:port also works].
    #[arg(
        long,
        value_name = "URL",
        num_args = 0..=1,
        default_missing_value = "",
        help_heading = "Recording"
    )]
    pub connect: Option<String>,
    /// Record every simulation step around a lively contact (one that starts, or whose overlap
    /// or force changes), not only the output-rate frames.
    #[arg(
        long,
        value_name = "BOOL",
        default_value_t = true,
        action = clap::ArgAction::Set,
        help_heading = "Recording"
    )]
    pub every_step_during_contact: bool,
    /// How much of the approach to a contact is recorded at step resolution before it starts, s.
    #[arg(long, value_name = "SECS", default_value_t = 0.02, help_heading = "Recording")]
    pub pre_roll_secs: f64,
    /// The absolute view: the room moves with the floor's displacement (from the record by
    /// baseline-corrected double integration).
    #[arg(long, help_heading = "Recording")]
    pub absolute: bool,
    /// LZ4-compress the --rrd recording: 31-45 % smaller, up to about 15 % slower.
    #[arg(long, help_heading = "Recording")]
    pub compress: bool,
    /// Recording id, to add this run to an existing recording [default: random].
    #[arg(long, value_name = "ID", help_heading = "Recording")]
    pub recording_id: Option<String>,
}

impl RunArgs {
    /// The recording targets asked for, in the order file, spawn, connect.
    fn recording_targets(&self) -> Vec<RecordingTarget> {
        let mut targets = Vec::new();
        if let Some(rrd) = &self.rrd {
            targets.push(if rrd.as_os_str() == "-" {
                RecordingTarget::Stdout
            } else {
                RecordingTarget::File(rrd.clone())
            });
        }
        if self.spawn {
            targets.push(RecordingTarget::Spawn);
        }
        if let Some(url) = &self.connect {
            targets.push(RecordingTarget::Connect((!url.trim().is_empty()).then(|| url.clone())));
        }
        targets
    }

    fn recording_options(&self, targets: usize) -> anyhow::Result<RecordingOptions> {
        if !(self.pre_roll_secs.is_finite() && (0.0..=1.0).contains(&self.pre_roll_secs)) {
            anyhow::bail!("--pre-roll-secs {}: must be between 0 and 1 s", self.pre_roll_secs);
        }
        Ok(RecordingOptions {
            every_step_during_contact: self.every_step_during_contact,
            pre_roll_secs: self.pre_roll_secs,
            absolute_view: self.absolute,
            compress: self.compress,
            // Several targets of one run are one recording.
            recording_id: self
                .recording_id
                .clone()
                .or_else(|| (targets > 1).then(|| rerun::external::re_log_types::RecordingId::random().to_string())),
            ..RecordingOptions::default()
        })
    }
}

/// Starts the recordings; a viewer that cannot be reached is a warning, not an error.
fn start_recordings(args: &RunArgs) -> anyhow::Result<Vec<RerunSink>> {
    let targets = args.recording_targets();
    let options = args.recording_options(targets.len())?;
    let mut sinks = Vec::new();
    for target in targets {
        if let RecordingTarget::File(path) = &target
            && let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty())
        {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("cannot create the directory for the recording {}", dir.display()))?;
        }
        match RerunSink::new(target, options.clone()) {
            Ok(sink) => {
                if let Some(url) = sink.joined_viewer() {
                    eprintln!("note: --spawn streams into the Rerun viewer already running at {url}, not a new one");
                }
                sinks.push(sink);
            }
            Err(err) if err.is::<ViewerUnavailable>() => {
                eprintln!("warning: {err:#}; the run goes on without it");
            }
            Err(err) => return Err(err),
        }
    }
    Ok(sinks)
}

/// `quakesway run`.
pub fn run(args: &RunArgs) -> anyhow::Result<()> {
    let scenario = ResolvedScenario::from_path(&args.scenario)?;
    for w in &scenario.warnings {
        eprintln!("warning: {w} in {}", args.scenario.display());
    }
    let out = match &args.out {
        Some(dir) => dir.clone(),
        None => PathBuf::from("out").join(args.scenario.file_stem().unwrap_or_default()),
    };
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create the output directory {}", out.display()))?;
    // With the recording on standard output, the text goes to standard error.
    let text_to_stderr = args.rrd.as_deref().is_some_and(|p| p.as_os_str() == "-");
    let scenario = Arc::new(scenario);

    let mut timeseries = if args.no_timeseries {
        None
    } else {
        Some(TimeseriesSink::create(&out.join("timeseries.csv"))?)
    };
    let mut recordings = start_recordings(args)?;
    let progress = RunProgress::new(scenario.duration_secs, args.quiet);
    let mut sink = FanOutSink::new();
    if let Some(t) = timeseries.as_mut() {
        sink.push(t as &mut dyn FrameSink);
    }
    for r in &mut recordings {
        sink.push(r as &mut dyn FrameSink);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .thread_name(|i| format!("quakesway-step-{i}"))
        .build()
        .context("cannot start the worker threads")?;
    let summary = simulate(scenario.clone(), &mut sink, Some(Arc::new(pool)), |time_secs| {
        progress.update(time_secs);
        true
    })?;
    drop(sink);
    progress.finish();
    let wall = progress.elapsed_secs();

    let json = serde_json::to_string_pretty(&summary).context("cannot serialise the summary")?;
    write_atomically(&out.join("summary.json"), json.as_bytes())?;
    if let Some(t) = timeseries {
        t.finish()?;
    }
    let mut saved = Vec::new();
    for r in recordings {
        let target = r.target().clone();
        match r.finish() {
            Ok(()) => saved.push(target),
            Err(err) if err.is::<ViewerUnavailable>() => eprintln!("warning: {err:#}"),
            Err(err) => return Err(err),
        }
    }
    if !args.quiet {
        let mut text = text_summary(&summary);
        text.push_str(&format!(
            "{:.2} s simulated in {wall:.2} s wall time; results in {}\n",
            summary.duration_secs,
            out.display()
        ));
        for target in saved.iter().filter(|t| matches!(t, RecordingTarget::File(_))) {
            text.push_str(&format!("recording saved to {target}\n"));
        }
        if text_to_stderr {
            eprint!("{text}");
        } else {
            print!("{text}");
        }
    }
    Ok(())
}
