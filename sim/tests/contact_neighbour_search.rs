//! Who touches whom (MODEL.md §4): the neighbour grid finds exactly the
//! pairs a brute-force search finds, and contact history is keyed by the
//! contact's identity, not by where it falls in this step's list.

mod common;

use std::collections::BTreeSet;

use common::contact_helpers::Rng;
use glam::DVec3;
use quakesway_sim::contact::{
    ContactBody, ContactEventKind, ContactForces, ContactKey, ContactParams, ContactSet, NeighbourGrid, ParticleId,
    Posture,
};
use quakesway_sim::obstacle::ObstacleSet;
use quakesway_sim::operator::ParticleKind;

fn brute_force(bodies: &[ContactBody], skin: f64) -> Vec<(ParticleId, ParticleId)> {
    let mut pairs = Vec::new();
    for a in 0..bodies.len() {
        for b in a + 1..bodies.len() {
            if bodies[a].posture == Posture::Down && bodies[b].posture == Posture::Down {
                continue;
            }
            for ka in ParticleKind::ALL {
                for kb in ParticleKind::ALL {
                    let (i, j) = (ka.index(), kb.index());
                    let reach = bodies[a].radius_m[i] + bodies[b].radius_m[j] + skin;
                    if bodies[a].position_m[i].distance_squared(bodies[b].position_m[j]) < reach * reach {
                        pairs.push((
                            ParticleId {
                                operator: a as u32,
                                kind: ka,
                            },
                            ParticleId {
                                operator: b as u32,
                                kind: kb,
                            },
                        ));
                    }
                }
            }
        }
    }
    pairs.sort();
    pairs
}

fn random_body(rng: &mut Rng, centre: DVec3, spread: f64) -> ContactBody {
    let posture = match rng.next_u64() % 4 {
        0 => Posture::Down,
        1 => Posture::Falling,
        _ => Posture::Upright,
    };
    let p = |rng: &mut Rng| {
        centre
            + DVec3::new(
                rng.range(-spread, spread),
                rng.range(-spread, spread),
                rng.range(0.0, 1.8),
            )
    };
    ContactBody {
        position_m: [p(rng), p(rng), p(rng)],
        velocity_m_s: [DVec3::ZERO; 3],
        radius_m: [rng.range(0.05, 0.12), rng.range(0.1, 0.3), rng.range(0.05, 0.15)],
        apparent_mass_kg: [14.5, 26.6, 5.8],
        posture,
    }
}

fn two_threads() -> &'static rayon::ThreadPool {
    static POOL: std::sync::OnceLock<rayon::ThreadPool> = std::sync::OnceLock::new();
    POOL.get_or_init(|| rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap())
}

fn check(bodies: &[ContactBody], skin: f64, what: &str) -> usize {
    let mut grid = NeighbourGrid::default();
    let mut pairs = vec![(
        ParticleId {
            operator: 99,
            kind: ParticleKind::Foot,
        },
        ParticleId {
            operator: 98,
            kind: ParticleKind::Foot,
        },
    )];
    grid.candidate_pairs(bodies, skin, &mut pairs);
    let expected = brute_force(bodies, skin);
    assert_eq!(pairs, expected, "{what}: grid and brute force disagree");
    // In parallel, in blocks of particles, on two threads: the same list.
    let mut parallel = Vec::new();
    two_threads().install(|| grid.candidate_pairs_in_parallel(bodies, skin, &mut parallel));
    assert_eq!(
        parallel, expected,
        "{what}: the parallel search and brute force disagree"
    );
    // Lower id first, no pair within one operator, no duplicates.
    let unique: BTreeSet<_> = pairs.iter().collect();
    assert_eq!(unique.len(), pairs.len(), "{what}: duplicates");
    assert!(pairs.iter().all(|(a, b)| a.operator < b.operator));
    pairs.len()
}

#[test]
fn the_grid_finds_exactly_the_brute_force_pairs_in_random_crowds() {
    let mut rng = Rng(2011);
    let mut total = 0;
    for trial in 0..300 {
        let n = [2, 3, 7, 20, 60, 150][trial % 6];
        let room = rng.range(0.5, 12.0);
        let bodies: Vec<_> = (0..n)
            .map(|_| {
                let c = DVec3::new(rng.range(0.0, room), rng.range(0.0, room), 0.0);
                random_body(&mut rng, c, 0.4)
            })
            .collect();
        let skin = [0.0, ContactSet::SKIN_M, 0.3][trial % 3];
        total += check(&bodies, skin, &format!("trial {trial} ({n} bodies in {room:.1} m)"));
    }
    assert!(total > 1000, "the configurations hardly touch: {total} pairs");
}

