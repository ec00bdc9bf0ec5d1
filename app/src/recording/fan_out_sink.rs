use quakesway_sim::runner::{Event, Frame, FrameSink, Summary};
use quakesway_sim::scenario::ResolvedScenario;

/// Feeds a run to any number of sinks (the time series file, recordings,
/// the editor). Each sink gets the output-rate frames, and the extra frames
/// during contacts only if it asks for them.
#[derive(Default)]
pub struct FanOutSink<'a> {
    sinks: Vec<&'a mut dyn FrameSink>,
}

impl<'a> FanOutSink<'a> {
    /// No sinks yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a sink.
    pub fn push(&mut self, sink: &'a mut dyn FrameSink) {
        self.sinks.push(sink);
    }

    /// How many sinks there are.
    pub fn len(&self) -> usize {
        self.sinks.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.sinks.is_empty()
    }
}

impl FrameSink for FanOutSink<'_> {
    fn begin(&mut self, scenario: &ResolvedScenario) {
        for sink in &mut self.sinks {
            sink.begin(scenario);
        }
    }

    fn frame(&mut self, frame: &Frame) {
        for sink in &mut self.sinks {
            if frame.is_for(&**sink) {
                sink.frame(frame);
            }
        }
    }

    fn event(&mut self, event: &Event) {
        for sink in &mut self.sinks {
            sink.event(event);
        }
    }

    fn every_step_during_contact(&self) -> bool {
        self.sinks.iter().any(|s| s.every_step_during_contact())
    }

    fn every_step(&self) -> bool {
        self.sinks.iter().any(|s| s.every_step())
    }

    fn end(&mut self, summary: &Summary) {
        for sink in &mut self.sinks {
            sink.end(summary);
        }
    }
}
