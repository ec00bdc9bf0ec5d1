//! Effort limits and the step-out limit `wf` (MODEL.md §3.1, §3.3).
//!
//! - `|fc| ≤ 250 N`, `|τ| ≤ 150 N·m` by default: a large error saturates at
//!   exactly the limit, a small one gets `u = −K (x − r)` unchanged.
//! - `wf = 1` while `|ξ − ξ_ref| ≤ s_max`; beyond it `wf = 0` when `fc` would
//!   push `|e|` further and `wf = 1` when it pulls back. The hip torque is
//!   never limited by `wf`.
//! - In a run, every step's control respects both rules.

mod common;

use common::operator_helpers::{el_centro_files, open_floor_scenario, record, simulation, standing};
use quakesway_sim::control::PlaneController;
use quakesway_sim::operator::{Body, Plane, PlaneCoefficients, PlaneControl, PlaneParams};
use quakesway_sim::runner::NullSink;
use quakesway_sim::scenario::Scaling;

fn controller(params: &PlaneParams) -> PlaneController {
    let body = Body::default();
    PlaneController::new(&PlaneCoefficients::new(&body, params), params, body.gravity_m_s2).unwrap()
}

fn with_gains(k: [[f64; 6]; 2]) -> PlaneController {
    let mut params = PlaneParams::sagittal_default();
    params.control = PlaneControl::Gains { k };
    controller(&params)
}

#[test]
fn default_effort_limits_are_250_n_and_150_n_m() {
    let s = PlaneParams::sagittal_default();
    let f = PlaneParams::frontal_default();
    for p in [&s, &f] {
        assert_eq!(p.max_cart_force_n, 250.0);
        assert_eq!(p.max_hip_torque_n_m, 150.0);
    }
    assert_eq!(s.step_out_m, 0.60);
    assert_eq!(f.step_out_m, 0.40);
}

#[test]
fn effort_limits_clamp_the_control() {
    let c = controller(&PlaneParams::sagittal_default());
    let r = [0.0; 6];
    // A small lean: linear, u = −K x.
    let x = [0.0, 1e-4, -5e-5, 0.0, 1e-4, 0.0];
    let out = c.control(&x, &r);
    let fc: f64 = -(0..6).map(|i| c.k[0][i] * x[i]).sum::<f64>();
    let tau: f64 = -(0..6).map(|i| c.k[1][i] * x[i]).sum::<f64>();
    assert!(fc.abs() < 250.0 && tau.abs() < 150.0);
    assert!((out.cart_force_n - fc).abs() <= 1e-12 * fc.abs().max(1.0));
    assert!((out.hip_torque_n_m - tau).abs() <= 1e-12 * tau.abs().max(1.0));
    assert_eq!(out.wf, 1.0);
    // Large errors either way saturate exactly at the limits.
    for sign in [1.0, -1.0] {
        let x = [0.0, sign * 0.3, sign * 0.2, 0.0, sign * 2.0, sign * 1.0];
        let out = c.control(&x, &r);
        let fc: f64 = -(0..6).map(|i| c.k[0][i] * x[i]).sum::<f64>();
        let tau: f64 = -(0..6).map(|i| c.k[1][i] * x[i]).sum::<f64>();
        assert!(fc.abs() > 250.0 && tau.abs() > 150.0, "not saturating: {fc} {tau}");
        assert_eq!(out.cart_force_n, 250.0 * fc.signum());
        assert_eq!(out.hip_torque_n_m, 150.0 * tau.signum());
    }
    // Limits from the body, not constants.
    let mut params = PlaneParams::frontal_default();
    params.max_cart_force_n = 40.0;
    params.max_hip_torque_n_m = 7.5;
    let c = controller(&params);
    let out = c.control(&[0.0, 0.3, 0.2, 0.0, 2.0, 1.0], &r);
    assert_eq!(out.cart_force_n.abs(), 40.0);
    assert_eq!(out.hip_torque_n_m.abs(), 7.5);
    // A NaN state does not become a finite force.
    let out = c.control(&[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0], &r);
    assert!(out.cart_force_n.is_nan() || out.hip_torque_n_m.is_nan());
}

