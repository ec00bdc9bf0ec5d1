//! Invariants of the record type: sampling, peaks, scaling, rotation, windowing.

use std::f64::consts::FRAC_PI_2;
use std::path::Path;

use glam::DVec3;
use quakesway_sim::ground_motion::{GroundMotion, GroundMotionError, load_record};

fn record(x: Vec<f64>, y: Vec<f64>, z: Vec<f64>) -> GroundMotion {
    GroundMotion {
        dt_secs: 0.01,
        components_m_s2: [x, y, z],
        source: "test".to_owned(),
    }
}

fn elcentro() -> GroundMotion {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/ground-motions/peer-elcentro-1940");
    let paths = ["180-hor1", "270-hor2", "-UP"].map(|n| dir.join(format!("RSN6_IMPVALL.I_I-ELC{n}.AT2")));
    load_record(&paths, None).unwrap()
}

#[test]
fn acceleration_at_interpolates_and_is_zero_outside() {
    let m = record(vec![1.0, 3.0, -1.0], vec![2.0], vec![]);
    assert_eq!(m.acceleration_at(0.0), DVec3::new(1.0, 2.0, 0.0));
    assert!((m.acceleration_at(0.005).x - 2.0).abs() < 1e-12);
    assert!((m.acceleration_at(0.015).x - 1.0).abs() < 1e-12);
    assert!((m.acceleration_at(0.02).x + 1.0).abs() < 1e-12);
    // After the last sample each component ramps to zero over one step, then stays still.
    assert!((m.acceleration_at(0.025).x + 0.5).abs() < 1e-12);
    assert!((m.acceleration_at(0.005).y - 1.0).abs() < 1e-12);
    assert_eq!(m.acceleration_at(0.0301), DVec3::ZERO);
    assert_eq!(m.acceleration_at(0.0101).y, 0.0);
    for t in [
        -0.001,
        -1e300,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        f64::MAX,
    ] {
        assert_eq!(m.acceleration_at(t), DVec3::ZERO, "t = {t}");
    }
    // An invalid record still never panics.
    let bad = GroundMotion {
        dt_secs: 0.0,
        ..m.clone()
    };
    assert_eq!(bad.acceleration_at(1.0), DVec3::ZERO);
    let nan = GroundMotion { dt_secs: f64::NAN, ..m };
    assert_eq!(nan.acceleration_at(1.0), DVec3::ZERO);
}

#[test]
fn peaks_composite_and_trigger_time() {
    let m = record(
        vec![0.3, -0.5, 0.0],
        vec![0.4, 0.0, 0.0, 0.9],
        vec![0.0, 0.0, 0.0, 0.0, -0.2],
    );
    assert_eq!(m.pga_m_s2(), [0.5, 0.9, 0.2]);
    assert!((m.composite_peak_m_s2() - 0.9).abs() < 1e-15);
    assert!((m.composite_peak_time_secs() - 0.03).abs() < 1e-15);
    assert_eq!(m.composite_at_sample(0), 0.5);
    assert_eq!(m.first_time_composite_reaches(0.5), Some(0.0));
    assert_eq!(m.first_time_composite_reaches(0.6), Some(0.03));
    assert_eq!(m.first_time_composite_reaches(1.0), None);
    assert_eq!(m.first_time_composite_reaches(f64::NAN), None);
    assert_eq!(m.len_samples(), 5);
    assert!((m.duration_secs() - 0.05).abs() < 1e-15);
}

#[test]
fn scaling_is_exact() {
    let m = elcentro();
    let s = m.scaled(2.5);
    for axis in 0..3 {
        for (a, b) in s.components_m_s2[axis].iter().zip(&m.components_m_s2[axis]) {
            assert_eq!(*a, b * 2.5);
        }
    }
    let target = 3.0;
    let p = m.scaled_to_pga(target).unwrap();
    let peak = p.pga_m_s2().into_iter().fold(0.0, f64::max);
    assert!((peak - target).abs() < 1e-12, "{peak}");
    // The 180° (north) component has the largest peak and is the one scaled to the target.
    assert!((p.pga_m_s2()[1] - target).abs() < 1e-12);

    let still = record(vec![0.0; 10], vec![], vec![]);
    assert!(matches!(
        still.scaled_to_pga(1.0),
        Err(GroundMotionError::CannotScale { .. })
    ));
    assert!(matches!(
        m.scaled_to_pga(f64::NAN),
        Err(GroundMotionError::CannotScale { .. })
    ));
    assert!(matches!(
        m.scaled_to_pga(-1.0),
        Err(GroundMotionError::CannotScale { .. })
    ));
    let err = still.scaled_to_pga(1.0).unwrap_err().to_string();
    assert!(err.ends_with("test"), "{err}");
}

