//! The spring-dashpot law on its own (MODEL.md §4): the normal force never
//! pulls, the Coulomb cap, the sliding rescale of the tangential spring, the
//! spring's rotation into the tangent plane, harmonic-mean stiffness of
//! unlike particles, damping as a ratio or as coefficients, and the
//! first-step onset correction.

mod common;

use common::contact_helpers::Rng;
use glam::DVec3;
use quakesway_sim::contact::{
    ContactBody, ContactForces, ContactLaw, ContactParams, ContactSet, Damping, PairParams, ParticleStiffness, Posture,
};
use quakesway_sim::obstacle::ObstacleSet;

const DT: f64 = 1e-4;

fn pair(zeta: f64, friction: f64) -> PairParams {
    PairParams {
        damping: Damping::Ratio(zeta),
        friction,
    }
}

fn random_law(rng: &mut Rng) -> ContactLaw {
    let kn = rng.range(1e4, 2e6);
    let kt = kn * rng.range(0.0, 1.0);
    let damping = if rng.unit() < 0.5 {
        Damping::Ratio(rng.range(0.0, 1.2))
    } else {
        Damping::Coefficients {
            normal_n_s_per_m: rng.range(0.0, 1e4),
            tangential_n_s_per_m: rng.range(0.0, 1e4),
        }
    };
    let pair = PairParams {
        damping,
        friction: rng.range(0.0, 1.0),
    };
    let mass = if rng.unit() < 0.1 {
        f64::INFINITY
    } else {
        rng.range(1.0, 40.0)
    };
    if mass.is_infinite() {
        // An infinite pair mass only comes with coefficients.
        ContactLaw::new(
            kn,
            kt,
            mass,
            &PairParams {
                damping: Damping::Coefficients {
                    normal_n_s_per_m: 3e3,
                    tangential_n_s_per_m: 1e3,
                },
                friction: pair.friction,
            },
        )
    } else {
        ContactLaw::new(kn, kt, mass, &pair)
    }
}

#[test]
fn the_normal_force_never_pulls_and_friction_never_exceeds_the_cap() {
    let mut rng = Rng(0x5eed_0001);
    let mut sliding = 0;
    let mut pulling_clamped = 0;
    for _ in 0..200_000 {
        let law = random_law(&mut rng);
        let n = rng.unit_vector();
        let overlap = rng.range(0.0, 0.02);
        let v_rel = rng.vector(3.0);
        let onset = rng.unit() < 0.2;
        let mut spring = rng.vector(0.01);
        let force = law.force(overlap, n, v_rel, DT, onset, &mut spring);
        let f_n = force.normal_n.dot(n);
        assert!(f_n >= 0.0, "pulls: {force:?}");
        // The normal force lies along n; the tangential one across it.
        assert!((force.normal_n - n * f_n).length() <= 1e-12 * force.normal_n.length().max(1.0));
        assert!(force.tangential_n.dot(n).abs() <= 1e-9 * force.tangential_n.length().max(1e-9));
        let cap = law.friction * force.normal_n.length();
        assert!(
            force.tangential_n.length() <= cap * (1.0 + 1e-12) + 1e-12,
            "above the Coulomb cap: {force:?} cap {cap}"
        );
        assert!(force.onset_secs >= 0.0 && force.onset_secs <= DT);
        if !onset {
            assert_eq!(force.onset_secs, 0.0);
        }
        // The returned spring lies in the tangent plane.
        assert!(
            spring.dot(n).abs() <= 1e-12 * spring.length().max(1e-12),
            "spring out of plane"
        );
        if force.sliding {
            sliding += 1;
            // While sliding, Kt δt + Ct v_t is exactly the Coulomb cap.
            let v_t = v_rel - n * v_rel.dot(n);
            let rescaled = spring * law.kt + v_t * law.ct;
            assert!(
                (rescaled - force.tangential_n).length() <= 1e-9 * cap.max(1.0),
                "sliding rescale: {rescaled:?} vs {:?}",
                force.tangential_n
            );
            assert!((rescaled.length() - cap).abs() <= 1e-9 * cap.max(1.0));
        }
        if law.kn * overlap + law.cn * v_rel.dot(n) < 0.0 && !onset {
            pulling_clamped += 1;
            assert_eq!(force.normal_n, DVec3::ZERO);
            assert_eq!(force.tangential_n, DVec3::ZERO, "no friction without a normal force");
        }
    }
    // Both branches were exercised.
    assert!(
        sliding > 10_000 && pulling_clamped > 10_000,
        "{sliding} sliding, {pulling_clamped} clamped"
    );
}

