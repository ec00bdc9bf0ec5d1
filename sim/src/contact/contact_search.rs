use glam::DVec3;
use rayon::prelude::*;

use super::touch::Touch;
use super::{ContactBody, ContactKey, ContactLaw, ContactParams, NeighbourLists, ParticleId, Posture, SearchStep};
use crate::obstacle::ObstacleSet;
use crate::operator::ParticleKind;

/// One step's search for contacts (MODEL.md §4): every listed pair of
/// particles that overlap, every particle in an obstacle and every falling
/// head or hip on the floor, among the operators in `participants` (all
/// when `None`).
///
/// In parallel, each operator's contacts are found from its own entries in
/// the lists (the pairs it comes first in, its obstacles, its floor), in
/// blocks of operators on any thread; on one thread the lists are walked
/// straight down. The same function finds each kind of contact either way,
/// and the contacts are put in key order after, which is the same order
/// however they were found.
pub(super) struct ContactSearch<'a> {
    pub(super) lists: &'a NeighbourLists,
    pub(super) params: &'a ContactParams,
    pub(super) bodies: &'a [ContactBody],
    pub(super) participants: Option<&'a [bool]>,
    pub(super) obstacles: &'a ObstacleSet,
}

impl<'a> ContactSearch<'a> {
    /// The search of `step` in `lists`, with the contact law of `params`.
    pub(super) fn of(lists: &'a NeighbourLists, params: &'a ContactParams, step: &SearchStep<'a>) -> Self {
        Self {
            lists,
            params,
            bodies: step.bodies,
            participants: step.participants,
            obstacles: step.obstacles,
        }
    }

    /// Operators per block when they are searched in parallel.
    pub(super) const BLOCK_OPERATORS: usize = 32;

    /// Every contact, in key order, in `touches`.
    ///
    /// On one thread the lists are walked straight through, which for a
    /// few operators costs less than walking each operator's entries.
    // Once per step: inlined into the step, as it was before 713e30b, for the
    // serial cases (BENCHMARKS.md, 2026-12-22).
    #[inline(always)]
    pub(super) fn all(&self, touches: &mut Vec<Touch>) {
        touches.clear();
        for &(a, b) in self.lists.pairs() {
            if self.takes_part(a.operator as usize) && self.takes_part(b.operator as usize) {
                self.pair(a, b, touches);
            }
        }
        for &(a, obstacle) in self.lists.obstacle_candidates() {
            if self.takes_part(a.operator as usize) {
                self.obstacle(a, obstacle, touches);
            }
        }
        for i in 0..self.bodies.len() {
            if self.takes_part(i) {
                self.floor(i, touches);
            }
        }
        touches.sort_unstable_by_key(|t| t.key);
    }

    /// [`Self::all`] on the current rayon pool, each block of operators
    /// (of [`Self::BLOCK_OPERATORS`], or from each of `starts` to the next)
    /// into its own buffer of `blocks`, one block per task. With
    /// `stale_limit_m`, each block also checks whether one of its
    /// operators' particles has moved more than that since the lists were
    /// made, and the answer is whether any has: then the contacts found may
    /// be incomplete. `work` yields one item per block, in block order, and
    /// `per_block(block, item, lists)` runs on it in the same task, after
    /// the block's search.
    pub(super) fn all_in_parallel<B: Send>(
        &self,
        blocks: &mut Vec<Vec<Touch>>,
        touches: &mut Vec<Touch>,
        (stale_limit_m, starts): (Option<f64>, Option<&[usize]>),
        work: impl IndexedParallelIterator<Item = B>,
        per_block: impl Fn(usize, B, &NeighbourLists) + Sync,
    ) -> bool {
        let count = self.block_count(starts);
        blocks.resize_with(count, Vec::new);
        let stale = blocks[..count]
            .par_iter_mut()
            .zip(work)
            .enumerate()
            // A block at a time: a block's work may be a whole window of its
            // operators, inside a window those searched stand together in a
            // few blocks, and the pass ends when the slowest block does.
            .with_max_len(1)
            .map(|(block, (out, item))| {
                let stale = self.block(self.block_operators(block, starts), out, stale_limit_m);
                per_block(block, item, self.lists);
                stale
            })
            .reduce(|| false, |a, b| a || b);
        Self::gather(&blocks[..count], touches);
        stale
    }

