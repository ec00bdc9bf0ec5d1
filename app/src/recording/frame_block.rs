use quakesway_sim::contact::{ActiveContact, ContactKey};
use quakesway_sim::runner::{Event, Frame, OperatorFrame};

/// Frames and events as the simulation thread hands them to the recording
/// worker: plain copies, so that the run pays little more than a `memcpy`.
///
/// An output-rate frame holds every operator; an extra frame, logged
/// because contacts are active, holds only the operators in contact (the
/// others move smoothly and are shown at the output rate).
#[derive(Clone, Debug, Default)]
pub(crate) struct FrameBlock {
    /// Simulated time of each frame, s.
    pub times_secs: Vec<f64>,
    /// Whether each frame is on the output rate.
    pub on_output_rate: Vec<bool>,
    /// Operators in the scenario.
    pub operator_count: usize,
    /// Operators (index, state) of every frame, frame after frame.
    pub entries: Vec<(usize, OperatorFrame)>,
    /// End of each frame's operators in [`Self::entries`].
    pub entry_ends: Vec<usize>,
    /// Every active contact of every frame.
    pub contacts: Vec<ActiveContact>,
    /// End of each frame's contacts in [`Self::contacts`].
    pub contact_ends: Vec<usize>,
    /// Events since the previous block.
    pub events: Vec<Event>,
    involved: Vec<usize>,
}

impl FrameBlock {
    /// An empty block for `operator_count` operators, with room for
    /// `frames` frames and `entries` operator states (so that filling it
    /// never reallocates).
    pub fn with_capacity(operator_count: usize, frames: usize, entries: usize) -> Self {
        Self {
            times_secs: Vec::with_capacity(frames),
            on_output_rate: Vec::with_capacity(frames),
            operator_count,
            entries: Vec::with_capacity(entries),
            entry_ends: Vec::with_capacity(frames),
            contacts: Vec::with_capacity(frames),
            contact_ends: Vec::with_capacity(frames),
            events: Vec::new(),
            involved: Vec::with_capacity(operator_count.min(64)),
        }
    }

    /// Empties the block, keeping its memory for the next one.
    pub fn clear(&mut self) {
        self.times_secs.clear();
        self.on_output_rate.clear();
        self.entries.clear();
        self.entry_ends.clear();
        self.contacts.clear();
        self.contact_ends.clear();
        self.events.clear();
    }

    /// Appends a frame. A frame that does not hold every operator (never, from
    /// the runner) is left out rather than misalign the block.
    pub fn push(&mut self, frame: &Frame) {
        if frame.operators.len() != self.operator_count {
            return;
        }
        self.times_secs.push(frame.time_secs);
        self.on_output_rate.push(frame.on_output_rate);
        if frame.on_output_rate {
            self.entries.extend(frame.operators.iter().cloned().enumerate());
        } else {
            self.involved.clear();
            for c in &frame.contacts {
                self.involved.push(c.key.first().operator as usize);
                if let ContactKey::Pair(_, b) = c.key {
                    self.involved.push(b.operator as usize);
                }
            }
            self.involved.sort_unstable();
            self.involved.dedup();
            for &i in &self.involved {
                if let Some(o) = frame.operators.get(i) {
                    self.entries.push((i, o.clone()));
                }
            }
        }
        self.entry_ends.push(self.entries.len());
        self.contacts.extend_from_slice(&frame.contacts);
        self.contact_ends.push(self.contacts.len());
    }

    /// Frames held.
    pub fn len(&self) -> usize {
        self.times_secs.len()
    }

    /// Whether there is nothing to send.
    pub fn is_empty(&self) -> bool {
        self.times_secs.is_empty() && self.events.is_empty()
    }

    /// The operators of frame `f`.
    pub fn entries_of(&self, f: usize) -> &[(usize, OperatorFrame)] {
        let start = if f == 0 { 0 } else { self.entry_ends[f - 1] };
        &self.entries[start..self.entry_ends[f]]
    }

    /// The contacts of frame `f`.
    pub fn contacts_of(&self, f: usize) -> &[ActiveContact] {
        let start = if f == 0 { 0 } else { self.contact_ends[f - 1] };
        &self.contacts[start..self.contact_ends[f]]
    }
}
