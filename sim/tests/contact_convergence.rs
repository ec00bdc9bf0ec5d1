//! Convergence (issue 3, MODEL.md §6): halving the step changes the peak
//! forward-backward contact forces of the hip and the head, of both
//! operators, in Case A and Case B and in both formulations, by under 2 %.

mod common;

use common::contact_helpers::{rel_diff, run, variant};
use quakesway_sim::operator::ContactFormulation;

fn check(file: &str, formulation: ContactFormulation) {
    let dt = 1e-4;
    let coarse = run(variant(file, dt, formulation));
    let fine = run(variant(file, 0.5 * dt, formulation));
    assert_eq!(fine.steps, 2 * coarse.steps);
    let mut touched = 0;
    for (a, b) in coarse.operators.iter().zip(&fine.operators) {
        for (name, pa, pb) in [
            ("hip", &a.peak_contact_force_n.hip, &b.peak_contact_force_n.hip),
            ("head", &a.peak_contact_force_n.head, &b.peak_contact_force_n.head),
        ] {
            let change = rel_diff(pa.fb, pb.fb);
            eprintln!(
                "{file} {formulation:?} {} {name} fb: {:.2} N at dt {dt}, {:.2} N at dt {}: {:.3} %",
                a.name,
                pa.fb,
                pb.fb,
                0.5 * dt,
                change * 100.0
            );
            // A contact that happens at one step must happen at the other.
            assert_eq!(
                pa.fb > 0.0,
                pb.fb > 0.0,
                "{file} {} {name}: contact at one step only",
                a.name
            );
            assert!(
                change < 0.02,
                "{file} {formulation:?} {} {name} fb: {} vs {}",
                a.name,
                pa.fb,
                pb.fb
            );
            touched += usize::from(pa.fb > 0.0);
        }
        // The contact starts at the same moment, to within a few steps.
        let (ta, tb) = (a.first_contact_secs.unwrap(), b.first_contact_secs.unwrap());
        assert!((ta - tb).abs() < 0.01, "{file}: first contact {ta} vs {tb}");
    }
    assert!(touched >= 2, "{file}: nothing to compare");
}

#[test]
fn case_a_peaks_converge_with_virtual_work() {
    check("case-a.ron", ContactFormulation::VirtualWork);
}

#[test]
fn case_a_peaks_converge_with_the_paper_terms() {
    check("case-a.ron", ContactFormulation::Paper);
}

#[test]
fn case_b_peaks_converge_with_virtual_work() {
    check("case-b.ron", ContactFormulation::VirtualWork);
}

#[test]
fn case_b_peaks_converge_with_the_paper_terms() {
    check("case-b.ron", ContactFormulation::Paper);
}
