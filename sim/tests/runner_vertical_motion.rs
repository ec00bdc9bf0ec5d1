//! The vertical-motion option (MODEL.md §2.1): with `vertical_motion` on the
//! pendulums feel `g + a_z`; with it off `a_z` changes nothing in the
//! dynamics, but still counts towards the walking trigger.
//!
//! A constant vertical floor acceleration (a plain CSV record written here)
//! changes the growth rate of a tiny lean with control off to the largest
//! eigenvalue of the linearisation at `g + a_z`.

mod common;

use common::operator_helpers::{
    growth_rate, largest_real_eigenvalue, open_floor_scenario, passive_body, record, scratch_dir, simulation, standing,
    state_bits, still, walker, write_csv,
};
use quakesway_sim::control::LinearPlane;
use quakesway_sim::operator::{Body, OperatorMode, Plane, PlaneCoefficients, PlaneState};
use quakesway_sim::runner::{NullSink, Simulation};
use quakesway_sim::scenario::{GroundMotionSpec, Scaling, Scenario};

const LEAN: f64 = 1e-14;

fn csv_motion(name: &str, rows_gal: &[[f64; 3]]) -> GroundMotionSpec {
    let file = write_csv(&scratch_dir(name), "vertical.csv", 0.01, rows_gal);
    record(vec![file], Scaling::None)
}

/// Two passive operators: one leaning back (sagittal, τp idle), one left.
fn passive_scenario(motion: GroundMotionSpec, vertical_motion: bool) -> Scenario {
    let operators = vec![
        standing("back", [2.0, 5.0], 0.0, passive_body()),
        standing("left", [6.0, 5.0], 0.0, passive_body()),
    ];
    let mut scenario = open_floor_scenario([10.0, 10.0], operators, motion);
    scenario.vertical_motion = vertical_motion;
    scenario.duration_secs = Some(7.0);
    scenario
}

fn leaning(mut sim: Simulation) -> Simulation {
    for (i, plane) in [Plane::Sagittal, Plane::Frontal].into_iter().enumerate() {
        let op = sim.operator_mut(i).unwrap();
        let mut s = op.state.clone();
        let sign = if plane == Plane::Sagittal { -1.0 } else { 1.0 };
        *s.plane_mut(plane) = PlaneState {
            theta1_rad: sign * LEAN,
            theta2_rad: sign * LEAN,
            ..PlaneState::default()
        };
        op.set_state(s);
    }
    sim
}

/// Growth rates of θ1 of both operators, and the per-step state bits.
fn growth(sim: Simulation) -> ([f64; 2], Vec<Vec<u64>>) {
    let mut sim = leaning(sim);
    let mut samples = [Vec::new(), Vec::new()];
    let mut bits = Vec::new();
    while !sim.is_finished() {
        sim.step(&mut NullSink);
        let t = sim.time_secs();
        for (i, plane) in [Plane::Sagittal, Plane::Frontal].into_iter().enumerate() {
            samples[i].push((t, sim.operators()[i].state.plane(plane).theta1_rad));
        }
        bits.push(sim.operators().iter().flat_map(|o| state_bits(&o.state)).collect());
        if sim
            .operators()
            .iter()
            .all(|o| o.state.sagittal.theta1_rad.abs().max(o.state.frontal.theta1_rad.abs()) > 1e-3)
        {
            break;
        }
    }
    (samples.map(|s| growth_rate(&s, 1e-7, 1e-4)), bits)
}

fn predicted(body: &Body, plane: Plane, g: f64) -> f64 {
    let c = PlaneCoefficients::new(body, body.plane(plane));
    largest_real_eigenvalue(&LinearPlane::new(&c, g).a)
}

#[test]
fn with_vertical_motion_on_the_pendulums_feel_g_plus_a_z() {
    let body = passive_body();
    let g = body.gravity_m_s2;
    for az_gal in [300.0, -300.0] {
        let motion = csv_motion(&format!("vertical_{az_gal}"), &vec![[0.0, 0.0, az_gal]; 800]);
        let (rates, _) = growth(simulation(passive_scenario(motion, true)));
        let g_eff = g + az_gal * 0.01;
        for (i, plane) in [Plane::Sagittal, Plane::Frontal].into_iter().enumerate() {
            let want = predicted(&body, plane, g_eff);
            let still_floor = predicted(&body, plane, g);
            eprintln!(
                "a_z {az_gal} gal, {plane:?}: growth {:.5} s⁻¹, λmax at g + a_z {want:.5}, at g {still_floor:.5} (√((g + a_z)/g) × λ(g) = {:.5})",
                rates[i],
                still_floor * (g_eff / g).sqrt()
            );
            assert!(
                (rates[i] - want).abs() / want < 0.01,
                "{plane:?}: {} vs {want}",
                rates[i]
            );
            assert!(
                (rates[i] - still_floor).abs() / still_floor > 0.05,
                "a_z made no difference"
            );
        }
    }
}

#[test]
fn with_vertical_motion_off_a_z_changes_nothing_in_the_dynamics() {
    let body = passive_body();
    let motion = csv_motion("vertical_off", &vec![[0.0, 0.0, 300.0]; 800]);
    let (rates, with_az) = growth(simulation(passive_scenario(motion, false)));
    let (_, still_bits) = growth(simulation(passive_scenario(still(), false)));
    for (i, plane) in [Plane::Sagittal, Plane::Frontal].into_iter().enumerate() {
        let want = predicted(&body, plane, body.gravity_m_s2);
        assert!(
            (rates[i] - want).abs() / want < 0.01,
            "{plane:?}: {} vs {want}",
            rates[i]
        );
    }
    assert_eq!(with_az.len(), still_bits.len());
    if let Some(step) = with_az.iter().zip(&still_bits).position(|(a, b)| a != b) {
        panic!("a_z changed the motion at step {step} with vertical motion off");
    }
}

#[test]
fn the_vertical_component_counts_for_the_walking_trigger() {
    // Still for 2 s, then 70 gal vertical only; vertical motion off.
    for (az_gal, expected) in [(70.0, Some(2.0)), (50.0, None)] {
        let mut rows = vec![[0.0; 3]; 200];
        rows.extend(vec![[0.0, 0.0, az_gal]; 300]);
        let motion = csv_motion(&format!("vertical_trigger_{az_gal}"), &rows);
        let mut scenario = open_floor_scenario([10.0, 10.0], vec![walker("w", [2.0, 5.0], [6.0, 5.0], 0.5)], motion);
        scenario.duration_secs = Some(3.0);
        let mut sim = simulation(scenario);
        let trigger = sim.scenario().walk_trigger_secs;
        match expected {
            Some(t) => assert!(trigger.is_some_and(|x| (x - t).abs() < 1e-12), "trigger {trigger:?}"),
            None => assert_eq!(trigger, None),
        }
        let summary = sim.run(&mut NullSink, u64::MAX, |_| true);
        let op = &summary.operators[0];
        eprintln!(
            "a_z {az_gal} gal only: trigger {trigger:?}, walking from {:?}",
            op.walking_started_secs
        );
        match expected {
            Some(t) => {
                assert!(op.walking_started_secs.is_some_and(|x| (x - t).abs() < 1e-9));
                assert_eq!(sim.operators()[0].state.mode, OperatorMode::Walking);
            }
            None => {
                assert_eq!(op.walking_started_secs, None);
                assert_eq!(sim.operators()[0].state.mode, OperatorMode::Standing);
            }
        }
    }
}