#[test]
fn step_out_rule_wf() {
    // fc = −k e with k = 100 pulls the CoP back to the reference; the second
    // row gives a torque that wf must not touch.
    let pull = with_gains([[100.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 10.0]]);
    let push = with_gains([[-100.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 10.0]]);
    let s_max = 0.60;
    // The reference is away from zero, so e = ξ − ξ_ref is what counts.
    let reference = [4.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let at = |e: f64| [4.0 + e, 0.0, 0.0, 0.0, 0.0, 0.5];
    for (e, r) in [(0.3, 4.0), (-0.3, 4.0), (0.59, 4.0), (s_max, 0.0), (-s_max, 0.0)] {
        // Within the limit (|e| ≤ s_max, the limit itself included): wf = 1
        // whichever way fc acts.
        let x = [r + e, 0.0, 0.0, 0.0, 0.0, 0.5];
        for c in [&pull, &push] {
            let out = c.control(&x, &[r, 0.0, 0.0, 0.0, 0.0, 0.0]);
            assert_eq!(out.wf, 1.0, "e = {e}");
            assert!((out.cart_force_n - (-c.k[0][0] * e)).abs() < 1e-9);
        }
    }
    for e in [0.61, -0.61, 0.9, -2.0] {
        // Beyond: pulling back is allowed…
        let out = pull.control(&at(e), &reference);
        assert_eq!(out.wf, 1.0, "pulling back at e = {e}");
        assert!((out.cart_force_n - (-100.0 * e).clamp(-250.0, 250.0)).abs() < 1e-9);
        // …pushing further is not.
        let out = push.control(&at(e), &reference);
        assert_eq!(out.wf, 0.0, "pushing further at e = {e}");
        assert_eq!(out.cart_force_n, 0.0);
        assert_eq!(out.hip_torque_n_m, -5.0, "wf must not limit τ");
    }
    // The frontal plane's own s_max (0.40 m).
    let mut params = PlaneParams::frontal_default();
    params.control = PlaneControl::Gains {
        k: [[-100.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0; 6]],
    };
    let frontal = controller(&params);
    assert_eq!(frontal.control(&at(0.39), &reference).wf, 1.0);
    assert_eq!(frontal.control(&at(0.41), &reference).wf, 0.0);
}

/// A standing operator with a tiny step-out limit under El Centro: whenever
/// a step ran with `wf = 0` the CoP was past `s_max` from its reference and
/// the cart force was zero; the limits hold at every step; both happen.
#[test]
fn in_a_run_every_step_respects_the_effort_and_step_out_limits() {
    let mut body = Body::default();
    body.sagittal.step_out_m = 0.02;
    body.frontal.step_out_m = 0.02;
    let mut motion = record(el_centro_files(), Scaling::JmaIntensity(5.5));
    motion.window_secs = Some([0.0, 12.0]);
    let mut sim = simulation(open_floor_scenario(
        [10.0, 10.0],
        vec![standing("op", [5.0, 5.0], 30.0, body.clone())],
        motion,
    ));
    let (mut wf_zero, mut saturated_fc, mut saturated_tau, mut steps) = (0, 0, 0, 0);
    while !sim.is_finished() {
        let before = sim.operators()[0].clone();
        sim.step(&mut NullSink);
        let op = &sim.operators()[0];
        // In the step where it falls, the control is reset to zero (MODEL.md §3.4).
        if !op.state.mode.is_controlled() {
            break;
        }
        steps += 1;
        for plane in Plane::ALL {
            let u = op.control[plane.index()];
            let params = body.plane(plane);
            assert!(u.cart_force_n.abs() <= params.max_cart_force_n);
            assert!(u.hip_torque_n_m.abs() <= params.max_hip_torque_n_m);
            let e_axis = before.state.axis(plane);
            let lead = (before.state.cop_m - before.reference.position_m).dot(e_axis);
            if u.wf == 0.0 {
                wf_zero += 1;
                assert_eq!(u.cart_force_n, 0.0);
                assert!(
                    lead.abs() > params.step_out_m,
                    "wf = 0 with |e| = {} ≤ s_max at step {steps}, {plane:?}: before {:?} ref {:?}, after {:?}, u {u:?}",
                    lead.abs(),
                    before.state,
                    before.reference,
                    op.state
                );
            } else {
                assert_eq!(u.wf, 1.0);
                // wf = 1 beyond the limit only while fc pulls back.
                if lead.abs() > params.step_out_m {
                    assert!(u.cart_force_n * lead <= 0.0, "pushing further with wf = 1");
                }
            }
            saturated_fc += usize::from(u.cart_force_n.abs() == params.max_cart_force_n);
            saturated_tau += usize::from(u.hip_torque_n_m.abs() == params.max_hip_torque_n_m);
        }
    }
    eprintln!(
        "{steps} controlled steps: wf = 0 in {wf_zero} plane-steps, |fc| at limit in {saturated_fc}, |τ| at limit in {saturated_tau}"
    );
    assert!(wf_zero > 0, "the step-out limit never acted");
    assert!(saturated_fc > 0, "the cart force never reached its limit");
    assert!(steps > 10_000, "the operator fell after {steps} steps");
}
