use glam::DVec3;
use rayon::prelude::*;

use super::contact_record::ContactRecord;
use super::contact_search::ContactSearch;
use super::own_contacts::{OwnContacts, OwnSearch};
use super::touch::Touch;
use super::touch_resolution::{self, Resolver, ended};
use super::{ActiveContact, ContactBody, ContactEvent, ContactKey, ContactParams, NeighbourLists, SearchStep};
use crate::obstacle::ObstacleSet;
use crate::parallel::BalancedBlocks;

/// Forces of every contact in one step, per operator and particle.
#[derive(Clone, Debug, Default)]
pub struct ContactForces {
    /// Body-body and body-obstacle forces, N, floor frame: `[operator][particle]`.
    pub body_n: Vec<[DVec3; 3]>,
    /// Floor impact forces, N, floor frame.
    pub floor_n: Vec<[DVec3; 3]>,
    /// What the equations of motion receive: all of the above, with a new
    /// contact's first step carrying the impulse it missed before the step
    /// ([`super::ContactForce::applied_n`]).
    pub applied_n: Vec<[DVec3; 3]>,
    /// Every contact active in this step, in key order.
    pub active: Vec<ActiveContact>,
    /// Contacts that began or ended in this step, in key order.
    pub events: Vec<ContactEvent>,
    /// The operators whose entries above the last step wrote: the only
    /// ones that can be non-zero, so the next step zeroes just those. A
    /// crowd of 1000 has 216 kB of these arrays; zeroing all of them at
    /// every contact step inside a window, where only the few operators at
    /// the contact step take part (docs/step-control.md), made each of those
    /// steps cost as much as the whole crowd.
    written: Vec<u32>,
}

impl ContactForces {
    /// Makes every array `operators` long and zero, touching only the
    /// entries the last step wrote when the length is unchanged.
    // Once per step: inlined into the step, as it was before 713e30b, for the
    // serial cases (BENCHMARKS.md, 2026-12-22).
    #[inline(always)]
    fn reset(&mut self, operators: usize) {
        let zero = [DVec3::ZERO; 3];
        if self.body_n.len() == operators && self.floor_n.len() == operators && self.applied_n.len() == operators {
            for &i in &self.written {
                let i = i as usize;
                self.body_n[i] = zero;
                self.floor_n[i] = zero;
                self.applied_n[i] = zero;
            }
        } else {
            for v in [&mut self.body_n, &mut self.floor_n, &mut self.applied_n] {
                v.clear();
                v.resize(operators, zero);
            }
        }
        self.written.clear();
        self.active.clear();
        self.events.clear();
    }

    /// Notes that operator `i`'s entries were written, for the next reset.
    pub(super) fn note_written(&mut self, i: usize) {
        self.written.push(i as u32);
    }

    /// Puts the contacts and events back in key order after some were
    /// added out of it ([`super::OwnContacts::splice_into`]).
    pub(crate) fn sort(&mut self) {
        // Each key comes once in a step, so an unstable sort, which needs
        // no buffer, gives the one order; often they are in it already.
        if !self.active.is_sorted_by_key(|c| c.key) {
            self.active.sort_unstable_by_key(|c| c.key);
        }
        if !self.events.is_sorted_by_key(|e| e.key) {
            self.events.sort_unstable_by_key(|e| e.key);
        }
    }
}

/// All contacts of a scenario: neighbour lists refreshed as the particles
/// move, and each contact's history keyed by its identity (MODEL.md §4).
#[derive(Debug)]
pub struct ContactSet {
    params: ContactParams,
    lists: NeighbourLists,
    records: Vec<ContactRecord>,
    previous: Vec<ContactRecord>,
    touches: Vec<Touch>,
    /// Each block's contacts when operators are searched in parallel.
    blocks: Vec<Vec<Touch>>,
    /// The blocks a parallel search among participants goes in
    /// ([`Self::search_participants_in`]).
    participant_blocks: Option<BalancedBlocks>,
}

impl ContactSet {
    /// How far beyond touching the neighbour lists look, m. The lists are
    /// rebuilt once any particle has moved half of this, so no contact can
    /// be missed in between.
    pub const SKIN_M: f64 = 0.05;

    /// An empty contact set with the given law.
    pub fn new(params: ContactParams) -> Self {
        Self {
            params,
            lists: NeighbourLists::new(Self::SKIN_M),
            records: Vec::new(),
            previous: Vec::new(),
            touches: Vec::new(),
            blocks: Vec::new(),
            participant_blocks: None,
        }
    }

    /// From now on, a parallel search among participants (inside a step
    /// control window) goes in `blocks`, not in blocks of
    /// [`Self::BLOCK_OPERATORS`]: the contacts are the same in any blocks.
    pub(crate) fn search_participants_in(&mut self, blocks: BalancedBlocks) {
        self.participant_blocks = Some(blocks);
    }

