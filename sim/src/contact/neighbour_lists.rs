use glam::DVec3;
use rayon::prelude::*;

use super::{ContactBody, NeighbourGrid, ParticleId, Posture};
use crate::obstacle::ObstacleSet;
use crate::operator::ParticleKind;

/// One block's obstacle candidates, and its buffer for the queries.
type BlockBuffers = (Vec<(ParticleId, u32)>, Vec<usize>);

/// The neighbour lists of a contact set (MODEL.md §4): every pair of
/// particles, and every particle and obstacle, within the skin of touching
/// when the lists were made, indexed by operator so that each operator's
/// contacts can be looked for on their own, on any thread.
#[derive(Debug)]
pub(crate) struct NeighbourLists {
    skin_m: f64,
    grid: NeighbourGrid,
    /// Sorted, lower id first.
    pairs: Vec<(ParticleId, ParticleId)>,
    /// `pairs[owned_start[i]..owned_start[i + 1]]` are the pairs whose first
    /// particle is operator `i`'s.
    owned_start: Vec<u32>,
    /// `involved[involved_start[i]..involved_start[i + 1]]` index every pair
    /// operator `i` is in, first or second, in order.
    involved_start: Vec<u32>,
    involved: Vec<u32>,
    /// In operator order.
    obstacle_candidates: Vec<(ParticleId, u32)>,
    obstacle_start: Vec<u32>,
    listed_at_m: Vec<[DVec3; 3]>,
    /// How many times the lists have been made: a caller that keeps track
    /// of how far the particles have moved since knows whether it still
    /// measures from where they were listed.
    generation: u64,
    /// Each block's obstacle candidates and query buffer, when they are
    /// looked for in parallel; the one query buffer when they are not; and
    /// the counting sort's next free slots. Kept, so that making the lists
    /// again allocates nothing once they have grown.
    found: Vec<BlockBuffers>,
    scratch: Vec<usize>,
    fill: Vec<u32>,
}

impl NeighbourLists {
    /// Operators per block when the obstacle candidates are looked for in parallel.
    const BLOCK_OPERATORS: usize = 32;

    /// Empty lists with a skin of `skin_m`.
    pub(crate) fn new(skin_m: f64) -> Self {
        Self {
            skin_m,
            grid: NeighbourGrid::default(),
            pairs: Vec::new(),
            owned_start: Vec::new(),
            involved_start: Vec::new(),
            involved: Vec::new(),
            obstacle_candidates: Vec::new(),
            obstacle_start: Vec::new(),
            listed_at_m: Vec::new(),
            generation: 0,
            found: Vec::new(),
            scratch: Vec::new(),
            fill: Vec::new(),
        }
    }

    /// How far beyond touching the lists look, m.
    pub(crate) fn skin_m(&self) -> f64 {
        self.skin_m
    }

    /// Every listed pair, sorted.
    pub(crate) fn pairs(&self) -> &[(ParticleId, ParticleId)] {
        &self.pairs
    }

    /// Every listed particle and obstacle, in operator order.
    pub(crate) fn obstacle_candidates(&self) -> &[(ParticleId, u32)] {
        &self.obstacle_candidates
    }

    /// The listed pairs whose first particle is operator `i`'s.
    pub(crate) fn owned_pairs(&self, i: usize) -> &[(ParticleId, ParticleId)] {
        &self.pairs[self.owned_start[i] as usize..self.owned_start[i + 1] as usize]
    }

    /// The listed obstacles near operator `i`'s particles.
    pub(crate) fn obstacles_of(&self, i: usize) -> &[(ParticleId, u32)] {
        &self.obstacle_candidates[self.obstacle_start[i] as usize..self.obstacle_start[i + 1] as usize]
    }

    /// Makes the lists again if any particle has moved more than
    /// `limit_m` since they were made, or the bodies are not those listed.
    // Once per step: inlined into the step, as it was before 713e30b, for the
    // serial cases (BENCHMARKS.md, 2026-12-22).
    #[inline(always)]
    pub(crate) fn refresh(&mut self, bodies: &[ContactBody], obstacles: &ObstacleSet, limit_m: f64, parallel: bool) {
        if self.moved_beyond(bodies, limit_m) {
            self.rebuild(bodies, obstacles, parallel);
        }
    }

