use glam::{DVec2, DVec3};

use super::contact_record::ContactRecord;
use super::contact_search::{floor_touches, obstacle_touch};
use super::neighbour_lists::{moved_beyond, obstacles_near};
use super::touch::Touch;
use super::touch_resolution::{self, Resolver};
use super::{ActiveContact, ContactBody, ContactEvent, ContactForces, ContactKey, ContactParams, NeighbourLists};
use crate::obstacle::ObstacleSet;
use crate::operator::ParticleKind;

/// The contacts of one operator that takes its window apart from everyone
/// (docs/step-control.md): no other body can reach it through the window,
/// so all it can touch are obstacles and the floor, which stand still, and
/// it finds and resolves those contacts itself at each of the window's
/// contact steps, with their histories lent by the contact set. What each
/// step found is kept for the steps of the window that follow, at which
/// the sinks and observers are given it ([`Self::splice_into`]). The
/// search and the arithmetic are the set's own, so the numbers are those
/// the set would give.
#[derive(Clone, Debug, Default)]
pub(crate) struct OwnContacts {
    /// The histories of its contacts, in key order; and the swap buffer.
    records: Vec<ContactRecord>,
    previous: Vec<ContactRecord>,
    touches: Vec<Touch>,
    /// Its own obstacle candidates, made once it moved too far for the
    /// lists' since they were made, and where its particles were then.
    candidates: Vec<(super::ParticleId, u32)>,
    candidates_at_m: Option<[DVec3; 3]>,
    scratch: Vec<usize>,
    /// Each step with a contact or a contact event, in order.
    steps: Vec<OwnStep>,
    active: Vec<ActiveContact>,
    events: Vec<ContactEvent>,
    /// The next of `steps` to splice.
    spliced: usize,
}

/// One step's contacts of an operator apart: its forces, its forward axis
/// then (by the time the step is spliced its state has moved on to the
/// window's end, and its heading with it if it turns), and where its
/// contacts and events end in [`OwnContacts`]' lists.
#[derive(Clone, Copy, Debug)]
struct OwnStep {
    step: u64,
    forward: DVec2,
    body_n: [DVec3; 3],
    floor_n: [DVec3; 3],
    applied_n: [DVec3; 3],
    active_end: usize,
    events_end: usize,
}

/// What an operator apart from everyone reads for its own contacts
/// ([`OwnContacts`]): the neighbour lists' obstacles near it, the law and
/// the obstacles. Shared by all of them, read-only, on any thread.
#[derive(Clone, Copy)]
pub(crate) struct OwnSearch<'a> {
    pub(super) lists: &'a NeighbourLists,
    pub(super) params: &'a ContactParams,
    pub(super) obstacles: &'a ObstacleSet,
}

impl OwnContacts {
    /// Takes the history of one of its contacts from the contact set.
    pub(super) fn lend(&mut self, record: ContactRecord) {
        self.records.push(record);
    }

    /// Its histories, to go back to the contact set.
    pub(super) fn give_back(&mut self) -> std::vec::Drain<'_, ContactRecord> {
        self.records.drain(..)
    }

    /// Starts a window: nothing found yet, the lists' candidates.
    pub(crate) fn begin_window(&mut self) {
        self.steps.clear();
        self.active.clear();
        self.events.clear();
        self.spliced = 0;
        self.candidates_at_m = None;
    }

    /// Finds and resolves operator `i`'s contacts at `step`, starting at
    /// `time_secs` and `dt_secs` long, for its contact body `body` and its
    /// forward axis `forward`, and returns what its equations of motion
    /// receive: the applied forces per particle, and its first particle on
    /// the floor.
    pub(crate) fn step(
        &mut self,
        search: &OwnSearch<'_>,
        (i, body, forward): (usize, &ContactBody, DVec2),
        step: u64,
        (time_secs, dt_secs): (f64, f64),
    ) -> ([DVec3; 3], Option<ParticleKind>) {
        let (lists, params, obstacles) = (search.lists, search.params, search.obstacles);
        // As the set's search inside a window: the lists are good while no
        // particle has moved half the skin since they were made; past that
        // the set would make them again, and this operator makes its own.
        let limit_m = 0.5 * lists.skin_m();
        let stale = match &self.candidates_at_m {
            Some(at) => moved_beyond(body, at, limit_m * limit_m),
            None => lists.has_moved_beyond(i, body, limit_m),
        };
        if stale {
            self.candidates.clear();
            obstacles_near(
                i,
                body,
                obstacles,
                lists.skin_m(),
                &mut self.scratch,
                &mut self.candidates,
            );
            self.candidates_at_m = Some(body.position_m);
        }
        let candidates = match self.candidates_at_m {
            Some(_) => &self.candidates[..],
            None => lists.obstacles_of(i),
        };
        self.touches.clear();
        for &candidate in candidates {
            obstacle_touch(params, obstacles, candidate, body, &mut self.touches);
        }
        floor_touches(params, i, body, &mut self.touches);
        self.touches.sort_unstable_by_key(|t| t.key);

        let zero = [DVec3::ZERO; 3];
        let (mut body_n, mut floor_n, mut applied_n) = (zero, zero, zero);
        let mut floor_touch = None;
        let (events, active) = (&mut self.events, &mut self.active);
        let (events_before, active_before) = (events.len(), active.len());
        let histories = (&mut self.records, &mut self.previous);
        let resolver = Resolver::new(histories, &self.touches, (time_secs, dt_secs), &mut *events);
        for (touch, resolved) in resolver {
            let k = touch.key.first().kind.index();
            match touch.key {
                ContactKey::Floor(p) => {
                    floor_n[k] += resolved.total_n;
                    floor_touch.get_or_insert(p.kind);
                }
                _ => body_n[k] += resolved.total_n,
            }
            applied_n[k] += resolved.applied_n;
            active.push(touch_resolution::active(touch, &resolved));
        }
        if events.len() > events_before || active.len() > active_before {
            self.steps.push(OwnStep {
                step,
                forward,
                body_n,
                floor_n,
                applied_n,
                active_end: active.len(),
                events_end: events.len(),
            });
        }
        (applied_n, floor_touch)
    }

    /// Adds operator `i`'s contacts at `step`, if it had any, to `out`, the
    /// step's contacts of everyone else: their forces, and the contacts
    /// and events, to be put in key order with [`ContactForces::sort`].
    /// Returns its forward axis at that step if it had any: the body frame
    /// of those forces.
    pub(crate) fn splice_into(&mut self, i: usize, step: u64, out: &mut ContactForces) -> Option<DVec2> {
        let s = self.steps.get(self.spliced).filter(|s| s.step == step)?;
        let (active_start, events_start) = match self.spliced.checked_sub(1) {
            Some(last) => (self.steps[last].active_end, self.steps[last].events_end),
            None => (0, 0),
        };
        out.body_n[i] = s.body_n;
        out.floor_n[i] = s.floor_n;
        out.applied_n[i] = s.applied_n;
        out.note_written(i);
        out.active.extend_from_slice(&self.active[active_start..s.active_end]);
        out.events.extend_from_slice(&self.events[events_start..s.events_end]);
        self.spliced += 1;
        Some(s.forward)
    }
}
