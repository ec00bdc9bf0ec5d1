//! Same scenario, same build → same numbers, bit for bit (MODEL.md §6).
//!
//! - Two runs of one scenario (walking, contacts, a fall) give identical
//!   summaries (as JSON text) and identical states at every step.
//! - A crowd large enough for the parallel path gives the same results on a
//!   1-thread and a 2-thread pool.

mod common;

use std::sync::Arc;

use common::operator_helpers::{digest, el_centro_files, record, resolve, state_bits, walker};
use quakesway_sim::runner::{EventKind, Frame, FrameSink, NullSink, Simulation, Summary};
use quakesway_sim::scenario::{
    Furniture, FurnitureKind, Layout, LayoutSource, ResolvedScenario, Scaling, Scenario, bench_workloads,
};

/// Per-step digests of every operator's state and every contact force, and the
/// summary as JSON.
fn run(scenario: &Arc<ResolvedScenario>, threads: Option<usize>) -> (Vec<u64>, String, Summary) {
    run_into(scenario, threads, &mut NullSink)
}

/// [`run`], feeding `sink`.
fn run_into(
    scenario: &Arc<ResolvedScenario>,
    threads: Option<usize>,
    sink: &mut dyn FrameSink,
) -> (Vec<u64>, String, Summary) {
    let mut sim = Simulation::new(scenario.clone()).unwrap();
    if let Some(n) = threads {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
        sim.set_thread_pool(Arc::new(pool));
    }
    let mut digests = Vec::new();
    let fingerprint = |sim: &Simulation| {
        let states = sim.operators().iter().flat_map(|op| state_bits(&op.state));
        let forces = sim
            .contact_forces()
            .applied_n
            .iter()
            .flatten()
            .flat_map(|f| [f.x, f.y, f.z].map(f64::to_bits));
        digest(states.chain(forces))
    };
    digests.push(fingerprint(&sim));
    let summary = sim.run(sink, 1, |sim| {
        digests.push(fingerprint(sim));
        true
    });
    (digests, serde_json::to_string(&summary).unwrap(), summary)
}

/// Runs `scenario` on a 1-thread and a 2-thread pool, checks that every step
/// and the summary are the same, and returns the summary and the step count.
fn same_on_one_and_two_threads(scenario: Scenario) -> (Summary, usize) {
    let scenario = Arc::new(resolve(scenario));
    let (d1, json1, summary) = run(&scenario, Some(1));
    let (d2, json2, _) = run(&scenario, Some(2));
    if let Some(step) = first_difference(&d1, &d2) {
        panic!("1 and 2 threads differ from step {step} on");
    }
    assert_eq!(json1, json2, "summaries differ between 1 and 2 threads");
    (summary, d1.len())
}

fn first_difference(a: &[u64], b: &[u64]) -> Option<usize> {
    a.iter()
        .zip(b)
        .position(|(x, y)| x != y)
        .or((a.len() != b.len()).then_some(a.len().min(b.len())))
}

#[test]
fn the_same_scenario_twice_gives_identical_results() {
    let mut layout = Layout::open_floor([10.0, 10.0]);
    layout.furniture.push(Furniture {
        name: "desk-1".into(),
        kind: FurnitureKind::Desk,
        centre_m: [5.0, 7.0],
        size_m: [1.6, 0.8, 0.72],
        yaw_deg: 15.0,
    });
    let operators = vec![
        walker("a", [2.0, 5.0], [8.0, 5.0], 0.8),
        walker("b", [8.0, 5.1], [2.0, 5.1], 0.6),
        walker("c", [3.0, 8.5], [7.0, 6.5], 0.5),
    ];
    let mut motion = record(el_centro_files(), Scaling::JmaIntensity(5.8));
    motion.window_secs = Some([0.0, 14.0]);
    let scenario = Arc::new(resolve(Scenario::new(LayoutSource::Inline(layout), operators, motion)));
    let (d1, json1, summary) = run(&scenario, None);
    let (d2, json2, _) = run(&scenario, None);
    if let Some(step) = first_difference(&d1, &d2) {
        panic!("the two runs differ from step {step} on");
    }
    assert_eq!(json1, json2, "summaries differ");
    // The run exercised walking and contacts, or the comparison means little.
    let kinds: Vec<&str> = summary.events.iter().map(|e| e.kind.name()).collect();
    eprintln!("{} steps; events: {kinds:?}", d1.len());
    assert!(kinds.contains(&"walking-started"));
    assert!(
        summary
            .events
            .iter()
            .any(|e| matches!(e.kind, EventKind::ContactStarted { .. }))
    );
}

/// The parallel path runs from `PARALLEL_MIN_OPERATORS` operators on, on a
/// pool of more than one thread; a 1-thread pool takes the serial path. So
/// this compares the serial and the parallel path as well.
#[test]
fn a_crowd_gives_identical_results_on_one_and_two_threads() {
    crowd_on_one_and_two_threads(None);
}

