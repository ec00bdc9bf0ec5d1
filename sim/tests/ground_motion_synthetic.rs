//! The seeded `tohoku-like` synthetic record and its calibration targets (MODEL.md §5, §7).

use quakesway_sim::ground_motion::{
    DEFAULT_SEED, GroundMotion, JmaClass, SyntheticParams, SyntheticPreset, synthetic, synthetic_with,
};

const SEEDS: [u64; 9] = [1, 2, 3, 4, 5, 6, 7, 8, DEFAULT_SEED];

/// End velocity and displacement, and the largest |displacement|, per component
/// (rectangle-rule integration, as the baseline correction defines it).
fn drift(m: &GroundMotion) -> [(f64, f64, f64); 3] {
    m.components_m_s2.each_ref().map(|c| {
        let (mut v, mut d, mut max_d) = (0.0f64, 0.0f64, 0.0f64);
        for a in c {
            v += a * m.dt_secs;
            d += v * m.dt_secs;
            max_d = max_d.max(d.abs());
        }
        (v, d, max_d)
    })
}

#[test]
fn tohoku_like_meets_its_targets_for_every_seed() {
    let params = SyntheticParams::tohoku_like();
    println!(
        "seed | trigger (s) | whole I raw/value/class | 0-62 s I raw/value/class | peak composite (gal) at (s) | PGA E/N/U (gal)"
    );
    for seed in SEEDS {
        let m = synthetic(SyntheticPreset::TohokuLike, seed).unwrap();
        assert!(!m.source.contains("not met"), "{}", m.source);
        assert_eq!(m.dt_secs, 0.01);
        assert!((m.duration_secs() - params.duration_secs).abs() < 1e-9);
        assert_eq!(m.components_m_s2.each_ref().map(Vec::len), [19_000; 3]);

        let trigger = m.first_time_composite_reaches(0.6).unwrap();
        let whole = m.jma_intensity();
        let first = m.windowed(0.0, 62.0).jma_intensity();
        let peak = m.composite_peak_m_s2();
        let peak_at = m.composite_peak_time_secs();
        let pga = m.pga_m_s2().map(|a| a * 100.0);
        println!(
            "{seed:>4} | {trigger:>6.2} | {:.3} / {} / {} | {:.3} / {} / {} | {:.0} at {peak_at:.2} | {:.0}/{:.0}/{:.0} ({})",
            whole.raw,
            whole.value,
            whole.class,
            first.raw,
            first.value,
            first.class,
            peak * 100.0,
            pga[0],
            pga[1],
            pga[2],
            m.source
        );
        assert!((trigger - 29.7).abs() <= 0.3 + 1e-9, "seed {seed}: trigger {trigger}");
        assert_eq!(whole.class, JmaClass::Upper6, "seed {seed}");
        assert!((whole.value - 6.2).abs() < 1e-9, "seed {seed}: {}", whole.value);
        assert!(first.value >= 4.5 && first.value < 5.0, "seed {seed}: {}", first.value);
        assert_eq!(first.class, JmaClass::Lower5, "seed {seed}");
        assert!(peak_at > 62.0, "seed {seed}: peak at {peak_at}");
        // Vertical weaker than either horizontal.
        assert!(pga[2] < pga[0] && pga[2] < pga[1], "seed {seed}: {pga:?}");
    }
}

#[test]
fn trigger_sample_is_the_first_to_reach_60_gal() {
    for seed in SEEDS {
        let m = synthetic(SyntheticPreset::TohokuLike, seed).unwrap();
        let t = m.first_time_composite_reaches(0.6).unwrap();
        let i = (t / m.dt_secs).round() as usize;
        assert!(m.composite_at_sample(i) >= 0.6);
        assert!((0..i).all(|j| m.composite_at_sample(j) < 0.6), "seed {seed}");
        // Calibrated to the threshold itself, not overshooting it.
        assert!(
            m.composite_at_sample(i) < 0.6 * (1.0 + 1e-6),
            "seed {seed}: {}",
            m.composite_at_sample(i)
        );
    }
}

#[test]
fn deterministic_and_seed_dependent() {
    let a = synthetic(SyntheticPreset::TohokuLike, DEFAULT_SEED).unwrap();
    let b = synthetic(SyntheticPreset::TohokuLike, DEFAULT_SEED).unwrap();
    // Bit-identical, not merely close.
    for axis in 0..3 {
        assert!(
            a.components_m_s2[axis]
                .iter()
                .zip(&b.components_m_s2[axis])
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
    }
    assert_eq!(a, b);
    let c = synthetic(SyntheticPreset::TohokuLike, 7).unwrap();
    assert_ne!(a.components_m_s2[0], c.components_m_s2[0]);
    assert!(
        a.source.contains("tohoku_like") && a.source.contains("2011"),
        "{}",
        a.source
    );
    // synthetic_with on the preset's parameters gives the same samples.
    let d = synthetic_with(&SyntheticParams::tohoku_like(), DEFAULT_SEED).unwrap();
    assert_eq!(d.components_m_s2, a.components_m_s2);
}

#[test]
fn still_outside_the_envelopes_and_baseline_corrected() {
    let params = SyntheticParams::tohoku_like();
    for seed in [1, DEFAULT_SEED] {
        let m = synthetic(SyntheticPreset::TohokuLike, seed).unwrap();
        let start = (params.first_packet.envelope.start_secs / m.dt_secs) as usize;
        let end = (params.main_packet.envelope.end_secs / m.dt_secs).ceil() as usize;
        for c in &m.components_m_s2 {
            assert!(
                c[..=start].iter().all(|&a| a == 0.0),
                "seed {seed}: moves before the first packet"
            );
            assert!(
                c[end..].iter().all(|&a| a == 0.0),
                "seed {seed}: moves after the main packet"
            );
        }
        for (axis, (v, d, max_d)) in drift(&m).into_iter().enumerate() {
            println!(
                "seed {seed} axis {axis}: end velocity {v:.2e} m/s, end displacement {d:.2e} m, max |displacement| {max_d:.3} m"
            );
            assert!(v.abs() < 1e-9 && d.abs() < 1e-9, "seed {seed} axis {axis}: {v} {d}");
            assert!(max_d < 1.0, "seed {seed} axis {axis}: max displacement {max_d} m");
        }
    }
}

#[test]
fn bad_parameters_are_errors() {
    let mut params = SyntheticParams::tohoku_like();
    params.onset_split_secs = (20.0, 25.0);
    assert!(synthetic_with(&params, 1).is_err());
    let mut params = SyntheticParams::tohoku_like();
    params.sample_rate_hz = f64::NAN;
    let err = synthetic_with(&params, 1).unwrap_err().to_string();
    assert!(err.ends_with("seed 1"), "{err}");
    // A preset name serializes as scenarios spell it.
    assert_eq!(
        serde_json::to_string(&SyntheticPreset::TohokuLike).unwrap(),
        "\"tohoku_like\""
    );
}
