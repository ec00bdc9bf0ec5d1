//! Walking operators in a simulation (MODEL.md §3.2, issue 2).
//!
//! - The trigger is the first record *sample* whose triaxial composite
//!   reaches the threshold; an operator sets off at the first step at or after
//!   trigger + reaction delay, with a `walking-started` event at that time.
//! - The heading turns towards the route at no more than the body's turn rate.
//! - The operator stops at the goal: a `reached-goal` event, the CoP within
//!   `GOAL_TOLERANCE_M`, standing from then on.
//! - Blocked by furniture, the reference waits: it never leads the CoP along
//!   the route by more than `s_max` (plus one step of walking).

mod common;

use std::f64::consts::PI;

use common::operator_helpers::{el_centro_files, record, resolve, scratch_dir, simulation, walker, write_csv};
use glam::DVec2;
use quakesway_sim::operator::OperatorMode;
use quakesway_sim::runner::{EventKind, NullSink, SimOperator, Simulation, Summary};
use quakesway_sim::scenario::{
    Furniture, FurnitureKind, GroundMotionSpec, Layout, LayoutSource, OperatorSpec, Scaling, Scenario,
};

/// A 100 Hz record: still, then at 1.00 s a sample whose composite is 59.1 gal
/// (36, 36, 30), at 1.01 s one of 60.6 gal (41, 40, 20: every component below
/// 60), then still again. The interpolated floor crosses 60 gal between the
/// two samples; the trigger is the sample at 1.01 s.
fn trigger_record(name: &str) -> GroundMotionSpec {
    let mut rows = vec![[0.0; 3]; 100];
    rows.push([36.0, 36.0, 30.0]);
    rows.push([41.0, 40.0, 20.0]);
    rows.extend(vec![[0.0; 3]; 200]);
    let file = write_csv(&scratch_dir(name), "trigger.csv", 0.01, &rows);
    record(vec![file], Scaling::None)
}

/// The first step (start time `k dt`) at or after `due`.
fn first_step_at_or_after(due: f64, dt: f64) -> f64 {
    let mut k = (due / dt).floor() as u64;
    while (k as f64) * dt < due {
        k += 1;
    }
    while k > 0 && ((k - 1) as f64) * dt >= due {
        k -= 1;
    }
    k as f64 * dt
}

/// Runs to the end, keeping every operator's state after every step.
fn run_recording(mut sim: Simulation) -> (Vec<Vec<SimOperator>>, Summary) {
    let mut states = vec![sim.operators().to_vec()];
    while !sim.is_finished() {
        sim.step(&mut NullSink);
        states.push(sim.operators().to_vec());
    }
    let summary = sim.run(&mut NullSink, u64::MAX, |_| true);
    (states, summary)
}

#[test]
fn the_trigger_is_the_first_sample_whose_composite_reaches_the_threshold() {
    let scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([10.0, 10.0])),
        vec![walker("a", [2.0, 5.0], [6.0, 5.0], 0.5)],
        trigger_record("trigger_sample"),
    );
    let resolved = resolve(scenario);
    let trigger = resolved.walk_trigger_secs.expect("the record reaches 60 gal");
    assert!(
        (trigger - 1.01).abs() < 1e-12,
        "trigger at {trigger} s, not at the 1.01 s sample"
    );

    // On a real record: computed here from the samples, in floor axes.
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([10.0, 10.0])),
        vec![walker("a", [2.0, 5.0], [6.0, 5.0], 0.5)],
        record(el_centro_files(), Scaling::None),
    );
    scenario.ground_motion.axis_rotation_deg = 30.0;
    for threshold in [20.0, 60.0, 150.0] {
        scenario.walk_threshold_gal = threshold;
        let resolved = resolve(scenario.clone());
        let gm = &resolved.ground_motion;
        let [x, y, z] = &gm.components_m_s2;
        let at = |c: &Vec<f64>, i: usize| c.get(i).copied().unwrap_or(0.0);
        let first = (0..gm.len_samples())
            .find(|&i| (at(x, i).powi(2) + at(y, i).powi(2) + at(z, i).powi(2)).sqrt() * 100.0 >= threshold)
            .map(|i| i as f64 * gm.dt_secs);
        eprintln!("El Centro: composite first reaches {threshold} gal at {first:?} s");
        assert_eq!(resolved.walk_trigger_secs, first, "threshold {threshold} gal");
    }
}

