//! JMA instrumental intensity: analytic checks, scaling laws, real records, classes.

use std::f64::consts::TAU;
use std::path::Path;

use quakesway_sim::ground_motion::{
    GroundMotion, JmaClass, JmaIntensity, jma_filter_gain, load_record, reported_value,
};

fn data(sub: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../data/ground-motions")
        .join(sub)
}

fn aom003() -> GroundMotion {
    let paths = ["NS", "EW", "UD"].map(|e| data(&format!("knet-aom003-2018/AOM0031801241951.{e}")));
    load_record(&paths, None).unwrap()
}

fn elcentro() -> GroundMotion {
    let paths =
        ["180-hor1", "270-hor2", "-UP"].map(|n| data(&format!("peer-elcentro-1940/RSN6_IMPVALL.I_I-ELC{n}.AT2")));
    load_record(&paths, None).unwrap()
}

/// Cosine taper over the first and last `taper_secs`, so the test signals
/// start and end smoothly and the filtered interior is a pure tone.
fn taper(t: f64, duration: f64, taper_secs: f64) -> f64 {
    let edge = t.min(duration - t);
    if edge >= taper_secs {
        1.0
    } else {
        0.5 * (1.0 - (std::f64::consts::PI * edge.max(0.0) / taper_secs).cos())
    }
}

/// `amplitude_m_s2 · sin(2π f t)` on x (and `cos` on y if `circular`), tapered.
fn tone(freq_hz: f64, amplitude_m_s2: f64, duration: f64, dt: f64, circular: bool) -> GroundMotion {
    let n = (duration / dt).round() as usize;
    let t = |i: usize| i as f64 * dt;
    let x = (0..n)
        .map(|i| amplitude_m_s2 * taper(t(i), duration, 5.0) * (TAU * freq_hz * t(i)).sin())
        .collect();
    let y = if circular {
        (0..n)
            .map(|i| amplitude_m_s2 * taper(t(i), duration, 5.0) * (TAU * freq_hz * t(i)).cos())
            .collect()
    } else {
        Vec::new()
    };
    GroundMotion {
        dt_secs: dt,
        components_m_s2: [x, y, Vec::new()],
        source: format!("{freq_hz} Hz tone"),
    }
}

#[test]
fn filter_gain_matches_hand_values() {
    // Hand-computed from JMA's definition: (1/f)^½ · high-cut in y = (f/10)²
    // (1 + 0.694y + 0.241y² + 0.0557y³ + 0.009664y⁴ + 0.00134y⁵ + 0.000155y⁶)^-½
    // · (1 − exp(−(f/0.5)³))^½.
    for (f, expected) in [
        (0.5, 1.1234097914875891),
        (1.0, 0.996368840177244),
        (2.0, 0.6973598400775461),
        (5.0, 0.4100510259345867),
    ] {
        let got = jma_filter_gain(f);
        assert!((got - expected).abs() < 1e-12, "{f} Hz: {got} vs {expected}");
        assert_eq!(jma_filter_gain(-f), got);
    }
    assert_eq!(jma_filter_gain(0.0), 0.0);
    assert_eq!(jma_filter_gain(f64::NAN), 0.0);
    // The other reading of the polynomial (in f/10, not (f/10)²) would give 0.376 at 5 Hz.
    assert!(jma_filter_gain(5.0) > 0.40);
}

