use super::StepEvents;

/// What one operator did in one call of [`super::Simulation::step`]: its events,
/// each with the contact step of the window it came in, and how far from
/// its start its head went (for an operator alone in its window,
/// docs/step-control.md, the farthest of all its steps). Each operator
/// works these out on its own thread as it is advanced.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Advanced {
    events: [(u64, StepEvents); Self::MOST_EVENTS],
    len: usize,
    pub(super) head_peak_m: f64,
    /// The body's [`super::step_control::StepControl::fastest_m2_s2`] as of the next window
    /// start (step control only); kept from call to call.
    pub(super) fastest_m2_s2: Option<f64>,
}

impl Advanced {
    /// Walking start, goal and fall: an operator alone in a window cannot
    /// land, so it has at most these three steps with events.
    const MOST_EVENTS: usize = 3;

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
