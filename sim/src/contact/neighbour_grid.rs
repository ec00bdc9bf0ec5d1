use glam::DVec3;
use rayon::prelude::*;

use super::{ContactBody, ParticleId, Posture};
use crate::operator::ParticleKind;

/// Candidate particle pairs of different operators within reach of each
/// other, found through a uniform grid over the particles, so the cost grows
/// linearly with the number of operators (MODEL.md §4).
#[derive(Clone, Debug, Default)]
pub struct NeighbourGrid {
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    particle_cells: Vec<u32>,
    /// The next free slot of each cell while filling: kept, so that making
    /// the lists again allocates nothing once the buffers have grown.
    fill: Vec<u32>,
    /// The pairs each block of particles found, when they are looked for
    /// in parallel.
    found: Vec<Vec<(ParticleId, ParticleId)>>,
}

impl NeighbourGrid {
    /// The most cells a grid may have per particle: a room much larger than
    /// the crowd in it gets coarser cells rather than a huge, empty grid.
    const MAX_CELLS_PER_PARTICLE: usize = 4;
    /// Particles per block when the pairs are looked for in parallel.
    const BLOCK_PARTICLES: usize = 96;

    /// Fills `pairs` with every pair of particles of different operators
    /// whose centres are closer than `Ri + Rj + skin_m`, sorted, lower id
    /// first. Pairs of two bodies lying on the floor are left out: neither moves.
    pub fn candidate_pairs(&mut self, bodies: &[ContactBody], skin_m: f64, pairs: &mut Vec<(ParticleId, ParticleId)>) {
        self.find_pairs(bodies, skin_m, pairs, false);
    }

    /// [`Self::candidate_pairs`], with the particles' neighbours looked for
    /// in parallel on the current rayon pool: the same pairs, in the same
    /// order, on any number of threads.
    pub fn candidate_pairs_in_parallel(
        &mut self,
        bodies: &[ContactBody],
        skin_m: f64,
        pairs: &mut Vec<(ParticleId, ParticleId)>,
    ) {
        self.find_pairs(bodies, skin_m, pairs, true);
    }

    fn find_pairs(
        &mut self,
        bodies: &[ContactBody],
        skin_m: f64,
        pairs: &mut Vec<(ParticleId, ParticleId)>,
        parallel: bool,
    ) {
        pairs.clear();
        let count = bodies.len() * 3;
        if bodies.len() < 2 {
            return;
        }
        let mut min = DVec3::splat(f64::INFINITY);
        let mut max = DVec3::splat(f64::NEG_INFINITY);
        let mut max_radius = 0.0_f64;
        for body in bodies {
            for (p, r) in body.position_m.iter().zip(body.radius_m) {
                min = min.min(*p);
                max = max.max(*p);
                max_radius = max_radius.max(r);
            }
        }
        if !min.is_finite() || !max.is_finite() {
            return;
        }
        let mut cell = 2.0 * max_radius + skin_m;
        let extent = (max - min).truncate();
        let dims = |cell: f64| ((extent.x / cell) as usize + 1, (extent.y / cell) as usize + 1);
        let (mut nx, mut ny) = dims(cell);
        let limit = Self::MAX_CELLS_PER_PARTICLE * count + 16;
        while nx.saturating_mul(ny) > limit {
            cell *= 2.0;
            (nx, ny) = dims(cell);
        }
        let cells = nx * ny;
        let cell_of = |p: DVec3| -> (usize, usize) {
            let ix = (((p.x - min.x) / cell) as usize).min(nx - 1);
            let iy = (((p.y - min.y) / cell) as usize).min(ny - 1);
            (ix, iy)
        };

        // Counting sort of particle indices into cells.
        self.cell_start.clear();
        self.cell_start.resize(cells + 1, 0);
        self.particle_cells.clear();
        for body in bodies {
            for p in &body.position_m {
                let (ix, iy) = cell_of(*p);
                let c = (iy * nx + ix) as u32;
                self.particle_cells.push(c);
                self.cell_start[c as usize + 1] += 1;
            }
        }
        for c in 0..cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.cell_items.clear();
        self.cell_items.resize(count, 0);
        self.fill.clear();
        self.fill.extend_from_slice(&self.cell_start);
        for (index, c) in self.particle_cells.iter().enumerate() {
            let slot = &mut self.fill[*c as usize];
            self.cell_items[*slot as usize] = index as u32;
            *slot += 1;
        }

        let (cell_start, cell_items) = (&self.cell_start, &self.cell_items);
        // Each particle's pairs with the particles of later operators in
        // the nine cells around it, sorted: a pure function of the particle,
        // so the blocks can be looked through in any order, on any thread.
        // Particle indices run in id order (operator, then kind in
        // `ParticleKind::ALL` order), so the particles' sorted pairs one
        // after another are all the pairs sorted: a few to sort for each
        // particle, in its block, instead of all of them on one thread after
        // (BENCHMARKS.md, 2026-12-22).
        let pairs_of = |a: usize, out: &mut Vec<(ParticleId, ParticleId)>| {
            let first = out.len();
            let (op_a, kind_a) = (a / 3, a % 3);
            let body_a = &bodies[op_a];
            let pa = body_a.position_m[kind_a];
            let (ix, iy) = cell_of(pa);
            for cy in iy.saturating_sub(1)..=(iy + 1).min(ny - 1) {
                for cx in ix.saturating_sub(1)..=(ix + 1).min(nx - 1) {
                    let c = cy * nx + cx;
                    let items = &cell_items[cell_start[c] as usize..cell_start[c + 1] as usize];
                    for &b in items {
                        let b = b as usize;
                        let op_b = b / 3;
                        if op_b <= op_a {
                            continue;
                        }
                        let body_b = &bodies[op_b];
                        if body_a.posture == Posture::Down && body_b.posture == Posture::Down {
                            continue;
                        }
                        let kind_b = b % 3;
                        let reach = body_a.radius_m[kind_a] + body_b.radius_m[kind_b] + skin_m;
                        if pa.distance_squared(body_b.position_m[kind_b]) < reach * reach {
                            out.push((particle(op_a, kind_a), particle(op_b, kind_b)));
                        }
                    }
                }
            }
            out[first..].sort_unstable();
        };
        if parallel {
            let blocks = count.div_ceil(Self::BLOCK_PARTICLES);
            self.found.resize_with(blocks, Vec::new);
            self.found[..blocks]
                .par_iter_mut()
                .enumerate()
                .for_each(|(block, out)| {
                    out.clear();
                    let start = block * Self::BLOCK_PARTICLES;
                    (start..(start + Self::BLOCK_PARTICLES).min(count)).for_each(|a| pairs_of(a, out));
                });
            for found in &self.found[..blocks] {
                pairs.extend_from_slice(found);
            }
        } else {
            (0..count).for_each(|a| pairs_of(a, pairs));
        }
        debug_assert!(pairs.is_sorted());
    }
}

fn particle(operator: usize, kind: usize) -> ParticleId {
    ParticleId {
        operator: operator as u32,
        kind: ParticleKind::ALL[kind],
    }
}