#[test]
fn walking_starts_at_the_first_step_at_or_after_trigger_plus_delay() {
    let delays = [0.0, 1.5, 0.23456];
    let operators: Vec<OperatorSpec> = delays
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let mut op = walker(
                &format!("delay-{d}"),
                [1.0, 1.0 + 2.0 * i as f64],
                [5.0, 1.0 + 2.0 * i as f64],
                0.5,
            );
            op.reaction_delay_secs = *d;
            op
        })
        .collect();
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([10.0, 10.0])),
        operators,
        trigger_record("walk_start"),
    );
    scenario.duration_secs = Some(3.5);
    let sim = simulation(scenario);
    let trigger = sim.scenario().walk_trigger_secs.unwrap();
    let dt = sim.scenario().scenario.dt_secs;
    let (states, summary) = run_recording(sim);
    for (i, d) in delays.iter().enumerate() {
        let expected = first_step_at_or_after(trigger + d, dt);
        let op = &summary.operators[i];
        eprintln!(
            "{}: trigger {trigger} s + delay {d} s → walking from {:?} s",
            op.name, op.walking_started_secs
        );
        assert_eq!(op.walking_started_secs, Some(expected), "{}", op.name);
        let events: Vec<_> = summary
            .events
            .iter()
            .filter(|e| e.operator == op.name && e.kind.name() == "walking-started")
            .collect();
        assert_eq!(events.len(), 1);
        assert_eq!(events[0].secs, expected);
        assert!(matches!(events[0].kind, EventKind::WalkingStarted));
        // States: standing with the reference at the start until that step,
        // walking after it.
        let k = (expected / dt).round() as usize;
        for (step, ops) in states.iter().enumerate() {
            let o = &ops[i];
            if step <= k {
                assert_eq!(o.state.mode, OperatorMode::Standing, "{} at step {step}", op.name);
                assert_eq!(o.reference.position_m, DVec2::new(1.0, 1.0 + 2.0 * i as f64));
            } else {
                assert_eq!(o.state.mode, OperatorMode::Walking, "{} at step {step}", op.name);
            }
        }
    }
}