#[test]
fn rotation_by_90_degrees_maps_axes() {
    let m = elcentro();
    // Floor +x points north: a_x = a_N, a_y = -a_E.
    let r = m.rotated_onto_floor(FRAC_PI_2);
    let n = m.components_m_s2[1].len();
    assert_eq!(r.components_m_s2[0].len(), n);
    for i in [0, 1000, 3000, 5345] {
        assert!((r.components_m_s2[0][i] - m.components_m_s2[1][i]).abs() < 1e-12);
        assert!((r.components_m_s2[1][i] + m.components_m_s2[0][i]).abs() < 1e-12);
    }
    // Past the end of the shorter east component, y carries only the (zero) east value.
    assert!(r.components_m_s2[1][5360].abs() < 1e-12);
    assert_eq!(r.components_m_s2[2], m.components_m_s2[2]);
    // Rotating back recovers the record.
    let back = r.rotated_onto_floor(-FRAC_PI_2);
    for i in [10, 2222, 5000] {
        assert!((back.components_m_s2[0][i] - m.components_m_s2[0][i]).abs() < 1e-12);
        assert!((back.components_m_s2[1][i] - m.components_m_s2[1][i]).abs() < 1e-12);
    }
}

#[test]
fn rotation_preserves_the_composite() {
    let m = elcentro();
    for angle in [0.3, 1.0, 2.5, -4.0] {
        let r = m.rotated_onto_floor(angle);
        for i in (0..m.len_samples()).step_by(97) {
            assert!((r.composite_at_sample(i) - m.composite_at_sample(i)).abs() < 1e-12);
        }
        assert!((r.composite_peak_m_s2() - m.composite_peak_m_s2()).abs() < 1e-12);
        // The JMA intensity uses the vector sum, so it does not depend on orientation.
        assert!((r.jma_intensity().raw - m.jma_intensity().raw).abs() < 1e-9);
    }
}

#[test]
fn windowing_selects_and_reorigins() {
    let m = record(
        (0..100).map(f64::from).collect(),
        (0..50).map(f64::from).collect(),
        vec![],
    );
    let w = m.windowed(0.2, 0.6);
    assert_eq!(w.components_m_s2[0], (20..=60).map(f64::from).collect::<Vec<_>>());
    assert_eq!(w.components_m_s2[1], (20..50).map(f64::from).collect::<Vec<_>>());
    assert!(w.components_m_s2[2].is_empty());
    assert_eq!(w.acceleration_at(0.0).x, 20.0);
    assert!((w.acceleration_at(0.1).x - 30.0).abs() < 1e-9);
    // Not on the grid: the first sample at or after the start becomes t = 0.
    assert_eq!(m.windowed(0.205, 0.3).components_m_s2[0][0], 21.0);
    // Before 0 counts as 0; degenerate windows are empty, never a panic.
    assert_eq!(m.windowed(-5.0, 0.0).components_m_s2[0], vec![0.0]);
    for (a, b) in [(0.6, 0.2), (f64::NAN, 1.0), (0.0, f64::NAN), (5.0, 9.0), (-2.0, -1.0)] {
        assert_eq!(m.windowed(a, b).len_samples(), 0, "[{a}, {b}]");
    }
    assert_eq!(m.windowed(0.0, f64::INFINITY).components_m_s2, m.components_m_s2);
    // On the real record.
    let e = elcentro();
    let first10 = e.windowed(0.0, 10.0);
    assert_eq!(first10.len_samples(), 1001);
    assert_eq!(first10.components_m_s2[1][..], e.components_m_s2[1][..1001]);
}
