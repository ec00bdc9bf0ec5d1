//! With balance control off, upright stance is unstable and a tiny lean grows
//! at the rate the linearisation predicts (MODEL.md §2.1, §3.1, issue 2).
//!
//! The simulated growth rate of the angles is compared with the largest
//! positive real eigenvalue of `LinearPlane::a`. The sagittal plane has the
//! hip spring τp. In the fastest unstable mode the trunk tilts about −0.3
//! times the legs, so τp acts when the body leans forward (θ1 > 0, θ2 < θ1:
//! arched back) and not when it leans backward. A backward lean therefore
//! grows at the rate of `LinearPlane` (τp off). A forward lean grows at the
//! rate of the linearisation with τp always on, built here from the `d`s.

mod common;

use common::operator_helpers::{
    Paper, first_time_reaching, growth_between, growth_rate, largest_real_eigenvalue, linearisation,
    open_floor_scenario, passive_body, simulation, standing, still,
};
use quakesway_sim::control::LinearPlane;
use quakesway_sim::operator::{Body, OperatorState, Plane, PlaneCoefficients, PlaneState};
use quakesway_sim::runner::NullSink;

const LEAN: f64 = 1e-14;

struct Case {
    name: &'static str,
    body: Body,
    /// Initial θ1 = θ2 per plane (sagittal, frontal).
    lean: [f64; 2],
}

fn tiny_lean(theta: f64) -> PlaneState {
    PlaneState {
        theta1_rad: theta,
        theta2_rad: theta,
        ..PlaneState::default()
    }
}

/// `(t, θ1, θ2)` at every step, per plane (sagittal, frontal).
type Samples = [Vec<(f64, f64, f64)>; 2];

/// Per case and plane, `(t, θ1, θ2)` at every step until every leaning plane
/// reaches 1e-3 rad.
fn simulate(cases: &[Case]) -> Vec<Samples> {
    let operators = cases
        .iter()
        .enumerate()
        .map(|(i, c)| standing(c.name, [2.0 + 3.0 * i as f64, 5.0], 0.0, c.body.clone()))
        .collect();
    let mut scenario = open_floor_scenario([30.0, 10.0], operators, still());
    scenario.duration_secs = Some(8.0);
    let mut sim = simulation(scenario);
    for (i, c) in cases.iter().enumerate() {
        let op = sim.operator_mut(i).unwrap();
        let mut s: OperatorState = op.state.clone();
        s.sagittal = tiny_lean(c.lean[0]);
        s.frontal = tiny_lean(c.lean[1]);
        op.set_state(s);
    }
    let mut out: Vec<Samples> = cases.iter().map(|_| [Vec::new(), Vec::new()]).collect();
    let record = |sim: &quakesway_sim::runner::Simulation, out: &mut Vec<Samples>| {
        for (i, op) in sim.operators().iter().enumerate() {
            for plane in Plane::ALL {
                let p = op.state.plane(plane);
                out[i][plane.index()].push((sim.time_secs(), p.theta1_rad, p.theta2_rad));
            }
        }
    };
    record(&sim, &mut out);
    while !sim.is_finished() {
        sim.step(&mut NullSink);
        record(&sim, &mut out);
        let done = sim.operators().iter().zip(cases).all(|(op, c)| {
            Plane::ALL
                .iter()
                .all(|&p| c.lean[p.index()] == 0.0 || op.state.plane(p).theta1_rad.abs() > 1e-3)
        });
        if done {
            break;
        }
    }
    out
}

#[test]
fn linear_plane_matches_the_linearisation_of_the_paper_equations() {
    let body = Body::default();
    for plane in Plane::ALL {
        let params = body.plane(plane);
        let lp = LinearPlane::new(&PlaneCoefficients::new(&body, params), body.gravity_m_s2);
        let (a, b) = linearisation(&Paper::new(&body, params), body.gravity_m_s2, false);
        assert!((lp.a - a).norm() < 1e-12 * a.norm(), "{plane:?}: A {} vs {a}", lp.a);
        assert!((lp.b - b).norm() < 1e-12 * b.norm(), "{plane:?}: B {} vs {b}", lp.b);
    }
}

