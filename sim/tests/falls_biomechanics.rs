//! Falls from standing against the published biomechanics bands of
//! MODEL.md §8 (issue 9), with the full kinetic energy and the soft-tissue
//! floor contact of MODEL.md §2.1, §3.4 and §4:
//!
//! | quantity | band | source |
//! |---|---|---|
//! | hip speed at floor contact | 1.5-4 m/s | real falls 2.1 ± 0.6 m/s (Choi et al. 2015) |
//! | head speed at floor contact | 1-7.5 m/s | dummies 2.0-7.4 m/s (Hajiaghamemar et al. 2015) |
//! | peak hip floor force | 1.5-9 kN | falls onto concrete 4.0 ± 1.7 kN (Lim & Choi 2020) |
//! | peak head floor force | under 25 kN | dummies 3.9-24.5 kN (Hajiaghamemar et al. 2015) |
//!
//! The falls: standing operators pushed forward, backward and sideways, and
//! the standing operators of the JMA-intensity suite at 6.9 on the shipped
//! records. Every fall must also come to rest and be resolved over many
//! steps, not frozen at its first floor contact.

mod common;

use common::operator_helpers::{
    el_centro_files, knet_files, open_floor_scenario, simulation, standing, standing_pair_at_intensity, still,
};
use quakesway_sim::contact::PairKind;
use quakesway_sim::operator::{Body, PlaneState};
use quakesway_sim::runner::{EventKind, FallDirection, NullSink, OperatorSummary, SimOperator, Summary};

const HIP_SPEED_M_S: (f64, f64) = (1.5, 4.0);
const HEAD_SPEED_M_S: (f64, f64) = (1.0, 7.5);
const HIP_FORCE_N: (f64, f64) = (1500.0, 9000.0);
const HEAD_FORCE_MAX_N: f64 = 25_000.0;

fn within(name: &str, what: &str, value: Option<f64>, (lo, hi): (f64, f64)) {
    let v = value.unwrap_or_else(|| panic!("{name}: no {what}"));
    assert!((lo..=hi).contains(&v), "{name}: {what} {v:.3} outside {lo}-{hi}");
}

fn describe(op: &OperatorSummary) -> String {
    format!(
        "{}: fell {:?} at {:?} s, floor at {:?} s, down at {:?} s; impact speed head {:?} hip {:?} m/s; floor force head {:.0} N hip {:.0} N",
        op.name,
        op.fall_direction,
        op.fall_secs,
        op.floor_contact_secs,
        op.down_secs,
        op.head_impact_speed_m_s,
        op.hip_impact_speed_m_s,
        op.peak_floor_impact_n.head.magnitude,
        op.peak_floor_impact_n.hip.magnitude
    )
}

/// Every fallen operator of a run lands inside every band of MODEL.md §8,
/// and comes to rest after its first floor contact.
fn assert_in_bands(label: &str, summary: &Summary) {
    for op in &summary.operators {
        eprintln!("{label}: {}", describe(op));
        let name = format!("{label}, {}", op.name);
        assert!(op.fell, "{name}: did not fall");
        within(&name, "hip impact speed (m/s)", op.hip_impact_speed_m_s, HIP_SPEED_M_S);
        within(
            &name,
            "head impact speed (m/s)",
            op.head_impact_speed_m_s,
            HEAD_SPEED_M_S,
        );
        let hip = op.peak_floor_impact_n.hip;
        within(&name, "peak hip floor force (N)", Some(hip.magnitude), HIP_FORCE_N);
        let head = op.peak_floor_impact_n.head.magnitude;
        assert!(head < HEAD_FORCE_MAX_N, "{name}: peak head floor force {head:.0} N");
        // Resolved: the peak comes after the first floor contact, and the
        // body rests only later.
        let floor = op.floor_contact_secs.expect("floor contact");
        let down = op.down_secs.unwrap_or_else(|| panic!("{name}: never came to rest"));
        let peak = hip.magnitude_secs.expect("peak time");
        assert!(
            peak >= floor && down > peak,
            "{name}: floor {floor} s, peak {peak} s, down {down} s"
        );
        assert!(
            down - floor <= SimOperator::REST_TIMEOUT_SECS + 1e-9,
            "{name}: at rest {} s after the floor contact",
            down - floor
        );
    }
}

