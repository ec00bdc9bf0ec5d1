//! Windows taken apart from everyone against the same runs with the contact
//! step taken with the others (docs/step-control.md), beside furniture.

use super::Simulation;
use super::window_start::tests::{body_bits, simulation_of};
use crate::operator::{OperatorMode, PlaneState};
use crate::runner::NullSink;
use crate::runner::Summary;
use crate::scenario::{Furniture, FurnitureKind, LayoutSource, OperatorSpec, Scenario, bench_workloads};

/// 64 operators 2 m apart through the strong shaking for `steps` contact
/// steps, each with a cabinet 2 mm from its hip on the +x side, and each
/// changed by `each`.
fn beside_cabinets(steps: u64, mut each: impl FnMut(usize, &mut OperatorSpec)) -> Scenario {
    let mut scenario = bench_workloads::standing(64, steps);
    scenario.walk_threshold_gal = 1.0;
    let LayoutSource::Inline(layout) = &mut scenario.layout else {
        unreachable!("the bench's layouts are inline");
    };
    for (k, op) in scenario.operators.iter_mut().enumerate() {
        let [x, y] = op.start_m;
        layout.furniture.push(Furniture {
            name: format!("cabinet-{k}"),
            kind: FurnitureKind::Cabinet,
            centre_m: [x + op.body.hip_radius_m + 0.002 + 0.2, y],
            size_m: [0.4, 1.0, 2.0],
            yaw_deg: 0.0,
        });
        each(k, op);
    }
    scenario
}

/// Runs `scenario` apart from everyone and with the contact step taken
/// together, on two threads, window by window: every body is the same at
/// every window start, to the bit, and so are the summaries. `before` looks
/// at the run apart before each window and `after` after it; returns how
/// often `after` said yes.
fn apart_and_together<T>(
    scenario: &Scenario,
    prepare: impl Fn(&mut Simulation),
    before: impl Fn(&Simulation) -> T,
    after: impl Fn(&T, &Simulation, usize) -> bool,
) -> (usize, Summary) {
    let [mut apart, mut together] = [true, false].map(|takes_apart| {
        let mut sim = simulation_of(scenario.clone(), 2, takes_apart);
        prepare(&mut sim);
        sim
    });
    let mut said = 0;
    while !apart.is_finished() {
        let seen = before(&apart);
        // A window: its start, then the steps inside it.
        for sim in [&mut apart, &mut together] {
            sim.step(&mut NullSink);
            while !sim.is_finished() && !sim.control.is_window_start(sim.step) {
                sim.step(&mut NullSink);
            }
        }
        said += apart
            .control
            .apart()
            .iter()
            .filter(|&&i| after(&seen, &apart, i as usize))
            .count();
        assert_eq!(apart.step, together.step);
        assert!(
            body_bits(&apart) == body_bits(&together),
            "the bodies differ at step {}",
            apart.step
        );
    }
    let (apart, together) = (
        apart.run(&mut NullSink, u64::MAX, |_| true),
        together.run(&mut NullSink, u64::MAX, |_| true),
    );
    let json = |summary| serde_json::to_string(&summary).expect("a summary");
    assert!(json(apart.clone()) == json(together), "the summaries differ");
    (said, apart)
}

/// An operator apart from everyone that turns through its window has
/// moved on to the window's end, heading and all, by the steps its
/// contacts are spliced into: the peaks in its body frame are those of its
/// heading at each step. Each one faces its cabinet and sets off at once
/// towards a goal ahead and to the left, turning left at 20°/s (its 76°
/// turn takes longer than the run) as its hip brushes the cabinet.
#[test]
fn operators_apart_who_turn_give_the_peaks_of_the_contact_step_with_the_others() {
    let scenario = beside_cabinets(20_000, |_, op| {
        let [x, y] = op.start_m;
        op.heading_deg = Some(0.0);
        op.goal_m = Some([x + 0.2, y + 0.8]);
        op.walking_speed_m_s = 0.4;
        op.body.max_turn_rate_deg_per_s = 20.0;
    });
    let headings =
        |sim: &Simulation| -> Vec<u64> { sim.operators.iter().map(|o| o.state.heading_rad.to_bits()).collect() };
    let turned =
        |before: &Vec<u64>, sim: &Simulation, i: usize| sim.operators[i].state.heading_rad.to_bits() != before[i];
    let (turning_apart, summary) = apart_and_together(&scenario, |_| (), headings, turned);
    let touched = summary
        .operators
        .iter()
        .filter(|op| op.peak_contact_force_n.hip.magnitude > 0.0);
    eprintln!(
        "{turning_apart} windows apart with a turn; {} of 64 touched their cabinet",
        touched.count()
    );
    assert!(turning_apart > 0, "nobody turned in a window apart");
    assert!(
        summary
            .operators
            .iter()
            .all(|op| op.peak_contact_force_n.hip.magnitude > 0.0),
        "someone never touched its cabinet"
    );
}