    /// How many blocks the operators make: of [`Self::BLOCK_OPERATORS`]
    /// each, or from each of `starts` to the next.
    pub(super) fn block_count(&self, starts: Option<&[usize]>) -> usize {
        match starts {
            Some(starts) => starts.len() - 1,
            None => self.bodies.len().div_ceil(Self::BLOCK_OPERATORS),
        }
    }

    /// The operators of block `block` as [`Self::block_count`] has them.
    fn block_operators(&self, block: usize, starts: Option<&[usize]>) -> std::ops::Range<usize> {
        match starts {
            Some(starts) => starts[block]..starts[block + 1],
            None => {
                let start = block * Self::BLOCK_OPERATORS;
                start..(start + Self::BLOCK_OPERATORS).min(self.bodies.len())
            }
        }
    }

    /// The contacts of `operators` into `out`, and, with `stale_limit_m`,
    /// whether one of their particles has moved more than that since the
    /// lists were made.
    fn block(&self, operators: std::ops::Range<usize>, out: &mut Vec<Touch>, stale_limit_m: Option<f64>) -> bool {
        out.clear();
        let mut stale = false;
        for i in operators {
            stale |= stale_limit_m.is_some_and(|l| self.lists.has_moved_beyond(i, &self.bodies[i], l));
            self.operator(i, out);
        }
        stale
    }

    /// The contacts of `blocks`, in key order, in `touches`.
    fn gather(blocks: &[Vec<Touch>], touches: &mut Vec<Touch>) {
        touches.clear();
        for found in blocks {
            touches.extend_from_slice(found);
        }
        touches.sort_unstable_by_key(|t| t.key);
    }

    fn takes_part(&self, op: usize) -> bool {
        self.participants.is_none_or(|m| m[op])
    }

    /// Operator `i`'s contacts: with the operators after it, obstacles and the floor.
    fn operator(&self, i: usize, out: &mut Vec<Touch>) {
        if !self.takes_part(i) {
            return;
        }
        for &(a, b) in self.lists.owned_pairs(i) {
            if self.takes_part(b.operator as usize) {
                self.pair(a, b, out);
            }
        }
        for &(a, obstacle) in self.lists.obstacles_of(i) {
            self.obstacle(a, obstacle, out);
        }
        self.floor(i, out);
    }

    /// The contact of particles `a` and `b` of two operators, if they overlap.
    fn pair(&self, a: ParticleId, b: ParticleId, out: &mut Vec<Touch>) {
        let (p, bodies) = (self.params, self.bodies);
        let (body_a, body_b) = (&bodies[a.operator as usize], &bodies[b.operator as usize]);
        // Two bodies at rest on the floor are two fixed obstacles: neither
        // can move, and their infinite masses would make the dashpot
        // 0 · ∞ (MODEL.md §3.4, §4).
        if body_a.posture == Posture::Down && body_b.posture == Posture::Down {
            return;
        }
        let (ka, kb) = (a.kind.index(), b.kind.index());
        let r = body_a.position_m[ka] - body_b.position_m[kb];
        let reach = body_a.radius_m[ka] + body_b.radius_m[kb];
        let d2 = r.length_squared();
        if !(d2 < reach * reach) || d2 == 0.0 {
            return;
        }
        let distance = d2.sqrt();
        let normal = r / distance;
        let mass_a = mass(body_a, ka);
        let mass_b = mass(body_b, kb);
        let mass_kg = if mass_a.is_infinite() {
            mass_b
        } else if mass_b.is_infinite() {
            mass_a
        } else {
            mass_a * mass_b / (mass_a + mass_b)
        };
        let (sa, sb) = (p.stiffness(a.kind), p.stiffness(b.kind));
        let law = ContactLaw::for_pair(
            sa.normal_n_per_m,
            sa.normal_n_per_m * sa.tangential_ratio,
            sb.normal_n_per_m,
            sb.normal_n_per_m * sb.tangential_ratio,
            mass_kg,
            &p.body_body,
        );
        out.push(Touch {
            key: ContactKey::Pair(a, b),
            overlap_m: reach - distance,
            normal,
            // The middle of the overlap, written so that it is the same
            // point, bit for bit, with the two bodies the other way round
            // (a swap negates `normal` and the radius difference exactly).
            point_m: 0.5 * (body_a.position_m[ka] + body_b.position_m[kb])
                + normal * (0.5 * (body_b.radius_m[kb] - body_a.radius_m[ka])),
            v_rel_m_s: body_b.velocity_m_s[kb] - body_a.velocity_m_s[ka],
            law,
        });
    }