/// A push: the body upright with both segments turning at `rate_rad_s`.
fn pushed(rate_rad_s: f64) -> PlaneState {
    PlaneState {
        theta1_rate_rad_s: rate_rad_s,
        theta2_rate_rad_s: rate_rad_s,
        ..PlaneState::default()
    }
}

/// Standing operators 5 m apart on a still floor, each pushed at the start:
/// `(name, heading in degrees, sagittal push, frontal push in rad/s)`.
fn pushed_falls(cases: &[(&str, f64, f64, f64)], dt_secs: f64, duration_secs: f64) -> Summary {
    let operators = cases
        .iter()
        .enumerate()
        .map(|(i, c)| standing(c.0, [3.0 + 5.0 * i as f64, 5.0], c.1, Body::default()))
        .collect();
    let mut scenario = open_floor_scenario([5.0 * cases.len() as f64 + 5.0, 10.0], operators, still());
    scenario.duration_secs = Some(duration_secs);
    scenario.dt_secs = dt_secs;
    let mut sim = simulation(scenario);
    for (i, c) in cases.iter().enumerate() {
        let op = sim.operator_mut(i).unwrap();
        let mut s = op.state.clone();
        s.sagittal = pushed(c.2);
        s.frontal = pushed(c.3);
        op.set_state(s);
    }
    sim.run(&mut NullSink, u64::MAX, |_| true)
}

/// Name, heading (degrees), sagittal and frontal push (rad/s). The balance
/// controller fights the push, and may overcorrect: which way each one
/// falls is the model's answer, but between them they fall every way.
const PUSHES: [(&str, f64, f64, f64); 5] = [
    ("pushed-forward", 0.0, 1.2, 0.0),
    ("pushed-backward", 90.0, -1.2, 0.0),
    ("pushed-left", 180.0, 0.0, 1.2),
    ("pushed-right", 270.0, 0.0, -1.2),
    ("pushed-forward-left", 45.0, 0.9, 0.9),
];

#[test]
fn pushed_falls_forward_backward_and_sideways_land_inside_the_bands() {
    let summary = pushed_falls(&PUSHES, 1e-4, 6.0);
    assert_in_bands("pushed", &summary);
    for direction in [
        FallDirection::Forward,
        FallDirection::Backward,
        FallDirection::Left,
        FallDirection::Right,
    ] {
        assert!(
            summary.operators.iter().any(|op| op.fall_direction == Some(direction)),
            "no fall {direction:?}"
        );
    }
}

#[test]
fn falls_at_jma_6_9_on_knet_aom003_land_inside_the_bands() {
    assert_in_bands(
        "K-NET AOM003 at JMA 6.9",
        &standing_pair_at_intensity(knet_files(), 6.9),
    );
}

#[test]
fn falls_at_jma_6_9_on_el_centro_land_inside_the_bands() {
    assert_in_bands(
        "El Centro at JMA 6.9",
        &standing_pair_at_intensity(el_centro_files(), 6.9),
    );
}

/// Whether `op`'s fall struck another body or an obstacle between the fall
/// and the first floor contact: then what it landed on first broke the fall,
/// and its floor impact speeds are not those of a fall from standing.
fn broken_fall(summary: &Summary, op: &OperatorSummary) -> bool {
    let (Some(fell), Some(floor)) = (op.fall_secs, op.floor_contact_secs) else {
        return false;
    };
    summary.events.iter().any(|e| match &e.kind {
        EventKind::ContactStarted {
            pair, other_operator, ..
        } => {
            *pair != PairKind::BodyFloor
                && (e.operator == op.name || other_operator.as_deref() == Some(op.name.as_str()))
                && (fell..=floor).contains(&e.secs)
        }
        _ => false,
    })
}