/// Walkers that follow a short route along their cabinets, a waypoint and
/// a goal, reach them in windows apart from everyone as they would at the
/// contact step with the others.
#[test]
fn operators_apart_who_reach_their_goals_give_the_numbers_of_the_contact_step_with_the_others() {
    let scenario = beside_cabinets(30_000, |k, op| {
        let [x, y] = op.start_m;
        op.heading_deg = Some(90.0);
        op.waypoints_m = vec![[x + 0.02, y + 0.2]];
        op.goal_m = Some([x + 0.03, y + 0.45 + 0.005 * k as f64]);
        op.walking_speed_m_s = 0.5;
    });
    let modes = |sim: &Simulation| -> Vec<OperatorMode> { sim.operators.iter().map(|o| o.state.mode).collect() };
    let arrived = |before: &Vec<OperatorMode>, sim: &Simulation, i: usize| {
        before[i] == OperatorMode::Walking && sim.operators[i].state.mode == OperatorMode::Standing
    };
    let (arrived_apart, summary) = apart_and_together(&scenario, |_| (), modes, arrived);
    let reached = summary
        .operators
        .iter()
        .filter(|op| op.reached_goal_secs.is_some())
        .count();
    eprintln!("{arrived_apart} reached their goals in windows apart; {reached} of 64 in all");
    assert!(arrived_apart > 0, "nobody reached a goal in a window apart");
}

/// Operators that fall apart from everyone, land on the floor or against
/// a cabinet and come to rest in their windows give the numbers of the
/// same falls at the contact step with the others. Each is pushed at the
/// start to fall its own way; every other one has its cabinet 0.5 m off,
/// the others none.
#[test]
fn operators_apart_who_fall_give_the_numbers_of_the_contact_step_with_the_others() {
    let mut scenario = beside_cabinets(40_000, |_, _| ());
    let LayoutSource::Inline(layout) = &mut scenario.layout else {
        unreachable!("the bench's layouts are inline");
    };
    let mut k = 0;
    layout.furniture.retain(|_| {
        k += 1;
        k % 2 == 1
    });
    for cabinet in &mut layout.furniture {
        cabinet.centre_m[0] += 0.34;
    }
    let push_to_fall = |sim: &mut Simulation| {
        for i in 0..64 {
            let op = sim.operator_mut(i).expect("an operator");
            let mut state = op.state.clone();
            let angle = i as f64 * 0.7;
            let push = |rate_rad_s: f64| PlaneState {
                theta1_rate_rad_s: rate_rad_s,
                theta2_rate_rad_s: rate_rad_s,
                ..PlaneState::default()
            };
            let strength_rad_s = 1.0 + 0.4 * (i % 3) as f64;
            state.sagittal = push(strength_rad_s * angle.cos());
            state.frontal = push(strength_rad_s * angle.sin());
            op.set_state(state);
        }
    };
    let falling = |_: &(), sim: &Simulation, i: usize| sim.operators[i].state.mode != OperatorMode::Standing;
    let (falling_apart, summary) = apart_and_together(&scenario, push_to_fall, |_| (), falling);
    let fell = summary.operators.iter().filter(|op| op.fell).count();
    let against = summary
        .operators
        .iter()
        .filter(|op| op.worst_obstacle.is_some())
        .count();
    eprintln!("{falling_apart} windows apart falling or down; {fell} of 64 fell, {against} against a cabinet");
    assert!(falling_apart > 0, "nobody fell in a window apart");
    assert!(fell > 32 && against > 0, "too few falls, or none against a cabinet");
}