#[test]
fn the_heading_turns_towards_the_route_at_a_bounded_rate() {
    // Start facing +x (or 170°), the route goes +y (or −170°).
    let cases: [(f64, [f64; 2], f64, f64); 3] = [
        (0.0, [5.0, 9.0], 90.0, 90.0),
        (0.0, [5.0, 9.0], 30.0, 90.0),
        (170.0, [1.0, 4.3], 90.0, 190.0),
    ];
    let operators = cases
        .iter()
        .enumerate()
        .map(|(i, (heading, goal, rate, _))| {
            let start = [5.0 + 6.0 * i as f64, 5.0];
            let goal = [goal[0] + 6.0 * i as f64, goal[1]];
            let mut op = walker(&format!("turn-{i}"), start, goal, 0.3);
            op.heading_deg = Some(*heading);
            op.body.max_turn_rate_deg_per_s = *rate;
            op
        })
        .collect();
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([24.0, 12.0])),
        operators,
        trigger_record("heading"),
    );
    scenario.duration_secs = Some(6.0);
    let sim = simulation(scenario);
    let dt = sim.scenario().scenario.dt_secs;
    let (states, _) = run_recording(sim);
    for (i, (heading, _, rate, nominal)) in cases.iter().enumerate() {
        let max_step = rate.to_radians() * dt;
        // The route's direction, unwrapped to the short way round from the start heading.
        let first = &states[0][i];
        let d = first.goal_m() - first.state.cop_m;
        let h0 = heading.to_radians();
        let target = h0 + (d.to_angle() - h0 + PI).rem_euclid(2.0 * PI) - PI;
        assert!(
            (target.to_degrees() - nominal).abs() < 1.0,
            "turn-{i}: route at {}°",
            target.to_degrees()
        );
        let mut reached_at = None;
        for (step, w) in states.windows(2).enumerate() {
            let (a, b) = (w[0][i].state.heading_rad, w[1][i].state.heading_rad);
            assert!(
                (b - a).abs() <= max_step * (1.0 + 1e-9),
                "turn-{i}: turned {} rad in one step",
                b - a
            );
            // Always the short way round, never past the target.
            let (from, to) = (heading.to_radians(), target);
            assert!((b - from) * (to - from) >= -1e-12 && (b - to).abs() <= (from - to).abs() + 1e-12);
            if reached_at.is_none() && (b - target).abs() < 1e-9 {
                reached_at = Some((step + 1) as f64 * dt);
            }
        }
        let reached = reached_at.unwrap_or_else(|| panic!("turn-{i} never faced the route"));
        // The turn begins in the step walking starts (whose end state is the
        // first walking one).
        let start = (states
            .iter()
            .position(|ops| ops[i].state.mode == OperatorMode::Walking)
            .unwrap()
            - 1) as f64
            * dt;
        let turn_deg = (target - heading.to_radians()).abs().to_degrees();
        let least = turn_deg / rate;
        eprintln!(
            "turn-{i}: turned {turn_deg:.0}° at ≤ {rate}°/s in {:.4} s (at least {least:.4} s)",
            reached - start
        );
        assert!(reached - start >= least - 1e-9, "turn-{i}: too fast");
        assert!(
            reached - start <= least + 0.01,
            "turn-{i}: slower than the turn rate allows"
        );
    }
}

#[test]
fn the_operator_stops_at_the_goal_and_stays_standing() {
    let goal = [5.0, 5.0];
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([10.0, 10.0])),
        vec![walker("walker", [2.0, 5.0], goal, 0.5)],
        trigger_record("goal"),
    );
    scenario.duration_secs = Some(14.0);
    let sim = simulation(scenario);
    let dt = sim.scenario().scenario.dt_secs;
    let (states, summary) = run_recording(sim);
    let op = &summary.operators[0];
    let reached = op.reached_goal_secs.expect("reached the goal");
    assert!(!op.fell);
    let events: Vec<_> = summary
        .events
        .iter()
        .filter(|e| e.kind.name() == "reached-goal")
        .collect();
    assert_eq!(events.len(), 1);
    assert_eq!(events[0].secs, reached);
    let k = (reached / dt).round() as usize;
    let goal = DVec2::from(goal);
    let at_arrival = &states[k][0];
    let d = at_arrival.state.cop_m.distance(goal);
    eprintln!("reached the goal at {reached} s, CoP {d:.4} m from it");
    assert!(d < SimOperator::GOAL_TOLERANCE_M);
    assert_eq!(states[k - 1][0].state.mode, OperatorMode::Walking);
    let mut furthest: f64 = 0.0;
    for ops in &states[k..] {
        let o = &ops[0];
        assert_eq!(o.state.mode, OperatorMode::Standing, "walking again after the goal");
        assert_eq!(o.reference.position_m, goal, "the reference stops at the goal");
        furthest = furthest.max(o.state.cop_m.distance(goal));
    }
    // The reference stops dead at the goal (no deceleration ramp, MODEL.md
    // §3.2), so the CoP, still moving at walking speed, overshoots and comes
    // back; it settles at the goal.
    let settled = states[states.len() - 20_000..]
        .iter()
        .map(|ops| ops[0].state.cop_m.distance(goal))
        .fold(0.0, f64::max);
    eprintln!(
        "after arrival the CoP overshoots by up to {furthest:.4} m; over the last 2 s it stays within {settled:.5} m of the goal"
    );
    assert!(settled < 0.01, "the CoP did not settle at the goal ({settled} m off)");
    // Walking speed: the CoP covers the middle metre at about 0.5 m/s.
    let cross = |x: f64| states.iter().position(|ops| ops[0].state.cop_m.x >= x).unwrap() as f64 * dt;
    let speed = 1.0 / (cross(4.0) - cross(3.0));
    eprintln!("CoP speed between x = 3 and 4 m: {speed:.4} m/s");
    assert!((speed - 0.5).abs() < 0.02, "walking speed {speed}");
}