#[test]
fn the_grid_coarsens_for_crowds_spread_very_far_apart_and_still_finds_every_pair() {
    let mut rng = Rng(77);
    let mut total = 0;
    for trial in 0..100 {
        // A few tight clusters kilometres apart: a fine grid over the whole
        // extent would have ~1e10 cells, so it must fall back to coarser ones.
        let clusters: Vec<DVec3> = (0..4)
            .map(|_| DVec3::new(rng.range(0.0, 5e4), rng.range(0.0, 5e4), 0.0))
            .collect();
        let n = 8 + trial % 30;
        let bodies: Vec<_> = (0..n)
            .map(|i| {
                let c = clusters[i % clusters.len()] + DVec3::new(rng.range(0.0, 1.0), rng.range(0.0, 1.0), 0.0);
                random_body(&mut rng, c, 0.3)
            })
            .collect();
        total += check(&bodies, ContactSet::SKIN_M, &format!("spread trial {trial}"));
    }
    assert!(total > 100, "{total}");
    // Degenerate extents: everyone on one spot, and everyone on a line.
    let mut rng = Rng(5);
    let pile: Vec<_> = (0..30)
        .map(|_| random_body(&mut rng, DVec3::new(3.0, 3.0, 0.0), 0.01))
        .collect();
    check(&pile, ContactSet::SKIN_M, "pile");
    let line: Vec<_> = (0..50)
        .map(|i| {
            let mut b = random_body(&mut rng, DVec3::new(0.3 * i as f64, 7.0, 0.0), 0.2);
            for p in &mut b.position_m {
                p.y = 7.0;
            }
            b
        })
        .collect();
    check(&line, ContactSet::SKIN_M, "line");
}

#[test]
fn two_bodies_lying_on_the_floor_are_never_paired_but_a_lying_and_a_standing_one_are() {
    let body = |x: f64, posture| ContactBody {
        position_m: [
            DVec3::new(x, 0.0, 0.1),
            DVec3::new(x, 0.8, 0.16),
            DVec3::new(x, 1.6, 0.1),
        ],
        velocity_m_s: [DVec3::ZERO; 3],
        radius_m: [0.09, 0.16, 0.10],
        apparent_mass_kg: [14.5, 26.6, 5.8],
        posture,
    };
    let mut grid = NeighbourGrid::default();
    let mut pairs = Vec::new();
    grid.candidate_pairs(&[body(0.0, Posture::Down), body(0.1, Posture::Down)], 0.05, &mut pairs);
    assert!(pairs.is_empty(), "{pairs:?}");
    grid.candidate_pairs(
        &[body(0.0, Posture::Down), body(0.1, Posture::Upright)],
        0.05,
        &mut pairs,
    );
    assert!(!pairs.is_empty());
    assert_eq!(
        pairs,
        brute_force(&[body(0.0, Posture::Down), body(0.1, Posture::Upright)], 0.05)
    );
}

fn mover(x: f64, y: f64, v: DVec3) -> ContactBody {
    ContactBody {
        position_m: [DVec3::new(x, y, 1.5), DVec3::new(x, y, 0.9), DVec3::new(x, y, 0.1)],
        velocity_m_s: [v; 3],
        radius_m: [0.09, 0.16, 0.10],
        apparent_mass_kg: [14.5, 26.6, 5.8],
        posture: Posture::Upright,
    }
}

#[test]
fn a_contact_keeps_its_tangential_spring_when_other_contacts_come_and_go_around_it() {
    // Contact X: operator 1's head against operator 2's head, the heads
    // sliding slowly past each other so the tangential spring builds up.
    // In the second run operator 0 comes in to touch operator 1's foot for a
    // while: its contacts sort before X in the step's list, moving X's slot.
    let obstacles = ObstacleSet::new(Vec::new());
    let run = |intruder: bool| {
        let mut set = ContactSet::new(ContactParams::default());
        let mut out = ContactForces::default();
        let mut forces = Vec::new();
        let mut starts_of_x = 0;
        for step in 0..60 {
            let t = step as f64 * 1e-4;
            let mut b1 = mover(0.0, 0.0, DVec3::ZERO);
            // Heads at 0.17 m (overlap 1 cm), others apart.
            let mut b2 = mover(0.17, 0.0, DVec3::new(0.0, 0.02, 0.0));
            b2.position_m[0].y = 0.02 * t;
            b2.position_m[1] = DVec3::new(5.0, 5.0, 0.9);
            b2.position_m[2] = DVec3::new(5.0, 5.0, 0.1);
            b1.position_m[1] = DVec3::new(-5.0, 5.0, 0.9);
            let near = intruder && (10..40).contains(&step);
            // The intruder's foot touches operator 1's foot; the rest is far away.
            let mut b0 = mover(-3.0, -3.0, DVec3::ZERO);
            if near {
                b0.position_m[2] = DVec3::new(-0.19, 0.0, 0.1);
            }
            set.step(&[b0, b1, b2], &obstacles, t, 1e-4, &mut out);
            let x = ContactKey::pair(
                ParticleId {
                    operator: 2,
                    kind: ParticleKind::Head,
                },
                ParticleId {
                    operator: 1,
                    kind: ParticleKind::Head,
                },
            );
            let contact = out.active.iter().find(|c| c.key == x).expect("X stays in contact");
            if near {
                assert!(
                    out.active.iter().any(|c| c.key.first().operator == 0),
                    "the intruder touches"
                );
                assert_eq!(
                    out.active.first().unwrap().key.first().operator,
                    0,
                    "and sorts before X"
                );
            }
            starts_of_x += out
                .events
                .iter()
                .filter(|e| e.key == x && e.kind == ContactEventKind::Started)
                .count();
            let n = contact.normal;
            let tangential = (contact.force_n - n * contact.force_n.dot(n)).length();
            forces.push((contact.force_n, out.body_n[2][0], tangential));
        }
        (forces, starts_of_x)
    };
    let (alone, starts_alone) = run(false);
    let (crowded, starts_crowded) = run(true);
    assert_eq!((starts_alone, starts_crowded), (1, 1), "X must not restart");
    assert_eq!(alone, crowded, "X's history must not depend on the contacts around it");
    // And the spring did build up over the whole contact, through the
    // intruder's visit: Kt v_t dt a step (Kt = Kn/4 = 2.5e5 N/m, v_t = 0.02 m/s).
    let growth = alone[59].2 - alone[1].2;
    let expected = 2.5e5 * 0.02 * 58.0 * 1e-4;
    assert!((growth - expected).abs() < 0.01 * expected, "{growth} vs {expected}");
}

