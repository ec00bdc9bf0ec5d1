use quakesway_sim::contact::ActiveContact;
use quakesway_sim::runner::{Event, Frame, OperatorFrame};

/// Frames and events as the simulation thread hands them to the recording
/// worker: plain copies, so that the run pays little more than a `memcpy`.
///
/// An output-rate frame holds every operator; an extra frame holds only the
/// operators the sink chose: those in a lively contact (an impact, not a
/// body resting on something), or about to be in one (the pre-roll before a
/// contact starts). The others move smoothly and are shown at the output rate.
#[derive(Clone, Debug, Default)]
pub(crate) struct FrameBlock {
    /// Simulated time of each frame, s.
    pub times_secs: Vec<f64>,
    /// Whether each frame is on the output rate.
    pub on_output_rate: Vec<bool>,
    /// Whether each frame is a step of the pre-roll before a contact: it
    /// holds operators and no contacts.
    pub pre_roll: Vec<bool>,
    /// Operators in the scenario.
    pub operator_count: usize,
    /// Operators (index, state) of every frame, frame after frame.
    pub entries: Vec<(usize, OperatorFrame)>,
    /// End of each frame's operators in [`Self::entries`].
    pub entry_ends: Vec<usize>,
    /// Every active contact of every frame.
    pub contacts: Vec<ActiveContact>,
    /// Whether each contact of [`Self::contacts`] is lively (see
    /// [`super::RerunSink`]): a resting contact is logged at the output rate only.
    pub contact_lively: Vec<bool>,
    /// End of each frame's contacts in [`Self::contacts`].
    pub contact_ends: Vec<usize>,
    /// Events since the previous block.
    pub events: Vec<Event>,
}

impl FrameBlock {
    /// An empty block for `operator_count` operators, with room for
    /// `frames` frames and `entries` operator states (so that filling it
    /// never reallocates).
    pub fn with_capacity(operator_count: usize, frames: usize, entries: usize) -> Self {
        Self {
            times_secs: Vec::with_capacity(frames),
            on_output_rate: Vec::with_capacity(frames),
            pre_roll: Vec::with_capacity(frames),
            operator_count,
            entries: Vec::with_capacity(entries),
            entry_ends: Vec::with_capacity(frames),
            contacts: Vec::with_capacity(frames),
            contact_lively: Vec::with_capacity(frames),
            contact_ends: Vec::with_capacity(frames),
            events: Vec::new(),
        }
    }

    /// Empties the block, keeping its memory for the next one.
    pub fn clear(&mut self) {
        self.times_secs.clear();
        self.on_output_rate.clear();
        self.pre_roll.clear();
        self.entries.clear();
        self.entry_ends.clear();
        self.contacts.clear();
        self.contact_lively.clear();
        self.contact_ends.clear();
        self.events.clear();
    }

    /// Appends a frame: every operator of an output-rate frame, and of
    /// another frame those in `involved`; its contacts with their liveliness
    /// `lively` (one per contact; none for a pre-roll frame, whose contacts
    /// are left out). A frame that does not hold every operator (never, from
    /// the runner) is left out rather than misalign the block.
    pub fn push(&mut self, frame: &Frame, involved: &[usize], lively: Option<&[bool]>) {
        if frame.operators.len() != self.operator_count {
            return;
        }
        self.times_secs.push(frame.time_secs);
        self.on_output_rate.push(frame.on_output_rate);
        self.pre_roll.push(lively.is_none());
        if frame.on_output_rate {
            self.entries.extend(frame.operators.iter().cloned().enumerate());
        } else {
            for &i in involved {
                if let Some(o) = frame.operators.get(i) {
                    self.entries.push((i, o.clone()));
                }
            }
        }
        self.entry_ends.push(self.entries.len());
        if let Some(lively) = lively {
            self.contacts.extend_from_slice(&frame.contacts);
            self.contact_lively.extend_from_slice(lively);
        }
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

    /// The contacts of frame `f`, and whether each is lively.
    pub fn contacts_of(&self, f: usize) -> (&[ActiveContact], &[bool]) {
        let start = if f == 0 { 0 } else { self.contact_ends[f - 1] };
        let end = self.contact_ends[f];
        (&self.contacts[start..end], &self.contact_lively[start..end])
    }
}
