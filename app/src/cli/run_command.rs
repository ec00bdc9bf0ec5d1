use std::path::PathBuf;
use std::sync::Arc;

use anyhow::Context as _;
use quakesway_sim::runner::{FrameSink, NullSink, Simulation, TeeSink};
use quakesway_sim::scenario::ResolvedScenario;

use crate::output::{RunProgress, TimeseriesSink, text_summary, write_atomically};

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
    let scenario = Arc::new(scenario);
    let mut sim = Simulation::new(scenario.clone()).context("cannot build the balance controllers")?;
    let progress = RunProgress::new(scenario.duration_secs, args.quiet);

    let mut timeseries = if args.no_timeseries {
        None
    } else {
        Some(TimeseriesSink::create(&out.join("timeseries.csv"))?)
    };
    let mut null = NullSink;
    let mut sink = TeeSink {
        first: match timeseries.as_mut() {
            Some(t) => t as &mut dyn FrameSink,
            None => &mut null,
        },
        second: &mut NullSink,
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .thread_name(|i| format!("quakesway-step-{i}"))
        .build()
        .context("cannot start the worker threads")?;
    sim.set_thread_pool(Arc::new(pool));
    let check_every = (0.05 / scenario.scenario.dt_secs).max(1.0) as u64;
    let summary = sim.run(&mut sink, check_every, |sim| {
        progress.update(sim.time_secs());
        true
    });
    progress.finish();
    let wall = progress.elapsed_secs();

    let json = serde_json::to_string_pretty(&summary).context("cannot serialise the summary")?;
    write_atomically(&out.join("summary.json"), json.as_bytes())?;
    if let Some(t) = timeseries {
        t.finish()?;
    }
    if !args.quiet {
        print!("{}", text_summary(&summary));
        println!(
            "{:.2} s simulated in {wall:.2} s wall time; results in {}",
            summary.duration_secs,
            out.display()
        );
    }
    Ok(())
}