#[test]
fn listing_the_bodies_in_another_order_relabels_the_contacts_and_changes_no_force() {
    // Operator indices are the particles' identities; listing the same
    // bodies in reverse order is a relabelling, and every force, tangential
    // springs included, must follow the bodies. Every contact's own force is
    // the same bit for bit; a particle with several contacts sums them in
    // key order, which the relabelling changes, so its total may differ in
    // the last bits.
    let mut rng = Rng(3);
    let n = 12;
    let mut bodies: Vec<ContactBody> = (0..n)
        .map(|i| {
            let mut b = mover(0.25 * (i % 4) as f64, 0.3 * (i / 4) as f64, DVec3::ZERO);
            for k in 0..3 {
                b.position_m[k] += rng.vector(0.05);
                b.velocity_m_s[k] = rng.vector(0.3);
            }
            b
        })
        .collect();
    let obstacles = ObstacleSet::new(Vec::new());
    let mut forward = ContactSet::new(ContactParams::default());
    let mut backward = ContactSet::new(ContactParams::default());
    let (mut out_f, mut out_b) = (ContactForces::default(), ContactForces::default());
    let mut contacts = 0;
    // 2000 steps at up to ~0.5 m/s: the particles move several skins, so the
    // neighbour lists are rebuilt on the way.
    for step in 0..2000 {
        let t = step as f64 * 1e-4;
        let reversed: Vec<_> = bodies.iter().rev().copied().collect();
        forward.step(&bodies, &obstacles, t, 1e-4, &mut out_f);
        backward.step(&reversed, &obstacles, t, 1e-4, &mut out_b);
        contacts += out_f.active.len();
        assert_eq!(out_f.active.len(), out_b.active.len());
        let relabel = |p: ParticleId| ParticleId {
            operator: (n - 1) as u32 - p.operator,
            kind: p.kind,
        };
        for c in &out_f.active {
            let ContactKey::Pair(a, b) = c.key else {
                panic!("no obstacles here")
            };
            let key = ContactKey::pair(relabel(a), relabel(b));
            let other = out_b.active.iter().find(|d| d.key == key).expect("the same contact");
            // The relabelled key may name the particles the other way round.
            let sign = if key.first() == relabel(a) { 1.0 } else { -1.0 };
            assert_eq!(c.force_n, other.force_n * sign, "step {step}: {:?}", c.key);
            assert_eq!(c.overlap_m, other.overlap_m);
        }
        for i in 0..n {
            for k in 0..3 {
                for (f, b) in [
                    (out_f.body_n[i][k], out_b.body_n[n - 1 - i][k]),
                    (out_f.applied_n[i][k], out_b.applied_n[n - 1 - i][k]),
                ] {
                    let scale = out_f.active.iter().map(|c| c.force_n.length()).fold(1.0, f64::max);
                    assert!(
                        (f - b).length() <= 1e-12 * scale,
                        "step {step}, body {i}: {f:?} vs {b:?}"
                    );
                }
            }
        }
        // Move the bodies (prescribed motion; the forces are only observed).
        for b in &mut bodies {
            for k in 0..3 {
                let v = b.velocity_m_s[k];
                b.position_m[k] += v * 1e-4;
            }
        }
    }
    assert!(contacts > 1000, "{contacts}");
}

#[test]
fn the_contact_key_is_canonical_whichever_particle_is_found_first() {
    let a = ParticleId {
        operator: 3,
        kind: ParticleKind::Foot,
    };
    let b = ParticleId {
        operator: 1,
        kind: ParticleKind::Head,
    };
    assert_eq!(ContactKey::pair(a, b), ContactKey::pair(b, a));
    assert_eq!(ContactKey::pair(a, b), ContactKey::Pair(b, a));
    assert_eq!(ContactKey::pair(a, b).first(), b);
}