#[test]
fn separating_fast_gives_no_force_at_all() {
    let law = ContactLaw::new(1e6, 2.5e5, 14.5, &pair(0.5, 0.3));
    let mut spring = DVec3::new(0.0, 1e-3, 0.0);
    // δ = 1 mm, separating at 1 m/s: Kn δ = 1000 N, Cn v = 3808 N.
    let f = law.force(1e-3, DVec3::X, DVec3::new(-1.0, 0.2, 0.0), DT, false, &mut spring);
    assert_eq!(f.normal_n, DVec3::ZERO);
    assert_eq!(f.tangential_n, DVec3::ZERO);
    assert!(f.sliding);
    // The spring is rescaled to what a zero cap leaves: Kt δt + Ct v_t = 0.
    let v_t = DVec3::new(0.0, 0.2, 0.0);
    assert!((spring * law.kt + v_t * law.ct).length() < 1e-12);
}

#[test]
fn the_tangential_spring_accumulates_v_t_dt_while_it_sticks() {
    let law = ContactLaw::new(1e6, 2.5e5, 14.5, &pair(0.5, 0.4));
    let n = DVec3::Z;
    let v = DVec3::new(0.01, -0.02, 0.0);
    let mut spring = DVec3::ZERO;
    for k in 1..=20 {
        let f = law.force(5e-3, n, v, DT, false, &mut spring);
        assert!(!f.sliding);
        let expected = v * (k as f64 * DT);
        assert!(
            (spring - expected).length() < 1e-15,
            "step {k}: {spring:?} vs {expected:?}"
        );
        let ft = expected * law.kt + v * law.ct;
        assert!((f.tangential_n - ft).length() < 1e-9);
        // f_n = Kn δ + Cn v_n, with no normal velocity.
        assert!((f.normal_n - n * (law.kn * 5e-3)).length() < 1e-9);
    }
}

#[test]
fn the_spring_is_rotated_into_the_tangent_plane_keeping_its_length() {
    let law = ContactLaw::new(1e6, 2.5e5, 14.5, &pair(0.5, 0.4));
    let mut rng = Rng(42);
    for _ in 0..1000 {
        let n = rng.unit_vector();
        let previous = rng.vector(1e-3);
        let mut spring = previous;
        // No relative velocity, deep overlap: no sliding, the spring only rotates.
        let f = law.force(0.01, n, DVec3::ZERO, DT, false, &mut spring);
        assert!(!f.sliding);
        assert!(spring.dot(n).abs() < 1e-15, "not in the tangent plane");
        assert!((spring.length() - previous.length()).abs() < 1e-15, "length changed");
        let in_plane = previous - n * previous.dot(n);
        assert!(
            spring.normalize().dot(in_plane.normalize()) > 1.0 - 1e-12,
            "not the projection's direction"
        );
        assert!((f.tangential_n - spring * law.kt).length() < 1e-9);
    }
    // A spring along the new normal has no tangential direction left: it is dropped.
    let mut spring = DVec3::new(0.0, 0.0, 1e-3);
    law.force(0.01, DVec3::Z, DVec3::ZERO, DT, false, &mut spring);
    assert_eq!(spring, DVec3::ZERO);
}

