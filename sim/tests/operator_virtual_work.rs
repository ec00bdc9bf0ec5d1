//! The 3D combination of the two planes and contact forces by virtual work
//! (MODEL.md §2.2, §2.3, issue 2).
//!
//! - Particle centres follow the formulas of §2.2.
//! - The Jacobian columns are the derivatives of the centres, and the particle
//!   velocities are `J q̇`, both against finite differences.
//! - `Q = Jᵀ F` equals the finite-difference virtual work `F · δP` for a
//!   constant force at the head, the hip and the foot, over all six
//!   coordinates (ξ moves the CoP along its plane's axis; heading fixed).
//! - With `F = 0` the generalised forces are zero, and one step of an operator
//!   is paper eqs. (1)-(3) integrated by semi-implicit Euler; with `F ≠ 0` the
//!   same step with `Q = Jᵀ F` added.

mod common;

use common::operator_helpers::{XorShift, paper_particles, paper_step, passive_body, step_mismatch};
use glam::{DVec2, DVec3};
use quakesway_sim::operator::{
    Body, ContactFormulation, KineticEnergy, OperatorMode, OperatorState, ParticleGeometry, ParticleKind, Plane,
    PlaneState,
};
use quakesway_sim::runner::{SimOperator, StepContext};
use quakesway_sim::scenario::ResolvedOperator;

fn random_state(rng: &mut XorShift) -> OperatorState {
    let plane = |rng: &mut XorShift| PlaneState {
        theta1_rad: rng.sym(0.8),
        theta2_rad: rng.sym(0.8),
        theta1_rate_rad_s: rng.sym(3.0),
        theta2_rate_rad_s: rng.sym(3.0),
    };
    OperatorState {
        cop_m: DVec2::new(rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0)),
        cop_velocity_m_s: DVec2::new(rng.sym(2.0), rng.sym(2.0)),
        heading_rad: rng.sym(std::f64::consts::PI),
        sagittal: plane(rng),
        frontal: plane(rng),
        mode: OperatorMode::Standing,
    }
}

/// The state with the generalised coordinates `q = (ξf, θ1f, θ2f, ξl, θ1l, θ2l)`
/// moved by `dq`: ξ moves the CoP along its plane's axis, the heading stays.
fn moved(s: &OperatorState, dq: &[f64; 6]) -> OperatorState {
    let mut m = s.clone();
    m.cop_m += s.axis(Plane::Sagittal) * dq[0] + s.axis(Plane::Frontal) * dq[3];
    m.sagittal.theta1_rad += dq[1];
    m.sagittal.theta2_rad += dq[2];
    m.frontal.theta1_rad += dq[4];
    m.frontal.theta2_rad += dq[5];
    m
}

fn positions(body: &Body, s: &OperatorState) -> [DVec3; 3] {
    ParticleGeometry::new(body, s).position_m
}

fn q_dot(s: &OperatorState) -> [f64; 6] {
    let (f, l) = (s.axis(Plane::Sagittal), s.axis(Plane::Frontal));
    [
        s.cop_velocity_m_s.dot(f),
        s.sagittal.theta1_rate_rad_s,
        s.sagittal.theta2_rate_rad_s,
        s.cop_velocity_m_s.dot(l),
        s.frontal.theta1_rate_rad_s,
        s.frontal.theta2_rate_rad_s,
    ]
}

#[test]
fn particle_centres_follow_the_formulas_of_section_2_2() {
    let body = Body::default();
    let mut rng = XorShift::new(11);
    for _ in 0..500 {
        let s = random_state(&mut rng);
        let got = positions(&body, &s);
        let want = paper_particles(&body, &s);
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).length() < 1e-12,
                "particle {k}: {} vs {}",
                got[k],
                want[k]
            );
        }
    }
    // Upright: foot at r_foot, hip at L1, head at L1 + L2 above the CoP.
    let s = OperatorState::upright(DVec2::new(2.0, 3.0), 0.7);
    let [head, hip, foot] = positions(&body, &s);
    assert_eq!(foot, DVec3::new(2.0, 3.0, body.foot_radius_m));
    assert!((hip - DVec3::new(2.0, 3.0, body.leg_length_m)).length() < 1e-15);
    assert!((head - DVec3::new(2.0, 3.0, body.leg_length_m + body.trunk_length_m)).length() < 1e-15);
}