    /// The contact law parameters.
    pub fn params(&self) -> &ContactParams {
        &self.params
    }

    /// Finds this step's contacts and their forces for the state the bodies
    /// are in, updating every contact's history (MODEL.md §4).
    pub fn step(
        &mut self,
        bodies: &[ContactBody],
        obstacles: &ObstacleSet,
        time_secs: f64,
        dt_secs: f64,
        out: &mut ContactForces,
    ) {
        self.step_among(bodies, None, obstacles, time_secs, dt_secs, out);
    }

    /// [`Self::step`] when no operator takes part: no contacts, and those
    /// of the last step end, among `operators` operators.
    pub(crate) fn step_without_anyone(
        &mut self,
        operators: usize,
        (time_secs, dt_secs): (f64, f64),
        out: &mut ContactForces,
    ) {
        out.reset(operators);
        self.touches.clear();
        self.resolve(time_secs, dt_secs, out);
    }

    /// [`Self::step`] for the operators in `participants` only (all when
    /// `None`): a contact is looked for only between two participants, or
    /// between a participant and an obstacle or the floor. Step control
    /// leaves out the operators that nothing can touch (docs/step-control.md).
    pub fn step_among(
        &mut self,
        bodies: &[ContactBody],
        participants: Option<&[bool]>,
        obstacles: &ObstacleSet,
        time_secs: f64,
        dt_secs: f64,
        out: &mut ContactForces,
    ) {
        let step = SearchStep {
            bodies,
            participants,
            obstacles,
            time_secs,
            dt_secs,
        };
        self.step_with(&step, out, 0.0, false, |_| ());
    }

    /// [`Self::step_among`] for a caller that needs the neighbour lists as
    /// well: `also` runs with lists made since no particle has moved more
    /// than `skin/2 − margin_m` (`margin_m` below 0.4 skin), beside the
    /// search, and its result is returned. With `parallel`, the lists are
    /// made, the operators searched and `also` run on the current rayon
    /// pool, all in one go; the contacts are the same on any thread count.
    pub(crate) fn step_with<R: Send>(
        &mut self,
        step: &SearchStep,
        out: &mut ContactForces,
        margin_m: f64,
        parallel: bool,
        mut also: impl FnMut(&NeighbourLists) -> R + Send,
    ) -> R {
        out.reset(step.bodies.len());
        let limit_m = 0.5 * self.lists.skin_m() - margin_m;
        // On one thread the lists are checked before the search. In
        // parallel, each block of operators checks its own as it is
        // searched, and in the rare step in which a particle has moved too
        // far the lists are made again and the search (and `also`) done
        // again: the same lists and contacts either way, without a serial
        // pass over every particle at every step (2.7 % of a crowd's
        // instructions at the fixed step, BENCHMARKS.md).
        let mut check = None;
        if parallel && self.lists.are_of(step.bodies) {
            check = Some(limit_m);
        } else {
            self.lists.refresh(step.bodies, step.obstacles, limit_m, parallel);
        }
        loop {
            let search = ContactSearch::of(&self.lists, &self.params, step);
            let (touches, blocks) = (&mut self.touches, &mut self.blocks);
            let (stale, result) = if parallel {
                let starts = match (step.participants, &self.participant_blocks) {
                    (Some(_), Some(b)) => Some(b.starts()),
                    _ => None,
                };
                let nothing = rayon::iter::repeat_n((), search.block_count(starts));
                let search_all = || search.all_in_parallel(blocks, touches, (check, starts), nothing, |_, (), _| ());
                rayon::join(search_all, || also(search.lists))
            } else {
                search.all(touches);
                (false, also(search.lists))
            };
            if !stale {
                self.resolve(step.time_secs, step.dt_secs, out);
                return result;
            }
            self.lists.rebuild(step.bodies, step.obstacles, parallel);
            check = None;
        }
    }

    /// Operators per block in [`Self::step_in_blocks`].
    pub(crate) const BLOCK_OPERATORS: usize = ContactSearch::BLOCK_OPERATORS;