#[test]
fn damping_as_a_ratio_refers_to_the_pair_mass_and_coefficients_are_taken_as_given() {
    let (kn, kt, m) = (1e6, 2.5e5, 26.6);
    let ratio = ContactLaw::new(kn, kt, m, &pair(0.5, 0.3));
    assert!((ratio.cn - 2.0 * 0.5 * (kn * m).sqrt()).abs() < 1e-9);
    assert!((ratio.ct - 2.0 * 0.5 * (kt * m).sqrt()).abs() < 1e-9);
    let coefficients = |m: f64| {
        ContactLaw::new(
            kn,
            kt,
            m,
            &PairParams {
                damping: Damping::Coefficients {
                    normal_n_s_per_m: 1234.0,
                    tangential_n_s_per_m: 567.0,
                },
                friction: 0.3,
            },
        )
    };
    for m in [1.0, 26.6, f64::INFINITY] {
        let law = coefficients(m);
        assert_eq!((law.cn, law.ct), (1234.0, 567.0), "mass {m}");
    }
    // The forces follow: f_n = Cn v_n at zero overlap after the first step.
    for law in [ratio, coefficients(26.6)] {
        let mut spring = DVec3::ZERO;
        let f = law.force(1e-9, DVec3::X, DVec3::new(0.5, 0.0, 0.0), DT, false, &mut spring);
        assert!((f.normal_n.x - (law.kn * 1e-9 + law.cn * 0.5)).abs() < 1e-9);
    }
    // Through the contact set, the ratio uses the pair's effective mass
    // m_a m_b / (m_a + m_b), and coefficients ignore it.
    for (damping, expected_cn) in [
        (Damping::Ratio(0.5), 2.0 * 0.5 * (1e6_f64 * (10.0 * 30.0 / 40.0)).sqrt()),
        (
            Damping::Coefficients {
                normal_n_s_per_m: 1234.0,
                tangential_n_s_per_m: 567.0,
            },
            1234.0,
        ),
    ] {
        let params = ContactParams {
            body_body: PairParams { damping, friction: 0.4 },
            ..ContactParams::default()
        };
        let f = head_head_force(params, [10.0, 30.0], 1e-3, 0.2);
        // Not the first step: Kn δ + Cn v_n.
        let expected = 1e6 * 1e-3 + expected_cn * 0.2;
        assert!((f - expected).abs() < 1e-6 * expected, "{damping:?}: {f} vs {expected}");
    }
}

/// Two heads overlapping by `overlap_m` and closing at `closing_m_s`; the
/// normal force on the first in the second step of the contact (after the
/// onset step), with the heads put back where they were.
fn head_head_force(params: ContactParams, masses: [f64; 2], overlap_m: f64, closing_m_s: f64) -> f64 {
    let mut set = ContactSet::new(params);
    let obstacles = ObstacleSet::new(Vec::new());
    let mut out = ContactForces::default();
    let body = |x: f64, v: f64, m: f64, y_far: f64| ContactBody {
        position_m: [
            DVec3::new(x, 0.0, 1.5),
            DVec3::new(x, y_far, 50.0),
            DVec3::new(x, y_far, 100.0),
        ],
        velocity_m_s: [DVec3::new(v, 0.0, 0.0), DVec3::ZERO, DVec3::ZERO],
        radius_m: [0.09, 0.16, 0.10],
        apparent_mass_kg: [m, 26.6, 5.8],
        posture: Posture::Upright,
    };
    let bodies = [
        body(0.0, closing_m_s, masses[0], -10.0),
        body(0.18 - overlap_m, 0.0, masses[1], 10.0),
    ];
    set.step(&bodies, &obstacles, 0.0, DT, &mut out);
    set.step(&bodies, &obstacles, DT, DT, &mut out);
    assert_eq!(out.active.len(), 1);
    assert!(out.events.is_empty(), "the second step is not an onset");
    -out.body_n[0][0].x
}