    /// The contact of particle `a` with obstacle `obstacle`, if they overlap.
    fn obstacle(&self, a: ParticleId, obstacle: u32, out: &mut Vec<Touch>) {
        let body = &self.bodies[a.operator as usize];
        obstacle_touch(self.params, self.obstacles, (a, obstacle), body, out);
    }

    /// Operator `i`'s head and hip on the floor, if it is falling and they touch it.
    fn floor(&self, i: usize, out: &mut Vec<Touch>) {
        floor_touches(self.params, i, &self.bodies[i], out);
    }
}

/// The contact of particle `a` of `body` with obstacle `obstacle`, if they
/// overlap: what the search finds, and an operator apart from everyone
/// finds for itself (docs/step-control.md).
#[inline]
pub(super) fn obstacle_touch(
    p: &ContactParams,
    obstacles: &ObstacleSet,
    (a, obstacle): (ParticleId, u32),
    body: &ContactBody,
    out: &mut Vec<Touch>,
) {
    let k = a.kind.index();
    let Some(c) = obstacles.sphere_contact(obstacle as usize, body.position_m[k], body.radius_m[k]) else {
        return;
    };
    // A falling body lands on furniture through soft tissue, as on
    // the floor (MODEL.md §4).
    let s = match body.posture {
        Posture::Falling => p.body_floor.stiffness(a.kind, p.stiffness(a.kind)),
        Posture::Upright | Posture::Down => p.stiffness(a.kind),
    };
    let law = ContactLaw::new(
        s.normal_n_per_m,
        s.normal_n_per_m * s.tangential_ratio,
        body.apparent_mass_kg[k],
        &p.body_obstacle,
    );
    out.push(Touch {
        key: ContactKey::Obstacle(a, obstacle),
        overlap_m: c.overlap_m,
        normal: c.normal,
        point_m: c.point_m,
        v_rel_m_s: -body.velocity_m_s[k],
        law,
    });
}

/// Operator `i`'s head and hip on the floor, if `body` is falling and they
/// touch it, as [`obstacle_touch`] has it for an obstacle.
#[inline]
pub(super) fn floor_touches(p: &ContactParams, i: usize, body: &ContactBody, out: &mut Vec<Touch>) {
    if body.posture == Posture::Falling {
        // The feet stand on the floor by construction (MODEL.md §3.4).
        for kind in [ParticleKind::Head, ParticleKind::Hip] {
            let k = kind.index();
            let centre = body.position_m[k];
            let overlap_m = body.radius_m[k] - centre.z;
            if !(overlap_m > 0.0) {
                continue;
            }
            let s = p.body_floor.stiffness(kind, p.stiffness(kind));
            let law = ContactLaw::new(
                s.normal_n_per_m,
                s.normal_n_per_m * s.tangential_ratio,
                body.apparent_mass_kg[k],
                &p.body_floor.pair(),
            );
            out.push(Touch {
                key: ContactKey::Floor(ParticleId {
                    operator: i as u32,
                    kind,
                }),
                overlap_m,
                normal: DVec3::Z,
                point_m: DVec3::new(centre.x, centre.y, 0.0),
                v_rel_m_s: -body.velocity_m_s[k],
                law,
            });
        }
    }
}

fn mass(body: &ContactBody, k: usize) -> f64 {
    if body.posture == Posture::Down {
        f64::INFINITY
    } else {
        body.apparent_mass_kg[k]
    }
}
