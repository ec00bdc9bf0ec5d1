use std::sync::Arc;

use anyhow::Context as _;
use quakesway_sim::runner::{FrameSink, Simulation, Summary};
use quakesway_sim::scenario::ResolvedScenario;

/// Runs a resolved scenario to its end (or until `keep_going` says stop,
/// asked about every 50 ms of simulated time with the time reached): the one
/// path from a scenario to its summary that `quakesway run` and every case
/// of `quakesway study run` take.
///
/// Without a pool the operators advance on the calling thread (or rayon's
/// global pool for large crowds); the results are the same on any pool.
pub fn simulate(
    scenario: Arc<ResolvedScenario>,
    sink: &mut dyn FrameSink,
    pool: Option<Arc<rayon::ThreadPool>>,
    mut keep_going: impl FnMut(f64) -> bool + Send,
) -> anyhow::Result<Summary> {
    let check_every = (0.05 / scenario.scenario.dt_secs).max(1.0) as u64;
    let mut sim = Simulation::new(scenario).context("cannot build the balance controllers")?;
    if let Some(pool) = pool {
        sim.set_thread_pool(pool);
    }
    Ok(sim.run(sink, check_every, |sim| keep_going(sim.time_secs())))
}