#[test]
fn blocked_by_furniture_the_reference_does_not_run_away() {
    let mut layout = Layout::open_floor([10.0, 10.0]);
    layout.furniture.push(Furniture {
        name: "cabinet".into(),
        kind: FurnitureKind::Cabinet,
        centre_m: [4.5, 5.0],
        size_m: [0.6, 3.0, 2.0],
        yaw_deg: 0.0,
    });
    let mut scenario = Scenario::new(
        LayoutSource::Inline(layout),
        vec![walker("blocked", [2.0, 5.0], [8.0, 5.0], 0.5)],
        trigger_record("blocked"),
    );
    scenario.duration_secs = Some(14.0);
    let resolved = resolve(scenario.clone());
    assert!(
        resolved.warnings.iter().any(|w| w.message.contains("cabinet")),
        "a route through furniture is a warning: {:?}",
        resolved.warnings
    );
    let sim = simulation(scenario);
    let dt = sim.scenario().scenario.dt_secs;
    let s_max = sim.operators()[0].body.sagittal.step_out_m;
    let (states, summary) = run_recording(sim);
    let mut worst_lead: f64 = 0.0;
    let mut waited = 0;
    let mut furthest_cop = f64::NEG_INFINITY;
    for w in states.windows(2) {
        let (before, after) = (&w[0][0], &w[1][0]);
        let lead = after.reference.position_m.x - after.state.cop_m.x;
        worst_lead = worst_lead.max(lead);
        furthest_cop = furthest_cop.max(after.state.cop_m.x);
        // The reference moves only while it leads the (new) CoP by at most s_max.
        let moved = after.reference.position_m != before.reference.position_m;
        let lead_before_moving = before.reference.position_m.x - after.state.cop_m.x;
        if moved {
            assert!(
                lead_before_moving <= s_max,
                "the reference moved while leading by {lead_before_moving} m"
            );
        } else if after.state.mode == OperatorMode::Walking && lead_before_moving > s_max {
            waited += 1;
        }
        // So it is never more than s_max (and one step of walking) ahead of
        // the furthest the CoP has come. Pressed against the cabinet the CoP
        // sways back and forth by a few decimetres, and the lead over the
        // current CoP grows by that sway.
        assert!(
            after.reference.position_m.x <= furthest_cop + s_max + 0.5 * dt + 1e-9,
            "the reference at {} m ran ahead of the CoP's furthest {furthest_cop} m by more than s_max",
            after.reference.position_m.x
        );
    }
    let last = &states.last().unwrap()[0];
    eprintln!(
        "blocked: largest lead {worst_lead:.4} m (s_max {s_max}), CoP at most at x {furthest_cop:.4} m, the reference waited {waited} steps; at the end CoP x {:.3} m, reference x {:.3} m, mode {:?}",
        last.state.cop_m.x, last.reference.position_m.x, last.state.mode
    );
    assert!(
        worst_lead > s_max - 0.01,
        "the reference never got ahead: the check means nothing"
    );
    assert!(waited > 1000, "the reference waited only {waited} steps");
    let op = &summary.operators[0];
    assert_eq!(op.reached_goal_secs, None);
    assert!(last.state.cop_m.x < 4.2, "walked through the cabinet");
    assert!(
        last.reference.position_m.x < 4.2 + s_max,
        "the reference ran past the cabinet"
    );
    assert!(
        summary
            .events
            .iter()
            .any(|e| matches!(&e.kind, EventKind::ContactStarted { obstacle: Some(n), .. } if n == "cabinet")),
        "never touched the cabinet"
    );
}
