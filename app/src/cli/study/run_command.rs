use std::path::PathBuf;

use anyhow::{Context as _, bail};
use quakesway_sim::study::CasePlan;
use rayon::prelude::*;

use super::{ResultDir, Shard, StudyManifest, StudyProgress, case_runner::run_case};

/// Arguments of `quakesway study run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// The study file (RON, or JSON for .json).
    pub study: PathBuf,
    /// The output directory; shards of one study share it.
    #[arg(long)]
    pub out: PathBuf,
    /// Run only the cases whose id is I modulo N (0 ≤ I < N). Without it, the
    /// shard comes from a Slurm, Kubernetes or AWS Batch array job's variables.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// A Kubernetes Indexed Job's completions, for JOB_COMPLETION_INDEX [default: $JOB_COMPLETIONS].
    #[arg(long, value_name = "N")]
    pub completions: Option<u64>,
    /// Worker threads, one case each [default: all cores]; results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run again the cases that failed before (after a fix, say); without it
    /// a failed case is done, as it would fail the same way again.
    #[arg(long)]
    pub retry_failed: bool,
    /// Run at most this many of the shard's unfinished cases, then stop (for trials).
    #[arg(long, value_name = "N")]
    pub limit: Option<u64>,
    /// No progress and no report.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `quakesway study run`.
pub fn run(args: &RunArgs) -> anyhow::Result<()> {
    let shard = match &args.shard {
        Some(text) => Shard::parse(text)?,
        None => Shard::from_env(|name| std::env::var(name).ok(), args.completions)?.unwrap_or(Shard::ALL),
    };
    let plan = CasePlan::new(&args.study)?;
    if plan.is_empty() {
        bail!("{} has no cases", args.study.display());
    }
    let dir = ResultDir::new(&args.out);
    dir.prepare(&StudyManifest::of(&plan))?;

    // Resuming: a case whose result is there, for this same case, is done
    // (a failed one too, unless --retry-failed: the run is deterministic).
    let mine: Vec<u64> = (0..plan.len()).filter(|id| shard.contains(*id)).collect();
    let finished: Vec<bool> = mine
        .par_iter()
        .map(|&id| -> anyhow::Result<bool> {
            let Some(existing) = dir.read_case(id)? else {
                return Ok(false);
            };
            let expected = plan.case(id);
            if expected.as_ref() != Some(&existing.case) {
                bail!(
                    "{} is case {id} of another study: use another --out",
                    dir.case_path(id).display()
                );
            }
            Ok(!(args.retry_failed && existing.failure.is_some()))
        })
        .collect::<anyhow::Result<_>>()?;
    let mut pending: Vec<u64> = mine
        .iter()
        .zip(&finished)
        .filter(|(_, f)| !**f)
        .map(|(id, _)| *id)
        .collect();
    if let Some(limit) = args.limit {
        pending.truncate(limit as usize);
    }
    let skipped = finished.iter().filter(|f| **f).count();
    if !args.quiet {
        eprintln!(
            "study {}: {} cases, shard {shard} has {}: {skipped} already done, {} to run",
            plan.name,
            plan.len(),
            mine.len(),
            pending.len()
        );
    }

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .thread_name(|i| format!("quakesway-case-{i}"))
        .build()
        .context("cannot start the worker threads")?;
    let progress = StudyProgress::new(pending.len() as u64, args.quiet);
    let failures: Vec<(u64, String)> = pool.install(|| {
        pending
            .par_iter()
            .map(|&id| -> anyhow::Result<Option<(u64, String)>> {
                let result = run_case(&plan, id)?;
                dir.write_case(&result)?;
                progress.case_done(result.failure.is_some());
                Ok(result.failure.map(|f| (id, f)))
            })
            .filter_map(Result::transpose)
            .collect::<anyhow::Result<Vec<_>>>()
    })?;
    progress.finish();
    if !args.quiet {
        for (id, reason) in failures.iter().take(20) {
            eprintln!("case {id} failed: {reason}");
        }
        if failures.len() > 20 {
            eprintln!("and {} more failed cases", failures.len() - 20);
        }
        eprintln!(
            "ran {} cases ({} failed) in {:.1} s; results in {}",
            pending.len(),
            failures.len(),
            progress.elapsed_secs(),
            dir.root().display()
        );
    }
    Ok(())
}
