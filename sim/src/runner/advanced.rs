use super::StepEvents;
use crate::contact::OwnContacts;

/// What one operator did in one call of [`super::Simulation::step`]: its events,
/// each with the contact step of the window it came in, and how far from
/// its start its head went (for an operator alone in its window,
/// docs/step-control.md, the farthest of all its steps). Each operator
/// works these out on its own thread as it is advanced.
#[derive(Clone, Debug, Default)]
pub(super) struct Advanced {
    events: [(u64, StepEvents); Self::MOST_EVENTS],
    len: usize,
    pub(super) head_peak_m: f64,
    /// The body's [`super::step_control::StepControl::fastest_m2_s2`] as of the next window
    /// start (step control only); kept from call to call.
    pub(super) fastest_m2_s2: Option<f64>,
    /// Its contacts through a window it takes apart from everyone, kept
    /// from call to call once it has been apart: boxed, so that the others
    /// carry a pointer only through every pass over all of them.
    pub(super) own: Option<Box<OwnContacts>>,
}

impl Advanced {
    /// Walking start, goal, fall and landing: at most these four steps
    /// with events in one window (an operator alone in it cannot land, one
    /// apart from everyone can).
    const MOST_EVENTS: usize = 4;

    /// Nothing done yet, for a body whose fastest speed is `fastest_m2_s2`.
    pub(super) fn starting(fastest_m2_s2: Option<f64>) -> Self {
        Self {
            fastest_m2_s2,
            ..Self::default()
        }
    }

    pub(super) fn clear(&mut self) {
        self.len = 0;
        self.head_peak_m = 0.0;
    }

    /// Keeps the events of the `k`-th contact step of the window, if any.
    pub(super) fn push(&mut self, k: u64, events: StepEvents) {
        if events == StepEvents::default() {
            return;
        }
        if self.len < Self::MOST_EVENTS {
            self.events[self.len] = (k, events);
            self.len += 1;
        } else {
            // Not reached (see MOST_EVENTS); kept rather than lost.
            let last = &mut self.events[Self::MOST_EVENTS - 1].1;
            last.walking_started |= events.walking_started;
            last.reached_goal |= events.reached_goal;
            last.fell = last.fell.or(events.fell);
            last.down = last.down.or(events.down);
        }
    }

    pub(super) fn events(&self) -> &[(u64, StepEvents)] {
        &self.events[..self.len]
    }
}
