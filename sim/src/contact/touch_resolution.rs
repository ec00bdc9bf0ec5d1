use glam::DVec3;

use super::contact_record::ContactRecord;
use super::touch::Touch;
use super::{ContactEvent, ContactEventKind};

/// What a touch came to once resolved against its history.
#[derive(Clone, Copy, Debug)]
pub(super) struct Resolved {
    /// The force on the first particle, N, floor frame.
    pub(super) total_n: DVec3,
    /// What the equations of motion receive ([`super::ContactForce::applied_n`]).
    pub(super) applied_n: DVec3,
    /// Whether the contact slides.
    pub(super) sliding: bool,
}

/// Resolves `touches`, this step's contacts in key order, against the last
/// step's histories into this step's (MODEL.md §4), and yields each touch
/// in key order with its forces, putting the events of contacts that begin
/// and end into `events` in key order. The whole contact set and an
/// operator that takes its window apart from everyone (docs/step-control.md)
/// both resolve this way, so a contact's numbers are the same whichever
/// does it. An iterator, not a callback, so that each
/// caller's use of a contact is inlined into its own loop.
pub(super) struct Resolver<'a, 'r> {
    old: std::iter::Peekable<std::slice::Iter<'a, ContactRecord>>,
    touches: std::slice::Iter<'a, Touch>,
    /// The next touch, once the histories before it have been yielded.
    touch: Option<&'a Touch>,
    time_secs: f64,
    dt_secs: f64,
    records: &'r mut Vec<ContactRecord>,
    events: &'r mut Vec<ContactEvent>,
}

impl<'a, 'r> Resolver<'a, 'r> {
    /// The contacts of `touches` at `time_secs` for `dt_secs`, against the
    /// histories in `records`, in any order: they move to `previous`, the
    /// swap buffer, and `records` receives this step's.
    #[inline(always)]
    pub(super) fn new(
        (records, previous): (&'r mut Vec<ContactRecord>, &'a mut Vec<ContactRecord>),
        touches: &'a [Touch],
        (time_secs, dt_secs): (f64, f64),
        events: &'r mut Vec<ContactEvent>,
    ) -> Self {
        // Two buffers swapped each step: no allocation once they have grown.
        std::mem::swap(previous, records);
        // Those lent to operators apart and taken back come last
        // (docs/step-control.md); otherwise they are in order already.
        previous.sort_unstable_by_key(|r| r.key);
        records.clear();
        let previous: &'a [ContactRecord] = previous;
        let mut touches = touches.iter();
        Self {
            old: previous.iter().peekable(),
            touch: touches.next(),
            touches,
            time_secs,
            dt_secs,
            records,
            events,
        }
    }
}

impl<'a> Iterator for Resolver<'a, '_> {
    type Item = (&'a Touch, Resolved);

    // Once per contact: inlined into each caller's loop.
    #[inline(always)]
    fn next(&mut self) -> Option<(&'a Touch, Resolved)> {
        let time_secs = self.time_secs;
        let Some(touch) = self.touch else {
            for r in self.old.by_ref() {
                self.events.push(ended(r, time_secs));
            }
            return None;
        };
        while let Some(r) = self.old.next_if(|r| r.key < touch.key) {
            self.events.push(ended(r, time_secs));
        }
        self.touch = self.touches.next();
        let previous = self.old.next_if(|r| r.key == touch.key);
        let onset = previous.is_none();
        if onset {
            self.events.push(started(touch, time_secs));
        }
        let mut record = match previous {
            Some(r) => *r,
            None => ContactRecord {
                key: touch.key,
                spring_m: DVec3::ZERO,
                started_secs: time_secs,
                peak_force_n: 0.0,
                peak_secs: time_secs,
            },
        };
        let force = touch.law.force(
            touch.overlap_m,
            touch.normal,
            touch.v_rel_m_s,
            self.dt_secs,
            onset,
            &mut record.spring_m,
        );
        let total_n = force.total_n();
        let magnitude = total_n.length();
        if magnitude > record.peak_force_n {
            record.peak_force_n = magnitude;
            record.peak_secs = time_secs;
        }
        self.records.push(record);
        let resolved = Resolved {
            total_n,
            applied_n: force.applied_n(self.dt_secs),
            sliding: force.sliding,
        };
        Some((touch, resolved))
    }
}

/// The event of a contact beginning, as `touch` found it at `time_secs`.
pub(super) fn started(touch: &Touch, time_secs: f64) -> ContactEvent {
    ContactEvent {
        secs: time_secs,
        key: touch.key,
        kind: ContactEventKind::Started,
        point_m: touch.point_m,
        normal_speed_m_s: touch.v_rel_m_s.dot(touch.normal),
    }
}

/// The event of the contact of `r` ending at `time_secs`.
pub(super) fn ended(r: &ContactRecord, time_secs: f64) -> ContactEvent {
    ContactEvent {
        secs: time_secs,
        key: r.key,
        kind: ContactEventKind::Ended {
            started_secs: r.started_secs,
            peak_force_n: r.peak_force_n,
            peak_secs: r.peak_secs,
        },
        point_m: DVec3::ZERO,
        normal_speed_m_s: 0.0,
    }
}

/// The contact as the sinks and observers see it.
pub(super) fn active(touch: &Touch, r: &Resolved) -> super::ActiveContact {
    super::ActiveContact {
        key: touch.key,
        point_m: touch.point_m,
        normal: touch.normal,
        overlap_m: touch.overlap_m,
        force_n: r.total_n,
        sliding: r.sliding,
        closing_speed_m_s: touch.v_rel_m_s.dot(touch.normal),
    }
}
