//! Halving the time step (MODEL.md §6, issue 2): a standing operator under
//! unscaled El Centro (`scenarios/standing-el-centro.ron`) has a peak head
//! displacement that changes by under 2 % from dt = 1e-4 s to 5e-5 s.

mod common;

use std::path::Path;
use std::sync::Arc;

use common::operator_helpers::scenarios_dir;
use quakesway_sim::runner::{NullSink, OperatorSummary, Simulation};
use quakesway_sim::scenario::{DocumentFormat, ResolvedScenario, Scenario, parse_document, read_text};

fn run_at(path: &Path, dt_secs: f64) -> OperatorSummary {
    let text = read_text(path).unwrap();
    let mut scenario: Scenario = parse_document(&text, DocumentFormat::of_path(path), path).unwrap();
    scenario.dt_secs = dt_secs;
    let resolved = ResolvedScenario::resolve(scenario, path).unwrap();
    assert_eq!(resolved.operators.len(), 1);
    let mut sim = Simulation::new(Arc::new(resolved)).unwrap();
    let summary = sim.run(&mut NullSink, u64::MAX, |_| true);
    assert_eq!(summary.dt_secs, dt_secs);
    summary.operators[0].clone()
}

#[test]
fn halving_dt_changes_the_peak_head_displacement_by_under_2_percent() {
    let path = scenarios_dir().join("standing-el-centro.ron");
    let coarse = run_at(&path, 1e-4);
    let fine = run_at(&path, 5e-5);
    for op in [&coarse, &fine] {
        assert!(!op.fell, "the operator should stand under unscaled El Centro (JMA 5.3)");
    }
    let (a, b) = (coarse.peak_head_displacement_m, fine.peak_head_displacement_m);
    let change = (a - b).abs() / b;
    eprintln!(
        "peak head displacement: dt 1e-4 s {a:.6} m, dt 5e-5 s {b:.6} m, change {:.4} %",
        change * 100.0
    );
    assert!(a > 0.005, "the head barely moved ({a} m): the check would mean nothing");
    assert!(
        change < 0.02,
        "halving dt changed the peak head displacement by {:.2} %",
        change * 100.0
    );
}
