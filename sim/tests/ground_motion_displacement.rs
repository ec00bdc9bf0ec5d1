//! Floor displacement by baseline-corrected double integration: an analytic
//! sinusoid is recovered, baseline offsets do not drift, the floor ends where
//! it started.

use std::f64::consts::PI;
use std::path::Path;

use glam::DVec3;
use quakesway_sim::ground_motion::{GroundDisplacement, GroundMotion, load_record};

const A_M: f64 = 0.10;
const T_SECS: f64 = 40.0;
const OMEGA: f64 = 2.0 * PI * 0.5;
const DT: f64 = 0.01;

/// `d(t) = A sin²(πt/T) sin(ωt)`: starts and ends at rest, so no correction is needed.
fn analytic_displacement(t: f64) -> f64 {
    A_M * (PI * t / T_SECS).sin().powi(2) * (OMEGA * t).sin()
}

/// Its second derivative.
fn analytic_acceleration(t: f64) -> f64 {
    let k = 2.0 * PI / T_SECS;
    let w = 0.5 * (1.0 - (k * t).cos());
    let w1 = 0.5 * k * (k * t).sin();
    let w2 = 0.5 * k * k * (k * t).cos();
    let (s, c) = (OMEGA * t).sin_cos();
    A_M * (w2 * s + 2.0 * w1 * OMEGA * c - w * OMEGA * OMEGA * s)
}

fn sinusoid_record(baseline_offset_m_s2: f64) -> GroundMotion {
    let n = (T_SECS / DT).round() as usize + 1;
    let x: Vec<f64> = (0..n)
        .map(|i| analytic_acceleration(i as f64 * DT) + baseline_offset_m_s2)
        .collect();
    let y: Vec<f64> = x.iter().map(|a| -0.5 * a).collect();
    GroundMotion {
        dt_secs: DT,
        components_m_s2: [x, y, vec![]],
        source: "analytic sinusoid".to_owned(),
    }
}

fn max_error_m(d: &GroundDisplacement, scale: f64) -> f64 {
    (0..d.len_samples())
        .map(|i| {
            let t = i as f64 * DT;
            (d.components_m[0][i] - scale * analytic_displacement(t.min(T_SECS))).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn an_analytic_sinusoid_is_recovered() {
    let d = GroundDisplacement::of(&sinusoid_record(0.0));
    assert_eq!(d.dt_secs, DT);
    let err = max_error_m(&d, 1.0);
    assert!(err < 0.01 * A_M, "max error {err} m against amplitude {A_M} m");
    // The second component is the first scaled by -0.5: the method is linear.
    for i in 0..d.len_samples() {
        assert!((d.components_m[1][i] + 0.5 * d.components_m[0][i]).abs() < 1e-12);
    }
    // A still component stays still.
    assert!(d.components_m[2].iter().all(|z| *z == 0.0));
}

#[test]
fn a_baseline_offset_does_not_drift() {
    // 1 cm/s² of offset would integrate to 8 m over 40 s.
    let offset = 0.01;
    let d = GroundDisplacement::of(&sinusoid_record(offset));
    let err = max_error_m(&d, 1.0);
    assert!(err < 0.01 * A_M, "max error {err} m with a {offset} m/s² offset");
}

#[test]
fn the_floor_starts_and_ends_where_it_stood_and_is_still_outside_the_record() {
    let d = GroundDisplacement::of(&sinusoid_record(0.003));
    for c in &d.components_m {
        assert_eq!(c[0], 0.0);
        assert!(c.last().unwrap().abs() < 1e-12);
    }
    assert_eq!(d.at(-1.0), DVec3::ZERO);
    assert_eq!(d.at(f64::NAN), DVec3::ZERO);
    assert!(d.at(T_SECS + 100.0).length() < 1e-12);
    assert!(d.at(f64::INFINITY).length() < 1e-12);
    // Linear interpolation between samples.
    let (i, frac) = (1234, 0.25);
    let expected = d.components_m[0][i] + frac * (d.components_m[0][i + 1] - d.components_m[0][i]);
    assert!((d.at((i as f64 + frac) * DT).x - expected).abs() < 1e-12);
}

#[test]
fn an_empty_record_never_moves() {
    let still = GroundMotion {
        dt_secs: 0.01,
        components_m_s2: [vec![], vec![], vec![]],
        source: "still".to_owned(),
    };
    let d = GroundDisplacement::of(&still);
    assert_eq!(d.at(1.0), DVec3::ZERO);
    assert_eq!(d.peak_horizontal_m(), 0.0);
}

#[test]
fn el_centro_moves_a_plausible_distance_and_returns() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/ground-motions/peer-elcentro-1940");
    let paths = ["180-hor1", "270-hor2", "-UP"].map(|n| dir.join(format!("RSN6_IMPVALL.I_I-ELC{n}.AT2")));
    let motion = load_record(&paths, None).unwrap();
    let d = GroundDisplacement::of(&motion);
    // Processed El Centro 1940 records peak at some tens of centimetres.
    let peak = d.peak_horizontal_m();
    assert!((0.05..1.0).contains(&peak), "peak horizontal displacement {peak} m");
    let end = d.at(motion.duration_secs() + 1.0);
    assert!(end.length() < 1e-9, "ends at {end} m");
}
