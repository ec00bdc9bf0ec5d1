use std::sync::Arc;
use std::sync::mpsc;
use std::time::Instant;

use anyhow::Context as _;
use quakesway_sim::runner::{NullSink, Simulation, Summary};
use quakesway_sim::scenario::ResolvedScenario;

/// Runs `scenario` once on each of `pools`, all at once: one on this
/// thread and each other on a thread of its own, let go together once all
/// have started. Returns the slowest run's wall time, s, and the runs'
/// summaries in the order of `pools`. With one pool it is one run, here.
pub(super) fn run(
    scenario: &Arc<ResolvedScenario>,
    pools: &[Arc<rayon::ThreadPool>],
) -> anyhow::Result<(f64, Vec<Summary>)> {
    let mut sims = Vec::with_capacity(pools.len());
    for pool in pools {
        let mut sim = Simulation::new(Arc::clone(scenario))?;
        sim.set_thread_pool(Arc::clone(pool));
        sims.push(sim);
    }
    let timed = |mut sim: Simulation| {
        let started = Instant::now();
        let summary = sim.run(&mut NullSink, u64::MAX, |_| true);
        (started.elapsed().as_secs_f64(), summary)
    };
    let mut sims = sims.into_iter();
    let first = sims.next().context("no pool to run on")?;
    std::thread::scope(|scope| {
        let mut started = Vec::with_capacity(sims.len());
        for (i, sim) in sims.enumerate() {
            // Each waits for its go; if a later thread cannot start, the
            // gos are dropped unsent and the ones started end at once.
            let (go, wait) = mpsc::sync_channel::<()>(1);
            let handle = std::thread::Builder::new()
                .name(format!("quakesway-bench-at-once-{}", i + 1))
                .spawn_scoped(scope, move || wait.recv().ok().map(|()| timed(sim)))
                .context("cannot start a benchmark thread")?;
            started.push((go, handle));
        }
        for (go, _) in &started {
            go.send(()).context("a benchmark thread ended before its start")?;
        }
        let (mut slowest_secs, summary) = timed(first);
        let mut summaries = Vec::with_capacity(pools.len());
        summaries.push(summary);
        for (_, handle) in started {
            let joined = handle
                .join()
                .map_err(|_| anyhow::anyhow!("a benchmark thread panicked"))?;
            let (secs, summary) = joined.context("a benchmark thread did not run")?;
            slowest_secs = slowest_secs.max(secs);
            summaries.push(summary);
        }
        Ok((slowest_secs, summaries))
    })
}