    /// [`Self::step_with`] in parallel, with the caller's work on each block
    /// of [`Self::BLOCK_OPERATORS`] operators done in the same task as that
    /// block's search: `work` yields one item per block, in block order, and
    /// `per_block(block, item, lists)` runs on it beside the block's search,
    /// with the lists (made since no particle has moved more than `skin/2 −
    /// margin_m`) that the search reads. One pass over the pool instead of
    /// two: on 2 cores of a VM every hand-over costs a wake-up of tens of µs
    /// (BENCHMARKS.md). `per_block` must leave `step.bodies` as they are;
    /// the contacts are the same as [`Self::step_with`]'s. A caller that
    /// knows the farthest any particle has moved since the lists were made
    /// (`moved_m2`, squared, [`NeighbourLists::moved_m2`]) spares the check.
    pub(crate) fn step_in_blocks<B: Send>(
        &mut self,
        step: &SearchStep,
        out: &mut ContactForces,
        margin_m: f64,
        moved_m2: Option<f64>,
        work: impl IndexedParallelIterator<Item = B>,
        per_block: impl Fn(usize, B, &NeighbourLists) + Sync,
    ) {
        out.reset(step.bodies.len());
        let limit_m = 0.5 * self.lists.skin_m() - margin_m;
        // Checked before, not beside, the search: `per_block` may act on
        // what the lists say, so they must be right the first time.
        match moved_m2 {
            Some(moved_m2) => self
                .lists
                .refresh_knowing(step.bodies, step.obstacles, limit_m, moved_m2, true),
            None => self.lists.refresh(step.bodies, step.obstacles, limit_m, true),
        }
        let search = ContactSearch::of(&self.lists, &self.params, step);
        search.all_in_parallel(&mut self.blocks, &mut self.touches, (None, None), work, per_block);
        self.resolve(step.time_secs, step.dt_secs, out);
    }

    /// The forces of this step's contacts, and every contact's history
    /// carried on from the last step.
    // Once per step: inlined into the step, as it was before 713e30b, for the
    // serial cases (BENCHMARKS.md, 2026-12-22).
    #[inline(always)]
    fn resolve(&mut self, time_secs: f64, dt_secs: f64, out: &mut ContactForces) {
        let histories = (&mut self.records, &mut self.previous);
        let (events, active) = (&mut out.events, &mut out.active);
        let (body_n, floor_n, applied_n, written) =
            (&mut out.body_n, &mut out.floor_n, &mut out.applied_n, &mut out.written);
        let resolver = Resolver::new(histories, &self.touches, (time_secs, dt_secs), events);
        for (touch, resolved) in resolver {
            let (total, applied) = (resolved.total_n, resolved.applied_n);
            let a = touch.key.first();
            written.push(a.operator);
            match touch.key {
                ContactKey::Pair(_, b) => {
                    written.push(b.operator);
                    body_n[a.operator as usize][a.kind.index()] += total;
                    body_n[b.operator as usize][b.kind.index()] -= total;
                    applied_n[a.operator as usize][a.kind.index()] += applied;
                    applied_n[b.operator as usize][b.kind.index()] -= applied;
                }
                ContactKey::Obstacle(..) => {
                    body_n[a.operator as usize][a.kind.index()] += total;
                    applied_n[a.operator as usize][a.kind.index()] += applied;
                }
                ContactKey::Floor(_) => {
                    floor_n[a.operator as usize][a.kind.index()] += total;
                    applied_n[a.operator as usize][a.kind.index()] += applied;
                }
            }
            active.push(touch_resolution::active(touch, &resolved));
        }
    }

    /// Lends the histories of the contacts of the operators for which
    /// `apart(index)`, each to its own contacts (`own` of its entry in
    /// `operators`), and takes them out of the set until they are given
    /// back ([`Self::take_back`]): those operators take their window apart
    /// from everyone (docs/step-control.md).
    pub(crate) fn lend_records<T>(
        &mut self,
        operators: &mut [T],
        apart: impl Fn(usize) -> bool,
        own: fn(&mut T) -> &mut OwnContacts,
    ) {
        self.records.retain(|r| {
            let i = r.key.first().operator as usize;
            let lent = apart(i);
            if lent {
                own(&mut operators[i]).lend(*r);
            }
            !lent
        });
    }

    /// Takes back the histories lent to `own`.
    pub(crate) fn take_back(&mut self, own: &mut OwnContacts) {
        self.records.extend(own.give_back());
    }

    /// What an operator apart reads for its own contacts.
    pub(crate) fn own_search<'a>(&'a self, obstacles: &'a ObstacleSet) -> OwnSearch<'a> {
        OwnSearch {
            lists: &self.lists,
            params: &self.params,
            obstacles,
        }
    }

    /// The neighbour lists as the last step left them.
    pub(crate) fn lists(&self) -> &NeighbourLists {
        &self.lists
    }

    /// Whether any contact is active.
    pub fn any_active(&self) -> bool {
        !self.records.is_empty()
    }
}

impl ContactSet {
    /// Ends every open contact at `time_secs` (the end of a run), so that
    /// their peaks are reported, and returns the end events in key order.
    pub fn finish(&mut self, time_secs: f64) -> Vec<ContactEvent> {
        let mut records = std::mem::take(&mut self.records);
        records.sort_unstable_by_key(|r| r.key);
        records.iter().map(|r| ended(r, time_secs)).collect()
    }
}