#[test]
fn pure_sinusoid_gives_amplitude_times_gain() {
    // 100 gal at 1 Hz for 60 s: the interior peaks of the filtered tone all equal
    // 100 · G(1) gal (they fall on the sample grid), far more than 30 samples,
    // so the 0.3-s level is exactly the filtered amplitude.
    for (f, expected_level_gal) in [(1.0, 99.6368840177244_f64), (5.0, 41.00510259345867)] {
        let jma = tone(f, 1.0, 60.0, 0.01, false).jma_intensity();
        let expected_raw = 2.0 * expected_level_gal.log10() + 0.94;
        println!(
            "{f} Hz tone, 100 gal: a = {:.4} gal (hand {expected_level_gal:.4}), I = {:.4} (hand {expected_raw:.4})",
            jma.level_gal, jma.raw
        );
        assert!(
            (jma.level_gal - expected_level_gal).abs() < 2e-3 * expected_level_gal,
            "{f} Hz: {}",
            jma.level_gal
        );
        assert!((jma.raw - expected_raw).abs() < 2e-3);
    }
    // At 1 Hz, I = 4.937 → reported 4.9, class 5弱.
    let jma = tone(1.0, 1.0, 60.0, 0.01, false).jma_intensity();
    assert_eq!(jma.value, 4.9);
    assert_eq!(jma.class, JmaClass::Lower5);
}

#[test]
fn constant_vector_sum_and_sample_rate_independence() {
    // Circular motion: the filtered vector sum is constant in the interior, so
    // the 0.3-s level is the filtered amplitude whatever the rate (30th sample
    // at 100 Hz, 60th at 200 Hz).
    let at100 = tone(2.0, 0.5, 40.0, 0.01, true).jma_intensity();
    let at200 = tone(2.0, 0.5, 40.0, 0.005, true).jma_intensity();
    let expected = 50.0 * 0.6973598400775461;
    assert!(
        (at100.level_gal - expected).abs() < 2e-3 * expected,
        "{}",
        at100.level_gal
    );
    assert!(
        (at200.level_gal - expected).abs() < 2e-3 * expected,
        "{}",
        at200.level_gal
    );
}

#[test]
fn level_is_reached_for_0_3_seconds_in_total() {
    // A record shorter than 0.3 s cannot hold any level for 0.3 s.
    let short = GroundMotion {
        dt_secs: 0.01,
        components_m_s2: [vec![1.0; 29], vec![], vec![]],
        source: "short".to_owned(),
    };
    assert_eq!(short.jma_intensity().level_gal, 0.0);
    assert_eq!(short.jma_intensity().class, JmaClass::Zero);
    let still = GroundMotion {
        dt_secs: 0.01,
        components_m_s2: [vec![0.0; 1000], vec![], vec![]],
        source: "still".to_owned(),
    };
    assert_eq!(still.jma_intensity().raw, f64::NEG_INFINITY);
    assert!(still.scaled_to_jma_intensity(5.0).is_err());
}

#[test]
fn scaling_laws() {
    let m = elcentro();
    let i0 = m.jma_intensity();
    let i10 = m.scaled(10.0).jma_intensity();
    assert!((i10.raw - i0.raw - 2.0).abs() < 1e-9, "{} {}", i0.raw, i10.raw);
    let half = m.scaled(0.5).jma_intensity();
    assert!((half.raw - i0.raw - 2.0 * 0.5f64.log10()).abs() < 1e-9);
    // Sign does not matter (vector magnitude).
    assert!((m.scaled(-1.0).jma_intensity().raw - i0.raw).abs() < 1e-12);
}

#[test]
fn scaled_to_jma_intensity_lands_on_the_target() {
    let m = elcentro();
    for (target, class) in [
        (3.5, JmaClass::Four),
        (4.5, JmaClass::Lower5),
        (4.99, JmaClass::Lower5),
        (5.0, JmaClass::Upper5),
        (5.5, JmaClass::Lower6),
        (6.0, JmaClass::Upper6),
        (6.25, JmaClass::Upper6),
        (6.5, JmaClass::Seven),
    ] {
        let s = m.scaled_to_jma_intensity(target).unwrap();
        let got = s.jma_intensity();
        let tenth = (target * 10.0f64 + 1e-9).floor() / 10.0;
        assert_eq!(got.value, tenth, "target {target}: raw {}", got.raw);
        assert_eq!(got.class, class, "target {target}");
        assert!(
            got.raw >= target && got.raw < tenth + 0.095,
            "target {target}: raw {}",
            got.raw
        );
    }
    assert!(m.scaled_to_jma_intensity(f64::NAN).is_err());
}

