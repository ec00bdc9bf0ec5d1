//! The lognormal fragility fit (Baker 2015) recovers the median and β of
//! outcomes drawn from a known lognormal, and refuses data with no finite fit.

use quakesway_sim::study::{DrawStream, FitError, LevelCount, fit_lognormal, normal_cdf};

/// Outcomes at `levels`, `trials` each, drawn from Φ(ln(x/θ)/β) with a seeded stream.
fn draw(median: f64, beta: f64, levels: &[f64], trials: u64, seed: u64) -> Vec<LevelCount> {
    let mut stream = DrawStream::new(seed, 0);
    levels
        .iter()
        .map(|&level| {
            let p = normal_cdf((level / median).ln() / beta);
            let events = (0..trials).filter(|_| stream.next_uniform() < p).count() as u64;
            LevelCount { level, trials, events }
        })
        .collect()
}

#[test]
fn recovers_a_known_median_and_beta_from_synthetic_lognormal_outcomes() {
    // JMA-like levels, and a curve as steep as the shaking scale suggests.
    let levels = [4.5, 5.0, 5.5, 6.0, 6.5, 7.0];
    for (median, beta, seed) in [(5.8, 0.08, 1), (6.3, 0.15, 2), (5.2, 0.05, 3)] {
        let counts = draw(median, beta, &levels, 4000, seed);
        let fit = fit_lognormal(&counts).unwrap();
        // With 24 000 outcomes the MLE's standard errors are about 0.2 % of θ and 2 % of β.
        assert!(
            (fit.median / median - 1.0).abs() < 0.01,
            "median {} for {median}",
            fit.median
        );
        assert!((fit.beta / beta - 1.0).abs() < 0.08, "beta {} for {beta}", fit.beta);
        assert!(fit.ln_median_se > 0.0 && fit.ln_median_se < 0.01, "{fit:?}");
        assert!(
            (fit.median.ln() - median.ln()).abs() < 4.0 * fit.ln_median_se,
            "the truth lies within 4 standard errors: {fit:?}"
        );
        assert!((fit.beta - beta).abs() < 4.0 * fit.beta_se, "{fit:?}");
    }
}

#[test]
fn exact_fractions_give_back_the_curve_they_came_from() {
    // PGA-like levels, gal; a million trials per level, events rounded from p.
    let (median, beta) = (420.0, 0.45);
    let counts: Vec<LevelCount> = [100.0, 200.0, 300.0, 500.0, 800.0, 1200.0]
        .iter()
        .map(|&level: &f64| {
            let trials = 1_000_000;
            let p = normal_cdf((level / median).ln() / beta);
            LevelCount {
                level,
                trials,
                events: (p * trials as f64).round() as u64,
            }
        })
        .collect();
    let fit = fit_lognormal(&counts).unwrap();
    assert!((fit.median - median).abs() < 0.05, "{fit:?}");
    assert!((fit.beta - beta).abs() < 1e-4, "{fit:?}");
    assert!((fit.probability(median) - 0.5).abs() < 1e-3);
}

#[test]
fn the_fit_maximises_the_likelihood() {
    let counts = draw(6.0, 0.1, &[5.0, 5.5, 6.0, 6.5, 7.0], 50, 9);
    let fit = fit_lognormal(&counts).unwrap();
    let ll = |median: f64, beta: f64| -> f64 {
        counts
            .iter()
            .map(|c| {
                let p = normal_cdf((c.level / median).ln() / beta);
                c.events as f64 * p.ln() + (c.trials - c.events) as f64 * (1.0 - p).ln()
            })
            .sum()
    };
    assert!((ll(fit.median, fit.beta) - fit.log_likelihood).abs() < 1e-9 * fit.log_likelihood.abs());
    for (dm, db) in [(1.01, 1.0), (0.99, 1.0), (1.0, 1.05), (1.0, 0.95)] {
        assert!(ll(fit.median * dm, fit.beta * db) < fit.log_likelihood, "({dm}, {db})");
    }
}

#[test]
fn refuses_data_without_a_finite_fit() {
    let c = |level, trials, events| LevelCount { level, trials, events };
    assert_eq!(fit_lognormal(&[]), Err(FitError::NoCases));
    assert_eq!(
        fit_lognormal(&[c(5.0, 10, 0), c(6.0, 10, 0)]),
        Err(FitError::NoEvents(20))
    );
    assert_eq!(
        fit_lognormal(&[c(5.0, 10, 10), c(6.0, 10, 10)]),
        Err(FitError::AllEvents(20))
    );
    assert_eq!(fit_lognormal(&[c(5.0, 10, 3)]), Err(FitError::OneLevel(5.0)));
    assert_eq!(
        fit_lognormal(&[c(5.0, 10, 0), c(6.0, 10, 10)]),
        Err(FitError::Separated { below: 5.0, above: 6.0 })
    );
    // One mixed level between pure ones is still separated: β → 0 at that level.
    assert!(matches!(
        fit_lognormal(&[c(5.0, 10, 0), c(5.5, 10, 4), c(6.0, 10, 10)]),
        Err(FitError::Separated { .. })
    ));
    assert!(matches!(
        fit_lognormal(&[c(5.0, 10, 8), c(6.0, 10, 5), c(7.0, 10, 1)]),
        Err(FitError::NotIncreasing)
    ));
    assert_eq!(
        fit_lognormal(&[c(0.0, 10, 1), c(6.0, 10, 5)]),
        Err(FitError::NonPositiveLevel(0.0))
    );
    // Every message says what is wrong in words.
    let message = FitError::NoEvents(20).to_string();
    assert!(message.contains("none of the 20"), "{message}");
}