#[test]
fn control_off_a_tiny_lean_grows_at_the_rate_of_the_linearisation() {
    let mut different = passive_body();
    different.frontal.cart_viscosity_n_s_per_m = 120.0;
    different.frontal.hip_viscosity_n_m_s_per_rad = 30.0;
    different.sagittal.hip_viscosity_n_m_s_per_rad = 2.0;
    let cases = [
        Case {
            name: "backward",
            body: passive_body(),
            lean: [-LEAN, 0.0],
        },
        Case {
            name: "forward",
            body: passive_body(),
            lean: [LEAN, 0.0],
        },
        Case {
            name: "left",
            body: passive_body(),
            lean: [0.0, LEAN],
        },
        Case {
            name: "right",
            body: passive_body(),
            lean: [0.0, -LEAN],
        },
        Case {
            name: "other viscosities, backward",
            body: different.clone(),
            lean: [-LEAN, 0.0],
        },
        Case {
            name: "other viscosities, forward",
            body: different.clone(),
            lean: [LEAN, 0.0],
        },
        Case {
            name: "other viscosities, left",
            body: different,
            lean: [0.0, 3.0 * LEAN],
        },
    ];
    let runs = simulate(&cases);
    for (case, run) in cases.iter().zip(&runs) {
        for plane in Plane::ALL {
            if case.lean[plane.index()] == 0.0 {
                // Nothing leans in this plane, and nothing ever should.
                assert!(run[plane.index()].iter().all(|(_, a, b)| *a == 0.0 && *b == 0.0));
                continue;
            }
            let params = case.body.plane(plane);
            let g = case.body.gravity_m_s2;
            let lp = LinearPlane::new(&PlaneCoefficients::new(&case.body, params), g);
            let lambda_off = largest_real_eigenvalue(&lp.a);
            let paper = Paper::new(&case.body, params);
            let lambda_on = largest_real_eigenvalue(&linearisation(&paper, g, true).0);
            let samples = &run[plane.index()];
            // The window: |θ1| from 1e-7 to 1e-4 rad, after the slower modes
            // have died out and before the nonlinearity (θ² ~ 1e-8) shows.
            let theta1: Vec<(f64, f64)> = samples.iter().map(|(t, a, _)| (*t, *a)).collect();
            let theta2: Vec<(f64, f64)> = samples.iter().map(|(t, _, b)| (*t, *b)).collect();
            let (ta, tb) = (first_time_reaching(&theta1, 1e-7), first_time_reaching(&theta1, 1e-4));
            let (rate1, rate2) = (growth_rate(&theta1, 1e-7, 1e-4), growth_between(&theta2, ta, tb));
            let window: Vec<_> = samples.iter().filter(|(t, _, _)| (ta..=tb).contains(t)).collect();
            assert!(!window.is_empty());
            let arched = window.iter().all(|(_, a, b)| b - a < 0.0);
            let straight = window.iter().all(|(_, a, b)| b - a >= 0.0);
            let spring_acts = paper.k_p > 0.0 && arched;
            assert!(arched || straight, "{}: θ2 − θ1 changes sign in the window", case.name);
            let expected = if spring_acts { lambda_on } else { lambda_off };
            eprintln!(
                "{} {plane:?}: window {ta:.3}-{tb:.3} s, growth θ1 {rate1:.6} θ2 {rate2:.6} s⁻¹; LinearPlane λmax {lambda_off:.6}, with τp on {lambda_on:.6}; τp acting: {spring_acts}",
                case.name
            );
            for rate in [rate1, rate2] {
                let rel = (rate - expected).abs() / expected;
                assert!(
                    rel < 0.01,
                    "{} {plane:?}: growth {rate} vs eigenvalue {expected} ({rel:.2e})",
                    case.name
                );
            }
            match (plane, case.lean[plane.index()] > 0.0) {
                // Forward lean in the sagittal plane arches the trunk back: τp acts.
                (Plane::Sagittal, true) => assert!(spring_acts, "{}: τp should act", case.name),
                _ => assert!(!spring_acts, "{}: τp should not act", case.name),
            }
        }
    }
}