/// The shipped scenarios with falls: every fallen operator that lands does
/// so inside the bands (one of the evacuation's six lands on his head and
/// shoulders only, and never touches the floor with his hip), unless another
/// body or an obstacle broke the fall. In the evacuation's pile-up those
/// hang on rounding: at the fixed step halved (5e-5 s), the balance-of-plant
/// operator, struck by another on the way down, lands on his hip at 1.43
/// m/s, below the band; with step control the safety systems operator does
/// at 1.47 m/s.
#[test]
fn the_shipped_scenarios_falls_land_inside_the_bands() {
    for file in ["control-room-evacuation.ron", "console-impact.ron"] {
        let summary = common::contact_helpers::run(common::contact_helpers::resolved(file));
        let mut landed = 0;
        for op in summary.operators.iter().filter(|o| o.fell) {
            eprintln!("{file}: {}", describe(op));
            let name = format!("{file}, {}", op.name);
            if op.floor_contact_secs.is_none() {
                continue;
            }
            landed += 1;
            if broken_fall(&summary, op) {
                assert!(op.down_secs.is_some(), "{name}: never came to rest");
                continue;
            }
            if let Some(v) = op.hip_impact_speed_m_s {
                within(&name, "hip impact speed (m/s)", Some(v), HIP_SPEED_M_S);
                let hip = op.peak_floor_impact_n.hip.magnitude;
                within(&name, "peak hip floor force (N)", Some(hip), HIP_FORCE_N);
            }
            if let Some(v) = op.head_impact_speed_m_s {
                within(&name, "head impact speed (m/s)", Some(v), HEAD_SPEED_M_S);
                let head = op.peak_floor_impact_n.head.magnitude;
                assert!(head < HEAD_FORCE_MAX_N, "{name}: peak head floor force {head:.0} N");
            }
            assert!(op.down_secs.is_some(), "{name}: never came to rest");
        }
        assert!(landed > 0, "{file}: nobody landed");
    }
}

/// Step halving (MODEL.md §6): the landing is a resolved contact, so its
/// impact speeds and floor forces, and the HIC15 of the head's blow, hardly
/// move when the step is halved.
#[test]
fn falls_and_their_injury_figures_converge_when_the_step_is_halved() {
    // The forward, backward and left pushes.
    let run = |dt_secs: f64| pushed_falls(&PUSHES[..3], dt_secs, 2.0);
    let (coarse, fine) = (run(1e-4), run(5e-5));
    for (a, b) in coarse.operators.iter().zip(&fine.operators) {
        let ha = a.injury.head.as_ref().expect("a head impact");
        let hb = b.injury.head.as_ref().expect("a head impact");
        for (what, x, y, tolerance) in [
            (
                "hip impact speed",
                a.hip_impact_speed_m_s.unwrap(),
                b.hip_impact_speed_m_s.unwrap(),
                0.01,
            ),
            (
                "head impact speed",
                a.head_impact_speed_m_s.unwrap(),
                b.head_impact_speed_m_s.unwrap(),
                0.01,
            ),
            (
                "peak hip floor force",
                a.peak_floor_impact_n.hip.magnitude,
                b.peak_floor_impact_n.hip.magnitude,
                0.01,
            ),
            (
                "peak head floor force",
                a.peak_floor_impact_n.head.magnitude,
                b.peak_floor_impact_n.head.magnitude,
                0.01,
            ),
            (
                "peak head acceleration",
                ha.peak_acceleration_g,
                hb.peak_acceleration_g,
                0.01,
            ),
            ("HIC15", ha.hic15, hb.hic15, 0.02),
        ] {
            let d = (x - y).abs() / x.abs().max(y.abs());
            eprintln!(
                "{}: {what} {x:.4} at 1e-4 s, {y:.4} at 5e-5 s ({:.3} %)",
                a.name,
                100.0 * d
            );
            assert!(d < tolerance, "{}: {what} {x} vs {y}", a.name);
        }
    }
}