    /// [`Self::refresh`] for a caller that knows the farthest any particle
    /// has moved since the lists were made, squared (`moved_m2`, from
    /// [`Self::moved_m2`] at this [`Self::generation`]): no pass over every
    /// particle to find it.
    pub(crate) fn refresh_knowing(
        &mut self,
        bodies: &[ContactBody],
        obstacles: &ObstacleSet,
        limit_m: f64,
        moved_m2: f64,
        parallel: bool,
    ) {
        if !self.are_of(bodies) || moved_m2 > limit_m * limit_m {
            self.rebuild(bodies, obstacles, parallel);
        }
    }

    /// How many times the lists have been made.
    pub(crate) fn generation(&self) -> u64 {
        self.generation
    }

    /// The farthest one of operator `i`'s particles is from where the lists
    /// found it, squared, m²; the lists must be of the bodies ([`Self::are_of`]).
    pub(crate) fn moved_m2(&self, i: usize, body: &ContactBody) -> f64 {
        moved_each_m2(body, &self.listed_at_m[i]).fold(0.0, f64::max)
    }

    /// Whether the lists were made for these bodies (if not, for as many).
    pub(crate) fn are_of(&self, bodies: &[ContactBody]) -> bool {
        self.listed_at_m.len() == bodies.len()
    }

    /// Whether one of operator `i`'s particles has moved more than
    /// `limit_m` since the lists were made; the lists must be of the bodies
    /// ([`Self::are_of`]).
    pub(crate) fn has_moved_beyond(&self, i: usize, body: &ContactBody, limit_m: f64) -> bool {
        moved_beyond(body, &self.listed_at_m[i], limit_m * limit_m)
    }

    fn moved_beyond(&self, bodies: &[ContactBody], limit_m: f64) -> bool {
        let limit_m2 = limit_m * limit_m;
        !self.are_of(bodies)
            || bodies
                .iter()
                .zip(&self.listed_at_m)
                .any(|(body, listed)| moved_beyond(body, listed, limit_m2))
    }

    /// Makes the lists again for the bodies as they are.
    pub(crate) fn rebuild(&mut self, bodies: &[ContactBody], obstacles: &ObstacleSet, parallel: bool) {
        let n = bodies.len();
        if parallel {
            self.grid
                .candidate_pairs_in_parallel(bodies, self.skin_m, &mut self.pairs);
        } else {
            self.grid.candidate_pairs(bodies, self.skin_m, &mut self.pairs);
        }
        self.obstacle_candidates.clear();
        if !obstacles.is_empty() {
            let skin_m = self.skin_m;
            if parallel {
                let blocks = n.div_ceil(Self::BLOCK_OPERATORS);
                self.found.resize_with(blocks, Default::default);
                self.found[..blocks]
                    .par_iter_mut()
                    .enumerate()
                    .for_each(|(block, (out, scratch))| {
                        out.clear();
                        let start = block * Self::BLOCK_OPERATORS;
                        for op in start..(start + Self::BLOCK_OPERATORS).min(n) {
                            obstacles_near(op, &bodies[op], obstacles, skin_m, scratch, out);
                        }
                    });
                for (found, _) in &self.found[..blocks] {
                    self.obstacle_candidates.extend_from_slice(found);
                }
            } else {
                for (op, body) in bodies.iter().enumerate() {
                    obstacles_near(
                        op,
                        body,
                        obstacles,
                        skin_m,
                        &mut self.scratch,
                        &mut self.obstacle_candidates,
                    );
                }
            }
        }
        starts(n, self.pairs.iter().map(|(a, _)| a.operator), &mut self.owned_start);
        starts(
            n,
            self.obstacle_candidates.iter().map(|(a, _)| a.operator),
            &mut self.obstacle_start,
        );
        // Every pair under both its operators, by a counting sort.
        starts(
            n,
            self.pairs.iter().flat_map(|(a, b)| [a.operator, b.operator]),
            &mut self.involved_start,
        );
        self.involved.clear();
        self.involved.resize(2 * self.pairs.len(), 0);
        self.fill.clear();
        self.fill.extend_from_slice(&self.involved_start[..n]);
        for (index, (a, b)) in self.pairs.iter().enumerate() {
            for op in [a.operator, b.operator] {
                let slot = &mut self.fill[op as usize];
                self.involved[*slot as usize] = index as u32;
                *slot += 1;
            }
        }
        self.listed_at_m.clear();
        self.listed_at_m.extend(bodies.iter().map(|b| b.position_m));
        self.generation += 1;
    }