#[test]
fn jacobian_columns_and_velocities_match_finite_differences() {
    let body = Body::default();
    let mut rng = XorShift::new(12);
    let h = 1e-5;
    let mut worst_column = 0.0_f64;
    let mut worst_velocity = 0.0_f64;
    for _ in 0..300 {
        let s = random_state(&mut rng);
        let g = ParticleGeometry::new(&body, &s);
        for j in 0..6 {
            let mut dq = [0.0; 6];
            dq[j] = h;
            let plus = positions(&body, &moved(&s, &dq));
            dq[j] = -h;
            let minus = positions(&body, &moved(&s, &dq));
            for k in 0..3 {
                let fd = (plus[k] - minus[k]) / (2.0 * h);
                let err = (fd - g.jacobian[k][j]).length();
                worst_column = worst_column.max(err);
                assert!(
                    err < 1e-8,
                    "particle {k}, coordinate {j}: J {} vs FD {fd}",
                    g.jacobian[k][j]
                );
            }
        }
        // Ṗ = J q̇ against the centres moved along q̇.
        let qd = q_dot(&s);
        let plus = positions(&body, &moved(&s, &qd.map(|v| v * h)));
        let minus = positions(&body, &moved(&s, &qd.map(|v| -v * h)));
        for k in 0..3 {
            let fd = (plus[k] - minus[k]) / (2.0 * h);
            let err = (fd - g.velocity_m_s[k]).length();
            worst_velocity = worst_velocity.max(err);
            assert!(err < 1e-8, "particle {k}: velocity {} vs FD {fd}", g.velocity_m_s[k]);
        }
    }
    eprintln!("worst |J − FD| {worst_column:e} m/unit, worst |Ṗ − FD| {worst_velocity:e} m/s");
}

#[test]
fn generalised_force_equals_finite_difference_virtual_work() {
    let body = Body::default();
    let mut rng = XorShift::new(13);
    let mut worst_central = 0.0_f64;
    let mut worst_first_order = 0.0_f64;
    for n in 0..600 {
        let s = random_state(&mut rng);
        let g = ParticleGeometry::new(&body, &s);
        // One particle at a time (head, hip, foot), then all three at once.
        let which = n % 4;
        let mut forces = [DVec3::ZERO; 3];
        for (k, f) in forces.iter_mut().enumerate() {
            if which == 3 || which == k {
                *f = DVec3::new(rng.sym(2000.0), rng.sym(2000.0), rng.sym(2000.0));
            }
        }
        let q = g.virtual_work(&forces);
        let q = [q[0][0], q[0][1], q[0][2], q[1][0], q[1][1], q[1][2]];
        assert_eq!(
            ContactFormulation::VirtualWork.generalised_forces(&body, &s, &g, &forces),
            g.virtual_work(&forces)
        );
        let scale = 1e-6;
        let dq: [f64; 6] = std::array::from_fn(|_| rng.sym(scale));
        let dq_norm = dq.iter().map(|v| v * v).sum::<f64>().sqrt();
        let f_norm = forces.iter().map(|f| f.length()).sum::<f64>();
        let predicted: f64 = q.iter().zip(&dq).map(|(a, b)| a * b).sum();
        let p0 = positions(&body, &s);
        let plus = positions(&body, &moved(&s, &dq));
        let minus = positions(&body, &moved(&s, &dq.map(|v| -v)));
        let work = |a: &[DVec3; 3], b: &[DVec3; 3]| -> f64 { (0..3).map(|k| forces[k].dot(a[k] - b[k])).sum() };
        // Central difference: exact to second order.
        let central = 0.5 * work(&plus, &minus);
        let rel = (central - predicted).abs() / (f_norm * dq_norm);
        worst_central = worst_central.max(rel);
        assert!(
            rel < 1e-7,
            "central virtual work {central} vs Q·δq {predicted} (rel {rel:e})"
        );
        // One-sided: equal to first order, the rest is O(|δq|²).
        let forward = work(&plus, &p0);
        let second_order = (forward - predicted).abs() / (f_norm * dq_norm * dq_norm);
        worst_first_order = worst_first_order.max(second_order);
        assert!(
            second_order < 5.0,
            "F·ΔP − Q·δq = {:e} is not O(|δq|²)",
            forward - predicted
        );
    }
    eprintln!(
        "worst |F·δP − Q·δq| / (|F||δq|): central {worst_central:e}; one-sided / |δq|²: {worst_first_order:.3} m"
    );
}

#[test]
fn a_head_force_gives_the_expected_generalised_forces_upright() {
    // Upright, facing +y: a forward push F at the head gives Qξf = F,
    // Qθ1f = F L1, Qθ2f = F L2, and nothing in the frontal plane.
    let body = Body::default();
    let s = OperatorState::upright(DVec2::new(1.0, 1.0), std::f64::consts::FRAC_PI_2);
    let g = ParticleGeometry::new(&body, &s);
    let f = 100.0;
    let q = g.virtual_work(&[DVec3::new(0.0, f, 0.0), DVec3::ZERO, DVec3::ZERO]);
    let want = [[f, f * body.leg_length_m, f * body.trunk_length_m], [0.0; 3]];
    for p in 0..2 {
        for i in 0..3 {
            assert!((q[p][i] - want[p][i]).abs() < 1e-12, "{q:?} vs {want:?}");
        }
    }
    // A vertical force upright does no virtual work on any coordinate.
    let q = g.virtual_work(&[DVec3::Z * 500.0, DVec3::Z * 500.0, DVec3::Z * 500.0]);
    assert!(q.iter().flatten().all(|v| v.abs() < 1e-12), "{q:?}");
    // The paper's printed terms (MODEL.md §2.3): f_foot, f_hip L1, (f_head − f_hip) L2.
    let forces = [
        DVec3::new(0.0, 30.0, 0.0),
        DVec3::new(-20.0, 50.0, 7.0),
        DVec3::new(0.0, 11.0, 0.0),
    ];
    let paper = ContactFormulation::Paper.generalised_forces(&body, &s, &g, &forces);
    let (l1, l2) = (body.leg_length_m, body.trunk_length_m);
    let want = [
        [11.0, 50.0 * l1, (30.0 - 50.0) * l2],
        [0.0, 20.0 * l1, (0.0 - 20.0) * l2],
    ];
    for p in 0..2 {
        for i in 0..3 {
            assert!((paper[p][i] - want[p][i]).abs() < 1e-12, "{paper:?} vs {want:?}");
        }
    }
}

