use std::path::Path;

use quakesway_sim::runner::FrameSink;

use super::RunOptions;

/// An optional output a run feeds besides the editor and `timeseries.csv`:
/// a Rerun recording or a live viewer. It is finished only when the run
/// completes; a cancelled run drops it.
pub trait RunOutput: Send {
    /// The sink to feed.
    fn as_sink(&mut self) -> &mut dyn FrameSink;
    /// A name for messages, e.g. `Rerun viewer`.
    fn name(&self) -> &'static str;
    /// Whether it writes `run.rrd` into the scratch folder.
    fn records_rrd(&self) -> bool;
    /// Flushes and closes it.
    fn finish(self: Box<Self>) -> anyhow::Result<()>;
}

/// The optional outputs `options` ask for, and notes on any that could not
/// be set up (the run goes on without them).
pub(super) fn make_outputs(options: &RunOptions, scratch: &Path) -> (Vec<Box<dyn RunOutput>>, Vec<String>) {
    super::rerun_output::make(options, scratch)
}