    /// Whether operator `i` could touch another body before its particles
    /// have moved `reach_m` each and every other operator's
    /// `reach_of(operator, particle)`: a gap between two spheres below the
    /// sum of their reaches (step control, docs/step-control.md).
    ///
    /// The lists must have been made since the particles moved more than
    /// `skin/2 − reach` for every reach; each pair's sum is taken in the same
    /// order from either side, so both its operators see the same answer.
    pub(crate) fn is_near_another(
        &self,
        i: usize,
        bodies: &[ContactBody],
        reach_m: &[f64; 3],
        reach_of: impl Fn(usize, usize) -> f64,
    ) -> bool {
        let involved = &self.involved[self.involved_start[i] as usize..self.involved_start[i + 1] as usize];
        let reach = |op: usize, k: usize| if op == i { reach_m[k] } else { reach_of(op, k) };
        involved.iter().any(|&p| {
            let (a, b) = self.pairs[p as usize];
            let (ia, ib) = (a.operator as usize, b.operator as usize);
            let (body_a, body_b) = (&bodies[ia], &bodies[ib]);
            if body_a.posture == Posture::Down && body_b.posture == Posture::Down {
                return false;
            }
            let (ka, kb) = (a.kind.index(), b.kind.index());
            let limit = body_a.radius_m[ka] + body_b.radius_m[kb] + reach(ia, ka) + reach(ib, kb);
            body_a.position_m[ka].distance_squared(body_b.position_m[kb]) < limit * limit
        })
    }

    /// Whether operator `i` could touch an obstacle before its particles
    /// have moved `reach_m` each: a gap between a sphere and an obstacle
    /// below its reach, as [`Self::is_near_another`] has it for bodies.
    /// Floor contacts are left to the caller: only falling bodies have them.
    pub(crate) fn is_near_an_obstacle(
        &self,
        i: usize,
        bodies: &[ContactBody],
        obstacles: &ObstacleSet,
        reach_m: &[f64; 3],
    ) -> bool {
        self.obstacles_of(i).iter().any(|&(a, obstacle)| {
            let k = a.kind.index();
            let body = &bodies[i];
            obstacles
                .sphere_contact(obstacle as usize, body.position_m[k], body.radius_m[k] + reach_m[k])
                .is_some()
        })
    }
}

/// How far each particle of `body` is from where it was `listed`, squared, m².
#[inline]
pub(super) fn moved_each_m2<'a>(body: &'a ContactBody, listed: &'a [DVec3; 3]) -> impl Iterator<Item = f64> + 'a {
    body.position_m.iter().zip(listed).map(|(p, q)| p.distance_squared(*q))
}

/// Whether a particle of `body` is more than `√limit_m2` from where it was
/// `listed`.
#[inline]
pub(super) fn moved_beyond(body: &ContactBody, listed: &[DVec3; 3], limit_m2: f64) -> bool {
    moved_each_m2(body, listed).any(|d2| d2 > limit_m2)
}

/// Appends the obstacles within the skin of each of operator `op`'s
/// particles; a body lying on the floor is an obstacle itself and looks for none.
pub(super) fn obstacles_near(
    op: usize,
    body: &ContactBody,
    obstacles: &ObstacleSet,
    skin_m: f64,
    scratch: &mut Vec<usize>,
    out: &mut Vec<(ParticleId, u32)>,
) {
    if body.posture == Posture::Down {
        return;
    }
    for kind in ParticleKind::ALL {
        let k = kind.index();
        scratch.clear();
        obstacles.candidates_near(body.position_m[k], body.radius_m[k] + skin_m, scratch);
        let id = ParticleId {
            operator: op as u32,
            kind,
        };
        out.extend(scratch.iter().map(|&o| (id, o as u32)));
    }
}

/// Fills `start` (`n + 1` long) so that the entries of operator `i`, in a
/// list of the `operators` given, are counted by `start[i]..start[i + 1]`.
fn starts(n: usize, operators: impl Iterator<Item = u32>, start: &mut Vec<u32>) {
    start.clear();
    start.resize(n + 1, 0);
    for op in operators {
        start[op as usize + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
}