#[test]
fn real_records_have_plausible_intensities() {
    let k = aom003().jma_intensity();
    let e = elcentro().jma_intensity();
    println!(
        "AOM003 (K-NET, 2018): raw {:.4}, value {}, class {}, a = {:.3} gal",
        k.raw, k.value, k.class, k.level_gal
    );
    println!(
        "El Centro 1940: raw {:.4}, value {}, class {}, a = {:.3} gal",
        e.raw, e.value, e.class, e.level_gal
    );
    // ~22 gal peak: intensity around 3.
    assert!((2.5..3.5).contains(&k.value), "{k:?}");
    assert_eq!(k.class, JmaClass::Three);
    // 0.28 g: 5強-6弱.
    assert!((5.0..6.0).contains(&e.value), "{e:?}");
    assert!(matches!(e.class, JmaClass::Upper5 | JmaClass::Lower6), "{e:?}");
}

#[test]
fn reported_value_rounds_then_truncates() {
    assert_eq!(reported_value(4.994), 4.9);
    assert_eq!(reported_value(4.996), 5.0); // rounds to 5.00 first
    assert_eq!(reported_value(5.049), 5.0);
    assert_eq!(reported_value(6.2), 6.2);
    assert_eq!(reported_value(0.0), 0.0);
    assert!(reported_value(f64::NEG_INFINITY).is_infinite());
    let i = JmaIntensity::from_level_gal(127.85);
    // JMA's worked example (Tottori-ken Seibu 2000, Yonago): a = 127.85 gal → 5.1.
    assert_eq!(i.value, 5.1);
    assert_eq!(i.class, JmaClass::Upper5);
}

#[test]
fn classes_bounds_labels_and_serde() {
    let cases = [
        (-1.0, JmaClass::Zero),
        (0.4, JmaClass::Zero),
        (0.5, JmaClass::One),
        (1.4, JmaClass::One),
        (1.5, JmaClass::Two),
        (2.5, JmaClass::Three),
        (3.4, JmaClass::Three),
        (3.5, JmaClass::Four),
        (4.4, JmaClass::Four),
        (4.5, JmaClass::Lower5),
        (4.9, JmaClass::Lower5),
        (5.0, JmaClass::Upper5),
        (5.4, JmaClass::Upper5),
        (5.5, JmaClass::Lower6),
        (5.9, JmaClass::Lower6),
        (6.0, JmaClass::Upper6),
        (6.4, JmaClass::Upper6),
        (6.5, JmaClass::Seven),
        (7.3, JmaClass::Seven),
        (f64::NAN, JmaClass::Zero),
    ];
    for (value, class) in cases {
        assert_eq!(JmaClass::from_value(value), class, "{value}");
    }
    let labels: Vec<&str> = JmaClass::ALL.iter().map(|c| c.label()).collect();
    assert_eq!(labels, ["0", "1", "2", "3", "4", "5弱", "5強", "6弱", "6強", "7"]);
    let ascii: Vec<&str> = JmaClass::ALL.iter().map(|c| c.ascii_label()).collect();
    assert_eq!(
        ascii,
        ["0", "1", "2", "3", "4", "5-lower", "5-upper", "6-lower", "6-upper", "7"]
    );
    assert_eq!(serde_json::to_string(&JmaClass::Upper6).unwrap(), "\"6強\"");
    assert_eq!(serde_json::to_string(&JmaClass::Three).unwrap(), "\"3\"");
    assert_eq!(serde_json::from_str::<JmaClass>("\"5弱\"").unwrap(), JmaClass::Lower5);
    assert_eq!(
        serde_json::from_str::<JmaClass>("\"6-lower\"").unwrap(),
        JmaClass::Lower6
    );
    assert_eq!(JmaClass::Upper5.to_string(), "5強");
}