/// One step of an operator, against paper eqs. (1)-(3) solved here and
/// integrated by semi-implicit Euler, with `p̈ = ξ̈f e_f + ξ̈l e_l`
/// (MODEL.md §2.2). Control is off so that only the equations are compared.
fn check_one_step(forces: [DVec3; 3], vertical_motion: bool, seed: u64) {
    let body = passive_body();
    let spec = ResolvedOperator {
        name: "probe".into(),
        body: body.clone(),
        start_m: DVec2::new(5.0, 5.0),
        heading_rad: 0.0,
        route_m: Vec::new(),
        walking_speed_m_s: 0.5,
        reaction_delay_secs: 0.0,
    };
    let mut rng = XorShift::new(seed);
    let mut worst = 0.0_f64;
    for _ in 0..300 {
        let mut s = random_state(&mut rng);
        // Inside the fall limits, so the step stays a plain dynamic step.
        for p in [&mut s.sagittal, &mut s.frontal] {
            p.theta1_rad *= 0.5;
            p.theta2_rad *= 0.5;
        }
        let mut op = SimOperator::new(&spec).unwrap();
        op.set_state(s.clone());
        let floor = DVec3::new(rng.sym(6.0), rng.sym(6.0), rng.sym(4.0));
        let dt = 1e-4;
        let ctx = StepContext {
            time_secs: 0.0,
            dt_secs: dt,
            floor_m_s2: floor,
            vertical_motion,
            walk_trigger_secs: None,
            formulation: ContactFormulation::VirtualWork,
            // `paper_step` is the paper's equations: the horizontal form.
            kinetic_energy: KineticEnergy::Horizontal,
            coarse: None,
        };
        let geometry = ParticleGeometry::new(&body, &s);
        let q = geometry.virtual_work(&forces);
        if forces == [DVec3::ZERO; 3] {
            assert_eq!(q, [[0.0; 3]; 2], "zero force, non-zero generalised force");
        }
        op.advance(&ctx, &forces, None);

        let g = if vertical_motion {
            body.gravity_m_s2 + floor.z
        } else {
            body.gravity_m_s2
        };
        let expected = paper_step(&body, &s, floor, g, q, dt);
        let got = &op.state;
        let (rel, abs) = step_mismatch(&s, got, &expected, dt);
        worst = worst.max(rel);
        assert!(
            rel < 1e-8 && abs < 1e-12,
            "step from {s:?} (floor {floor}, forces {forces:?}): got {got:?}, want {expected:?}"
        );
        assert_eq!(got.heading_rad, s.heading_rad, "the heading only turns while walking");
    }
    eprintln!("forces {forces:?}, vertical {vertical_motion}: worst relative velocity-change error {worst:e}");
}

#[test]
fn with_no_force_an_operator_step_is_paper_equations_1_to_3() {
    check_one_step([DVec3::ZERO; 3], false, 21);
    check_one_step([DVec3::ZERO; 3], true, 22);
}

#[test]
fn contact_forces_enter_an_operator_step_as_virtual_work() {
    let head = DVec3::new(300.0, -120.0, 40.0);
    let hip = DVec3::new(-500.0, 200.0, -60.0);
    let foot = DVec3::new(80.0, 90.0, 0.0);
    check_one_step([head, DVec3::ZERO, DVec3::ZERO], false, 31);
    check_one_step([DVec3::ZERO, hip, DVec3::ZERO], false, 32);
    check_one_step([DVec3::ZERO, DVec3::ZERO, foot], false, 33);
    check_one_step([head, hip, foot], true, 34);
}

#[test]
fn particle_kinds_index_the_geometry_in_head_hip_foot_order() {
    let body = Body::default();
    let s = OperatorState::upright(DVec2::ZERO, 0.0);
    let g = ParticleGeometry::new(&body, &s);
    assert!(g.position(ParticleKind::Head).z > g.position(ParticleKind::Hip).z);
    assert!(g.position(ParticleKind::Hip).z > g.position(ParticleKind::Foot).z);
}
