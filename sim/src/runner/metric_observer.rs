use super::Summary;
use crate::contact::ContactForces;

/// One step as the metric observers see it: the contact forces that act
/// over it. The operators' own state is not part of it: at a window start
/// those that take the whole window may already have been advanced
/// (docs/step-control.md), so a metric of their state is taken as they are
/// advanced, as the head displacement is.
#[derive(Clone, Copy, Debug)]
pub struct ObservedStep<'a> {
    /// When the step starts, s.
    pub time_secs: f64,
    /// How long it lasts, s: the forces act over `[time, time + dt]`.
    pub dt_secs: f64,
    /// The contact forces of the step.
    pub forces: &'a ContactForces,
}

/// A metric computed as the run goes and written into the summary: the
/// stage between the simulation and the sinks. New metrics are observers,
/// not fields of the runner's own bookkeeping.
pub trait MetricObserver: Send {
    /// Takes in one step.
    fn observe(&mut self, step: &ObservedStep<'_>);

    /// Writes what it has found so far into the summary. A run still in
    /// progress gets the findings up to now, so this must not change state.
    fn report(&self, summary: &mut Summary);
}
