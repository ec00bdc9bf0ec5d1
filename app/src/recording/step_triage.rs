use std::collections::VecDeque;

use quakesway_sim::contact::ContactKey;
use quakesway_sim::runner::Frame;

/// Decides, on the simulation thread, which steps between output frames a
/// recording keeps, and of which operators.
///
/// A contact is *lively* while it changes faster than the output rate can
/// show: it has just begun, or at its closing speed its overlap would change
/// by itself within [`Self::LIVELY_TIMESCALE_SECS`], or its force would. That
/// is an impact (an 18 kN head strike rises in a few milliseconds). A contact
/// that is not lively rests or rolls (a downed operator's foot on a console,
/// a hip on the floor as the body settles), and is kept at the output rate
/// only: its steps would add megabytes and show nothing the output rate does
/// not. A contact also stays lively while its force keeps setting a new
/// peak within [`Self::LIVELY_TIMESCALE_SECS`] of changing fast, so that the
/// step of an impact's peak, where the force stands still for an instant,
/// is kept and the recorded peak is the run's.
///
/// Steps with a lively contact are kept for the operators in lively
/// contacts, and so are the [`Self::new`]`(pre_roll_secs)` of steps before
/// it (the pre-roll), so that the approach is there at step resolution and a
/// plot draws no ramp from the last output frame to the first contact step.
/// For that, every step waits in a delay line of the pre-roll's length
/// before it is kept or dropped: the frames come out in time order, output
/// frames included, a pre-roll's length of simulated time late.
#[derive(Debug, Default)]
pub(crate) struct StepTriage {
    pre_roll_secs: f64,
    previous: Vec<Tracked>,
    next: Vec<Tracked>,
    previous_secs: f64,
    delay_line: VecDeque<Held>,
    spare: Vec<Held>,
}

/// What the triage remembers of a contact from the step before.
#[derive(Clone, Copy, Debug)]
struct Tracked {
    key: ContactKey,
    /// Its force magnitude, N.
    force_n: f64,
    /// The largest force magnitude of its episode so far, N.
    peak_n: f64,
    /// When it last began or changed fast, s.
    fast_secs: f64,
}

/// A step in the delay line, with its verdicts.
#[derive(Debug, Default)]
struct Held {
    frame: Frame,
    /// Whether each of its contacts is lively.
    lively: Vec<bool>,
    /// The operators to keep it for: those in a lively contact, then those
    /// whose approach to one it is, ascending and once each.
    operators: Vec<usize>,
    /// Whether it has a lively contact.
    has_lively: bool,
    /// Whether a contact of the step before is gone in it: the step is kept
    /// so that the episode's last row is where the run says it ended.
    has_end: bool,
}

impl StepTriage {
    /// The time within which a lively contact's overlap or force would
    /// change by itself, s: 50 ms, five frames at the default 100 Hz output
    /// rate. Slower changes are drawn well enough by the output rate; an
    /// impact's force rises in 1-10 ms (the head strikes of MODEL.md §8),
    /// a body rolling on the floor changes its hip force over 100-500 ms.
    pub const LIVELY_TIMESCALE_SECS: f64 = 0.05;

    /// A triage keeping `pre_roll_secs` of steps before each lively stretch.
    pub fn new(pre_roll_secs: f64) -> Self {
        Self {
            pre_roll_secs: pre_roll_secs.max(0.0),
            ..Self::default()
        }
    }

    /// Takes `frame`, the step after the last one taken, and hands `keep`
    /// the frames that leave the delay line: each with the operators to keep
    /// it for and, unless it is only a pre-roll step, whether each of its
    /// contacts is lively (the arguments of `FrameBlock::push`). Output
    /// frames are always kept.
    pub fn step(&mut self, frame: &Frame, mut keep: impl FnMut(&Frame, &[usize], Option<&[bool]>)) {
        // Reuse an old step's memory: no allocation per step once warm.
        let mut held = self.spare.pop().unwrap_or_default();
        held.frame.clone_from(frame);
        self.judge(&mut held);
        if held.has_lively {
            // Its operators' approach: the steps before it, for them too.
            for earlier in &mut self.delay_line {
                earlier.operators.extend_from_slice(&held.operators);
                earlier.operators.sort_unstable();
                earlier.operators.dedup();
            }
        }
        self.delay_line.push_back(held);
        let oldest_kept = frame.time_secs - self.pre_roll_secs;
        while self
            .delay_line
            .front()
            .is_some_and(|h| h.frame.time_secs < oldest_kept || self.pre_roll_secs == 0.0)
        {
            self.pass_on(&mut keep);
        }
    }

    /// Hands `keep` every frame still in the delay line (the end of a run).
    pub fn flush(&mut self, mut keep: impl FnMut(&Frame, &[usize], Option<&[bool]>)) {
        while !self.delay_line.is_empty() {
            self.pass_on(&mut keep);
        }
    }

    fn pass_on(&mut self, keep: &mut impl FnMut(&Frame, &[usize], Option<&[bool]>)) {
        let Some(h) = self.delay_line.pop_front() else { return };
        if h.frame.on_output_rate || h.has_lively || h.has_end {
            keep(&h.frame, &h.operators, Some(&h.lively));
        } else if !h.operators.is_empty() {
            keep(&h.frame, &h.operators, None);
        }
        self.spare.push(h);
    }

    /// Judges the contacts of `held`'s frame against the step before.
    fn judge(&mut self, held: &mut Held) {
        let frame = &held.frame;
        let dt_secs = frame.time_secs - self.previous_secs;
        held.lively.clear();
        held.operators.clear();
        let mut old = self.previous.iter().peekable();
        let mut ending = Vec::new();
        for c in &frame.contacts {
            while let Some(o) = old.next_if(|o| o.key < c.key) {
                ending.push(o.key);
            }
            let force_n = c.force_n.length();
            let t = Self::LIVELY_TIMESCALE_SECS;
            let (now, lively) = match old.next_if(|o| o.key == c.key) {
                None => (
                    Tracked {
                        key: c.key,
                        force_n,
                        peak_n: force_n,
                        fast_secs: frame.time_secs,
                    },
                    true,
                ),
                Some(o) => {
                    let fast = c.closing_speed_m_s.abs() * t > c.overlap_m
                        || (force_n - o.force_n).abs() * t > force_n * dt_secs;
                    let rising_to_a_peak = force_n >= o.peak_n && frame.time_secs - o.fast_secs <= t;
                    let now = Tracked {
                        key: c.key,
                        force_n,
                        peak_n: o.peak_n.max(force_n),
                        fast_secs: if fast { frame.time_secs } else { o.fast_secs },
                    };
                    (now, fast || rising_to_a_peak)
                }
            };
            self.next.push(now);
            held.lively.push(lively);
            if lively {
                held.operators.push(c.key.first().operator as usize);
                if let ContactKey::Pair(_, b) = c.key {
                    held.operators.push(b.operator as usize);
                }
            }
        }
        ending.extend(old.map(|o| o.key));
        // An ending is no approach: it takes no pre-roll, so it is added
        // after `has_lively` is known.
        held.has_lively = !held.operators.is_empty();
        held.has_end = !ending.is_empty();
        for key in ending {
            held.operators.push(key.first().operator as usize);
            if let ContactKey::Pair(_, b) = key {
                held.operators.push(b.operator as usize);
            }
        }
        held.operators.sort_unstable();
        held.operators.dedup();
        std::mem::swap(&mut self.previous, &mut self.next);
        self.next.clear();
        self.previous_secs = frame.time_secs;
    }
}
