use glam::DVec3;

use super::{
    ActiveContact, ContactBody, ContactEvent, ContactEventKind, ContactKey, ContactLaw, ContactParams, NeighbourGrid,
    ParticleId, Posture,
};
use crate::obstacle::ObstacleSet;
use crate::operator::ParticleKind;

/// The history a contact carries from step to step.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ContactRecord {
    key: ContactKey,
    spring_m: DVec3,
    started_secs: f64,
    peak_force_n: f64,
    peak_secs: f64,
}

/// A contact found in this step, before its force.
#[derive(Clone, Copy, Debug)]
struct Touch {
    key: ContactKey,
    overlap_m: f64,
    normal: DVec3,
    point_m: DVec3,
    v_rel_m_s: DVec3,
    law: ContactLaw,
}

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
}

/// All contacts of a scenario: neighbour lists refreshed as the particles
/// move, and each contact's history keyed by its identity (MODEL.md §4).
#[derive(Debug)]
pub struct ContactSet {
    params: ContactParams,
    skin_m: f64,
    grid: NeighbourGrid,
    pairs: Vec<(ParticleId, ParticleId)>,
    obstacle_candidates: Vec<(ParticleId, u32)>,
    listed_at_m: Vec<[DVec3; 3]>,
    records: Vec<ContactRecord>,
    previous: Vec<ContactRecord>,
    touches: Vec<Touch>,
    scratch: Vec<usize>,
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
            skin_m: Self::SKIN_M,
            grid: NeighbourGrid::default(),
            pairs: Vec::new(),
            obstacle_candidates: Vec::new(),
            listed_at_m: Vec::new(),
            records: Vec::new(),
            previous: Vec::new(),
            touches: Vec::new(),
            scratch: Vec::new(),
        }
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
        out.reset(bodies.len());
        if self.lists_are_stale(bodies) {
            self.rebuild_lists(bodies, obstacles);
        }
        self.detect(bodies, participants, obstacles);

        // Two buffers swapped each step: no allocation once they have grown.
        std::mem::swap(&mut self.previous, &mut self.records);
        self.previous.sort_unstable_by_key(|r| r.key);
        let mut records = std::mem::take(&mut self.records);
        records.clear();
        let mut old = self.previous.iter().peekable();
        for touch in &self.touches {
            while let Some(r) = old.next_if(|r| r.key < touch.key) {
                out.events.push(ended(r, time_secs));
            }
            let previous = old.next_if(|r| r.key == touch.key);
            let onset = previous.is_none();
            let mut record = match previous {
                Some(r) => *r,
                None => {
                    out.events.push(ContactEvent {
                        secs: time_secs,
                        key: touch.key,
                        kind: ContactEventKind::Started,
                        point_m: touch.point_m,
                        normal_speed_m_s: touch.v_rel_m_s.dot(touch.normal),
                    });
                    ContactRecord {
                        key: touch.key,
                        spring_m: DVec3::ZERO,
                        started_secs: time_secs,
                        peak_force_n: 0.0,
                        peak_secs: time_secs,
                    }
                }
            };
            let force = touch.law.force(
                touch.overlap_m,
                touch.normal,
                touch.v_rel_m_s,
                dt_secs,
                onset,
                &mut record.spring_m,
            );
            let total = force.total_n();
            let magnitude = total.length();
            if magnitude > record.peak_force_n {
                record.peak_force_n = magnitude;
                record.peak_secs = time_secs;
            }
            records.push(record);
            let a = touch.key.first();
            let applied = force.applied_n(dt_secs);
            out.written.push(a.operator);
            match touch.key {
                ContactKey::Pair(_, b) => {
                    out.written.push(b.operator);
                    out.body_n[a.operator as usize][a.kind.index()] += total;
                    out.body_n[b.operator as usize][b.kind.index()] -= total;
                    out.applied_n[a.operator as usize][a.kind.index()] += applied;
                    out.applied_n[b.operator as usize][b.kind.index()] -= applied;
                }
                ContactKey::Obstacle(..) => {
                    out.body_n[a.operator as usize][a.kind.index()] += total;
                    out.applied_n[a.operator as usize][a.kind.index()] += applied;
                }
                ContactKey::Floor(_) => {
                    out.floor_n[a.operator as usize][a.kind.index()] += total;
                    out.applied_n[a.operator as usize][a.kind.index()] += applied;
                }
            }
            out.active.push(ActiveContact {
                key: touch.key,
                point_m: touch.point_m,
                normal: touch.normal,
                overlap_m: touch.overlap_m,
                force_n: total,
                sliding: force.sliding,
                closing_speed_m_s: touch.v_rel_m_s.dot(touch.normal),
            });
        }
        for r in old {
            out.events.push(ended(r, time_secs));
        }
        self.records = records;
    }

    /// Marks in `near` every operator that could touch another body or an
    /// obstacle before its particles have moved `reach_m` each: a gap between
    /// two spheres below the sum of their reaches, or between a sphere and an
    /// obstacle below its reach (step control, docs/step-control.md). Floor
    /// contacts are left to the caller: only falling bodies have them.
    ///
    /// The neighbour lists hold every pair that was within the skin when they
    /// were made; they are made again first if the particles have moved too
    /// far since for that to cover the reaches. Reaches beyond the skin mark
    /// everyone.
    pub fn mark_near(
        &mut self,
        bodies: &[ContactBody],
        obstacles: &ObstacleSet,
        reach_m: &[[f64; 3]],
        near: &mut [bool],
    ) {
        let most = reach_m.iter().flatten().fold(0.0_f64, |m, &r| m.max(r));
        // An unlisted pair is at least `skin − 2·moved` apart beyond touching,
        // and must be at least two reaches apart: moved ≤ skin/2 − reach.
        // Past 0.4 skin that would mean making the lists again every time.
        if !(most < 0.4 * self.skin_m) {
            near.iter_mut().for_each(|n| *n = true);
            return;
        }
        if self.moved_beyond(bodies, 0.5 * self.skin_m - most) {
            self.rebuild_lists(bodies, obstacles);
        }
        for &(a, b) in &self.pairs {
            let (ia, ib) = (a.operator as usize, b.operator as usize);
            let (body_a, body_b) = (&bodies[ia], &bodies[ib]);
            if body_a.posture == Posture::Down && body_b.posture == Posture::Down {
                continue;
            }
            let (ka, kb) = (a.kind.index(), b.kind.index());
            let limit = body_a.radius_m[ka] + body_b.radius_m[kb] + reach_m[ia][ka] + reach_m[ib][kb];
            if body_a.position_m[ka].distance_squared(body_b.position_m[kb]) < limit * limit {
                near[ia] = true;
                near[ib] = true;
            }
        }
        for &(a, obstacle) in &self.obstacle_candidates {
            let (i, k) = (a.operator as usize, a.kind.index());
            if near[i] {
                continue;
            }
            let body = &bodies[i];
            let grown = body.radius_m[k] + reach_m[i][k];
            if obstacles
                .sphere_contact(obstacle as usize, body.position_m[k], grown)
                .is_some()
            {
                near[i] = true;
            }
        }
    }

    fn lists_are_stale(&self, bodies: &[ContactBody]) -> bool {
        self.moved_beyond(bodies, 0.5 * self.skin_m)
    }

    /// Whether any particle has moved more than `limit_m` since the lists
    /// were made (or the bodies are not those listed).
    fn moved_beyond(&self, bodies: &[ContactBody], limit_m: f64) -> bool {
        if self.listed_at_m.len() != bodies.len() {
            return true;
        }
        let limit = limit_m * limit_m;
        bodies.iter().zip(&self.listed_at_m).any(|(body, listed)| {
            body.position_m
                .iter()
                .zip(listed)
                .any(|(p, q)| p.distance_squared(*q) > limit)
        })
    }

    fn rebuild_lists(&mut self, bodies: &[ContactBody], obstacles: &ObstacleSet) {
        self.grid.candidate_pairs(bodies, self.skin_m, &mut self.pairs);
        self.obstacle_candidates.clear();
        if !obstacles.is_empty() {
            for (op, body) in bodies.iter().enumerate() {
                if body.posture == Posture::Down {
                    continue;
                }
                for kind in ParticleKind::ALL {
                    let k = kind.index();
                    self.scratch.clear();
                    obstacles.candidates_near(body.position_m[k], body.radius_m[k] + self.skin_m, &mut self.scratch);
                    let id = ParticleId {
                        operator: op as u32,
                        kind,
                    };
                    self.obstacle_candidates
                        .extend(self.scratch.iter().map(|&o| (id, o as u32)));
                }
            }
        }
        self.listed_at_m.clear();
        self.listed_at_m.extend(bodies.iter().map(|b| b.position_m));
    }

    fn detect(&mut self, bodies: &[ContactBody], participants: Option<&[bool]>, obstacles: &ObstacleSet) {
        self.touches.clear();
        let p = &self.params;
        let takes_part = |op: u32| participants.is_none_or(|m| m[op as usize]);
        for &(a, b) in &self.pairs {
            if !(takes_part(a.operator) && takes_part(b.operator)) {
                continue;
            }
            let (body_a, body_b) = (&bodies[a.operator as usize], &bodies[b.operator as usize]);
            // Two bodies at rest on the floor are two fixed obstacles: neither
            // can move, and their infinite masses would make the dashpot
            // 0 · ∞ (MODEL.md §3.4, §4).
            if body_a.posture == Posture::Down && body_b.posture == Posture::Down {
                continue;
            }
            let (ka, kb) = (a.kind.index(), b.kind.index());
            let r = body_a.position_m[ka] - body_b.position_m[kb];
            let reach = body_a.radius_m[ka] + body_b.radius_m[kb];
            let d2 = r.length_squared();
            if !(d2 < reach * reach) || d2 == 0.0 {
                continue;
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
            self.touches.push(Touch {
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
        for &(a, obstacle) in &self.obstacle_candidates {
            if !takes_part(a.operator) {
                continue;
            }
            let body = &bodies[a.operator as usize];
            let k = a.kind.index();
            let Some(c) = obstacles.sphere_contact(obstacle as usize, body.position_m[k], body.radius_m[k]) else {
                continue;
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
            self.touches.push(Touch {
                key: ContactKey::Obstacle(a, obstacle),
                overlap_m: c.overlap_m,
                normal: c.normal,
                point_m: c.point_m,
                v_rel_m_s: -body.velocity_m_s[k],
                law,
            });
        }
        for (op, body) in bodies.iter().enumerate() {
            if body.posture != Posture::Falling || !takes_part(op as u32) {
                continue;
            }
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
                self.touches.push(Touch {
                    key: ContactKey::Floor(ParticleId {
                        operator: op as u32,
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
        self.touches.sort_unstable_by_key(|t| t.key);
    }

    /// Whether any contact is active.
    pub fn any_active(&self) -> bool {
        !self.records.is_empty()
    }
}

fn mass(body: &ContactBody, k: usize) -> f64 {
    if body.posture == Posture::Down {
        f64::INFINITY
    } else {
        body.apparent_mass_kg[k]
    }
}

fn ended(r: &ContactRecord, time_secs: f64) -> ContactEvent {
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

impl ContactSet {
    /// Ends every open contact at `time_secs` (the end of a run), so that
    /// their peaks are reported, and returns the end events in key order.
    pub fn finish(&mut self, time_secs: f64) -> Vec<ContactEvent> {
        let mut records = std::mem::take(&mut self.records);
        records.sort_unstable_by_key(|r| r.key);
        records.iter().map(|r| ended(r, time_secs)).collect()
    }
}
