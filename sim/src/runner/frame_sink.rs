use super::{Event, Frame, Summary};
use crate::scenario::ResolvedScenario;

/// Where a run's output goes: a recording, a file, the editor. The runner
/// calls `begin` once, then `event` and `frame` as the run goes, then `end`.
///
/// `Send`, because a large crowd's run goes on on a worker of its thread
/// pool (see [`super::Simulation::run`]).
pub trait FrameSink: Send {
    /// Before the first step, with everything static about the run.
    fn begin(&mut self, _scenario: &ResolvedScenario) {}

    /// A frame at the output rate, or on every step while a contact is active
    /// when [`Self::every_step_during_contact`] says so.
    fn frame(&mut self, frame: &Frame);

    /// Something happened.
    fn event(&mut self, _event: &Event) {}

    /// Whether to receive every step while any contact is active.
    fn every_step_during_contact(&self) -> bool {
        false
    }

    /// Whether to receive every step, contact or not: for a sink that keeps
    /// the last few steps to show the approach to a contact once it starts.
    fn every_step(&self) -> bool {
        false
    }

    /// Whether to receive frames at all. A sink that keeps only events and
    /// the summary says no, and the runner then does not build them: a
    /// crowd's frame is every operator's state, and building one at the
    /// output rate was about 1.6 % of a 1000-operator benchmark's samples,
    /// on one thread while the others waited.
    fn wants_frames(&self) -> bool {
        true
    }

    /// After the last step.
    fn end(&mut self, _summary: &Summary) {}
}

/// A sink that keeps nothing: for benchmarks and summary-only runs.
#[derive(Clone, Copy, Debug, Default)]
pub struct NullSink;

impl FrameSink for NullSink {
    fn frame(&mut self, _frame: &Frame) {}
    fn wants_frames(&self) -> bool {
        false
    }
}

/// Feeds every frame and event to two sinks.
pub struct TeeSink<'a> {
    /// First sink.
    pub first: &'a mut dyn FrameSink,
    /// Second sink.
    pub second: &'a mut dyn FrameSink,
}

impl FrameSink for TeeSink<'_> {
    fn begin(&mut self, scenario: &ResolvedScenario) {
        self.first.begin(scenario);
        self.second.begin(scenario);
    }
    fn frame(&mut self, frame: &Frame) {
        if frame.is_for(&*self.first) {
            self.first.frame(frame);
        }
        if frame.is_for(&*self.second) {
            self.second.frame(frame);
        }
    }
    fn event(&mut self, event: &Event) {
        self.first.event(event);
        self.second.event(event);
    }
    fn every_step_during_contact(&self) -> bool {
        self.first.every_step_during_contact() || self.second.every_step_during_contact()
    }
    fn every_step(&self) -> bool {
        self.first.every_step() || self.second.every_step()
    }
    fn wants_frames(&self) -> bool {
        self.first.wants_frames() || self.second.wants_frames()
    }
    fn end(&mut self, summary: &Summary) {
        self.first.end(summary);
        self.second.end(summary);
    }
}
