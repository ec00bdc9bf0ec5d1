//! The paper's Case A and Case B (issue 3, MODEL.md §7), run as tests with
//! bands: when the contact comes, which parts touch first, and model 1's
//! peak forward-backward forces against the paper's within a factor 1.5.

mod common;

use common::contact_helpers::{Recorder, run_recorded, variant};
use glam::DVec2;
use quakesway_sim::contact::PairKind;
use quakesway_sim::operator::{ContactFormulation, ParticleKind};
use quakesway_sim::runner::{Event, EventKind, Summary};

const PAPER_A_HIP_N: f64 = 1296.0;
const PAPER_A_HEAD_N: f64 = 1672.0;
const PAPER_B_HIP_N: f64 = 222.0;
const PAPER_B_HEAD_N: f64 = 383.0;

fn within_factor(value: f64, target: f64, factor: f64) -> bool {
    value >= target / factor && value <= target * factor
}

fn case(file: &str, formulation: ContactFormulation) -> (Summary, Recorder) {
    run_recorded(variant(file, 1e-4, formulation))
}

/// Body-body contact events: (time, started?, the two particles).
fn body_contacts(summary: &Summary) -> Vec<(f64, bool, ParticleKind, ParticleKind)> {
    summary
        .events
        .iter()
        .filter_map(|e: &Event| match &e.kind {
            EventKind::ContactStarted {
                pair: PairKind::BodyBody,
                particle,
                other_particle: Some(other),
                ..
            } => Some((e.secs, true, *particle, *other)),
            EventKind::ContactEnded {
                pair: PairKind::BodyBody,
                particle,
                other_particle: Some(other),
                ..
            } => Some((e.secs, false, *particle, *other)),
            _ => None,
        })
        .collect()
}

fn check_case_a(formulation: ContactFormulation) -> f64 {
    let (summary, _) = case("case-a.ron", formulation);
    let m1 = &summary.operators[0];
    assert_eq!(m1.name, "model-1");
    let label = format!("Case A {formulation:?}");
    for op in &summary.operators {
        let t = op.first_contact_secs.expect("Case A has a contact");
        assert!((t - 38.3).abs() <= 1.5, "{label}: {} first contact at {t} s", op.name);
        assert!(!op.fell, "{label}: {} fell", op.name);
    }
    let contacts = body_contacts(&summary);
    let first_hips = contacts
        .iter()
        .find(|c| c.1 && c.2 == ParticleKind::Hip && c.3 == ParticleKind::Hip)
        .expect("the hips touch")
        .0;
    let head_events: Vec<_> = contacts
        .iter()
        .filter(|c| c.2 == ParticleKind::Head || c.3 == ParticleKind::Head)
        .collect();
    for c in &head_events {
        assert!(
            c.0 > first_hips,
            "{label}: a head contact at {} s before the hips at {first_hips} s",
            c.0
        );
    }
    let first_heads = contacts
        .iter()
        .find(|c| c.1 && c.2 == ParticleKind::Head && c.3 == ParticleKind::Head)
        .map(|c| c.0);
    if formulation == ContactFormulation::Paper {
        assert!(first_heads.is_some(), "{label}: the heads must touch");
    }
    let hip = &m1.peak_contact_force_n.hip;
    let head = &m1.peak_contact_force_n.head;
    eprintln!(
        "{label}: contact at {:.3} s (paper 38.3 s), hips {first_hips:.3} s, heads {}; model-1 fb hip {:.0} N (paper \
         {PAPER_A_HIP_N}), head {:.0} N (paper {PAPER_A_HEAD_N}); hip lr {:.0} N, head lr {:.0} N",
        m1.first_contact_secs.unwrap(),
        first_heads.map_or("never".to_owned(), |t| format!("{t:.3} s")),
        hip.fb,
        head.fb,
        hip.lr,
        head.lr
    );
    assert!(
        within_factor(hip.fb, PAPER_A_HIP_N, 1.5),
        "{label}: model-1 hip fb {} N",
        hip.fb
    );
    if formulation == ContactFormulation::Paper {
        assert!(
            within_factor(head.fb, PAPER_A_HEAD_N, 1.5),
            "{label}: model-1 head fb {} N",
            head.fb
        );
    }
    // Model 1 walks into model 2's side: forward-backward is the larger component.
    assert!(hip.fb > hip.lr, "{label}: model-1 hip fb {} vs lr {}", hip.fb, hip.lr);
    assert!(
        hip.fb.max(head.fb) > hip.lr.max(head.lr),
        "{label}: model-1's largest force is not forward-backward"
    );
    hip.fb
}

fn check_case_b(formulation: ContactFormulation) -> f64 {
    let (summary, recorder) = case("case-b.ron", formulation);
    let label = format!("Case B {formulation:?}");
    let m1 = &summary.operators[0];
    assert_eq!(
        (m1.name.as_str(), summary.operators[1].name.as_str()),
        ("model-1", "model-2")
    );
    let contacts = body_contacts(&summary);
    assert!(!contacts.is_empty(), "{label}: no contact");
    let start = contacts.iter().find(|c| c.1).unwrap().0;
    let end = contacts.iter().rev().find(|c| !c.1).unwrap().0;
    for c in &contacts {
        assert!((35.0..=46.0).contains(&c.0), "{label}: a contact event at {} s", c.0);
    }
    // Model 2 overtakes: behind model 1 along the route just before the
    // contact, ahead just after.
    let route = (DVec2::new(21.0, 21.0) - DVec2::new(0.85, 0.8)).normalize();
    let lead = |t: f64, before: bool| {
        let frame = if before {
            recorder.cops.iter().rev().find(|f| f.0 <= t)
        } else {
            recorder.cops.iter().find(|f| f.0 >= t)
        };
        let (_, cops) = frame.expect("a frame");
        (cops[1] - cops[0]).dot(route)
    };
    let (lead_before, lead_after) = (lead(start, true), lead(end, false));
    let hip = &m1.peak_contact_force_n.hip;
    let head = &m1.peak_contact_force_n.head;
    eprintln!(
        "{label}: contact {start:.3}-{end:.3} s (paper ~37-44 s); model-2 leads model-1 by {lead_before:+.3} m \
         before, {lead_after:+.3} m after; model-1 fb hip {:.0} N (paper {PAPER_B_HIP_N}), head {:.1} N against the \
         paper's {PAPER_B_HEAD_N} N ({:.1} % of it)",
        hip.fb,
        head.fb,
        head.fb / PAPER_B_HEAD_N * 100.0
    );
    assert!(
        lead_before < 0.0,
        "{label}: model 2 must be behind before the contact ({lead_before})"
    );
    assert!(
        lead_after > 0.0,
        "{label}: model 2 must be ahead after the contact ({lead_after})"
    );
    assert!(
        within_factor(hip.fb, PAPER_B_HIP_N, 1.5),
        "{label}: model-1 hip fb {} N",
        hip.fb
    );
    hip.fb
}

#[test]
fn paper_case_a_and_b_with_virtual_work() {
    let a = check_case_a(ContactFormulation::VirtualWork);
    let b = check_case_b(ContactFormulation::VirtualWork);
    assert!(a > b, "Case A's hip peak {a} N must exceed Case B's {b} N");
}

#[test]
fn paper_case_a_and_b_with_the_paper_terms() {
    let a = check_case_a(ContactFormulation::Paper);
    let b = check_case_b(ContactFormulation::Paper);
    assert!(a > b, "Case A's hip peak {a} N must exceed Case B's {b} N");
}