/// Step control (docs/step-control.md) chooses each operator's step from the
/// state alone, so it too is the same on any thread count.
#[test]
fn a_crowd_under_step_control_gives_identical_results_on_one_and_two_threads() {
    let summary = crowd_on_one_and_two_threads(Some(Scenario::RECOMMENDED_COARSE_DT_SECS));
    // Some operators took coarse steps, or this was the fixed step again.
    let fixed_work = summary.steps * summary.operators.len() as u64;
    eprintln!(
        "operator-steps: {} of the fixed step's {fixed_work}",
        summary.operator_steps
    );
    assert!(summary.operator_steps < fixed_work);
}

/// The benchmark's crowd among desks and walls: the neighbour lists are made,
/// the contacts found and the steps chosen in parallel, operator by
/// operator, obstacles included, and all of it is the same on one thread.
#[test]
fn a_crowd_among_desks_under_step_control_gives_identical_results_on_one_and_two_threads() {
    let mut scenario = bench_workloads::crowd(144, 30_000);
    scenario.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
    let (summary, _) = same_on_one_and_two_threads(scenario);
    let obstacle_contacts = summary
        .events
        .iter()
        .filter(|e| matches!(&e.kind, EventKind::ContactStarted { obstacle: Some(_), .. }))
        .count();
    eprintln!("{obstacle_contacts} contacts with furniture started");
    assert!(
        obstacle_contacts > 0,
        "nobody touched a desk: the obstacle path did not run"
    );
}

/// Takes every step's frame, and counts them.
struct EveryStep(usize);

impl FrameSink for EveryStep {
    fn frame(&mut self, _frame: &Frame) {
        self.0 += 1;
    }
    fn every_step(&self) -> bool {
        true
    }
}

/// On more than one thread, a window start's search and the advance of the
/// operators that take the whole window are one pass over the pool when no
/// frame is due, and two when a sink wants this step's state between them
/// (docs/step-control.md): the numbers are the same either way.
#[test]
fn a_crowd_gives_identical_results_whether_or_not_a_sink_takes_every_step() {
    let mut scenario = bench_workloads::crowd(144, 30_000);
    scenario.coarse_dt_secs = Some(Scenario::RECOMMENDED_COARSE_DT_SECS);
    let scenario = Arc::new(resolve(scenario));
    let (without, json_without, summary) = run(&scenario, Some(2));
    let mut sink = EveryStep(0);
    let (with, json_with, _) = run_into(&scenario, Some(2), &mut sink);
    if let Some(step) = first_difference(&without, &with) {
        panic!("with and without every step's frame differ from step {step} on");
    }
    assert_eq!(json_without, json_with, "summaries differ");
    // Every call of `step` made a frame (a digest follows each but the
    // last), and there were more calls than windows: some windows had
    // operators at the contact step, so both kinds of window were compared.
    assert_eq!(sink.0, with.len());
    let windows = (summary.duration_secs / Scenario::RECOMMENDED_COARSE_DT_SECS).round() as usize;
    eprintln!("{} calls of step over {windows} windows", sink.0);
    assert!(sink.0 > windows + 1);
}

fn crowd_on_one_and_two_threads(coarse_dt_secs: Option<f64>) -> Summary {
    // A square of operators 0.33 m apart (hips touch at 0.32 m), walking
    // towards the middle on a strongly shaking floor.
    let side = (Simulation::PARALLEL_MIN_OPERATORS as f64).sqrt().ceil() as usize;
    let mut operators = Vec::new();
    let middle = 2.0 + 0.33 * (side as f64 - 1.0) / 2.0;
    for i in 0..side {
        for j in 0..side {
            let start = [2.0 + 0.33 * i as f64, 2.0 + 0.33 * j as f64];
            let goal = start.map(|x| middle + 0.1 * (x - middle));
            operators.push(walker(
                &format!("op-{i}-{j}"),
                start,
                goal,
                0.4 + 0.02 * ((i + j) % 5) as f64,
            ));
        }
    }
    assert!(operators.len() >= Simulation::PARALLEL_MIN_OPERATORS);
    let mut motion = record(el_centro_files(), Scaling::JmaIntensity(6.0));
    motion.window_secs = Some([0.0, 2.0]);
    let mut scenario = Scenario::new(
        LayoutSource::Inline(Layout::open_floor([12.0, 12.0])),
        operators,
        motion,
    );
    scenario.coarse_dt_secs = coarse_dt_secs;
    let (summary, steps) = same_on_one_and_two_threads(scenario);
    let contacts = summary
        .events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::ContactStarted { .. }))
        .count();
    let walking = summary
        .operators
        .iter()
        .filter(|o| o.walking_started_secs.is_some())
        .count();
    eprintln!(
        "{} operators, {} steps, {contacts} contacts started, {walking} walking from {:?} s",
        summary.operators.len(),
        steps,
        summary.ground_motion.walk_trigger_secs
    );
    assert!(walking > 0, "nobody walked");
    assert!(contacts > 0, "the crowd never touched: the contact path did not run");
    summary
}