#[test]
fn unlike_particles_use_the_harmonic_mean_stiffness_and_like_ones_the_table_value() {
    let law = ContactLaw::for_pair(1e6, 2.5e5, 1.2e5, 3e4, 10.0, &pair(0.5, 0.4));
    let harmonic = |a: f64, b: f64| 2.0 * a * b / (a + b);
    assert!((law.kn - harmonic(1e6, 1.2e5)).abs() < 1e-6);
    assert!((law.kt - harmonic(2.5e5, 3e4)).abs() < 1e-6);
    let like = ContactLaw::for_pair(1e6, 2.5e5, 1e6, 2.5e5, 10.0, &pair(0.5, 0.4));
    assert_eq!((like.kn, like.kt), (1e6, 2.5e5));

    // Through the contact set: a head resting on another body's foot (no
    // velocity), so the force is Kn δ with the harmonic-mean Kn.
    let params = ContactParams {
        head: ParticleStiffness {
            normal_n_per_m: 8e5,
            tangential_ratio: 0.25,
        },
        ..ContactParams::default()
    };
    let foot_kn = params.foot.normal_n_per_m;
    let mut set = ContactSet::new(params);
    let obstacles = ObstacleSet::new(Vec::new());
    let mut out = ContactForces::default();
    let a = ContactBody {
        position_m: [
            DVec3::new(0.0, 0.0, 0.25),
            DVec3::new(0.0, -5.0, 1.0),
            DVec3::new(0.0, -5.0, 0.1),
        ],
        velocity_m_s: [DVec3::ZERO; 3],
        radius_m: [0.09, 0.16, 0.10],
        apparent_mass_kg: [14.5, 26.6, 5.8],
        posture: Posture::Falling,
    };
    let overlap = 0.004;
    let b = ContactBody {
        position_m: [
            DVec3::new(3.0, 3.0, 1.5),
            DVec3::new(3.0, 3.0, 0.9),
            DVec3::new(0.0, 0.0, 0.25 - (0.19 - overlap)),
        ],
        velocity_m_s: [DVec3::ZERO; 3],
        radius_m: [0.09, 0.16, 0.10],
        apparent_mass_kg: [14.5, 26.6, 5.8],
        posture: Posture::Upright,
    };
    set.step(&[a, b], &obstacles, 0.0, DT, &mut out);
    assert_eq!(out.active.len(), 1, "{:?}", out.active);
    let expected = harmonic(8e5, foot_kn) * overlap;
    let got = out.body_n[0][0].z;
    assert!((got - expected).abs() < 1e-9 * expected, "{got} vs {expected}");
    assert_eq!(out.body_n[1][2], -out.body_n[0][0]);
}

#[test]
fn the_first_step_is_taken_at_the_velocity_the_contact_has_already_slowed_to() {
    // MODEL.md §4/§6 and the doc comment of `ContactLaw::force`: the
    // particles began to overlap τ = δn / v_n before the step; the force of
    // the first step uses v_n (1 − Cn τ / m), the spring grows over τ, and
    // `applied_n` adds the impulse of those τ seconds.
    let m = 14.5;
    let law = ContactLaw::new(1e6, 2.5e5, m, &pair(0.5, 0.4));
    let (v_n, v_t) = (0.8, 0.05);
    let tau = 0.3 * DT;
    let overlap = v_n * tau;
    let mut spring = DVec3::ZERO;
    let f = law.force(overlap, DVec3::X, DVec3::new(v_n, v_t, 0.0), DT, true, &mut spring);
    assert!((f.onset_secs - tau).abs() < 1e-18);
    let slowed = v_n * (1.0 - law.cn * tau / m);
    let expected_n = law.kn * overlap + law.cn * slowed;
    assert!((f.normal_n.x - expected_n).abs() < 1e-9 * expected_n);
    assert!(
        (spring.y - v_t * tau).abs() < 1e-18,
        "the spring grows over τ: {spring:?}"
    );
    let applied = f.applied_n(DT);
    assert!((applied - f.total_n() * (1.0 + tau / DT)).length() < 1e-9);
    // A contact found already separating, or deeper than one step's travel,
    // is clipped: τ ≤ dt.
    let mut spring = DVec3::ZERO;
    let deep = law.force(1e-2, DVec3::X, DVec3::new(0.1, 0.0, 0.0), DT, true, &mut spring);
    assert_eq!(deep.onset_secs, DT);
    let mut spring = DVec3::ZERO;
    let leaving = law.force(1e-5, DVec3::X, DVec3::new(-0.1, 0.0, 0.0), DT, true, &mut spring);
    assert_eq!(leaving.onset_secs, 0.0);
    assert_eq!(leaving.applied_n(DT), leaving.total_n());
}
