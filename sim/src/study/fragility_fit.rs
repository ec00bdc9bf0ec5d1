use serde::{Deserialize, Serialize};

use super::{FitError, LevelCount, normal_cdf};

/// A lognormal fragility curve, `P(outcome | level x) = Φ(ln(x / median) / beta)`
/// (Baker 2015, Earthquake Spectra 31(1), eq. 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LognormalFragility {
    /// The level at which half the cases have the outcome, θ.
    pub median: f64,
    /// The logarithmic standard deviation, β.
    pub beta: f64,
    /// The maximised log-likelihood (without the binomial coefficients).
    pub log_likelihood: f64,
    /// Standard error of ln θ, from the Fisher information.
    pub ln_median_se: f64,
    /// Standard error of β, from the Fisher information (delta method).
    pub beta_se: f64,
}

impl LognormalFragility {
    /// The curve's probability at level `x`.
    pub fn probability(&self, x: f64) -> f64 {
        normal_cdf((x / self.median).ln() / self.beta)
    }
}

const MAX_ITERATIONS: usize = 200;

/// Fits θ and β by maximum likelihood to the outcomes per level, each level's
/// count binomial (Baker 2015, eqs. 11-12).
///
/// The fit is a probit regression on `ln x`, `P = Φ(a + b (ln x − c))` with
/// `c` the mean log level (which keeps the two parameters nearly
/// uncorrelated), solved by Fisher scoring with step halving; then
/// `β = 1/b` and `ln θ = c − a/b`. It refuses data that have no finite
/// maximum: no cases, one level, the outcome never or always, or complete
/// separation.
pub fn fit_lognormal(counts: &[LevelCount]) -> Result<LognormalFragility, FitError> {
    let counts: Vec<LevelCount> = counts.iter().copied().filter(|c| c.trials > 0).collect();
    let trials: u64 = counts.iter().map(|c| c.trials).sum();
    let events: u64 = counts.iter().map(|c| c.events.min(c.trials)).sum();
    if trials == 0 {
        return Err(FitError::NoCases);
    }
    if let Some(c) = counts.iter().find(|c| !(c.level > 0.0 && c.level.is_finite())) {
        return Err(FitError::NonPositiveLevel(c.level));
    }
    if events == 0 {
        return Err(FitError::NoEvents(trials));
    }
    if events == trials {
        return Err(FitError::AllEvents(trials));
    }
    let highest_without = counts
        .iter()
        .filter(|c| c.events < c.trials)
        .map(|c| c.level)
        .fold(f64::NEG_INFINITY, f64::max);
    let lowest_with = counts
        .iter()
        .filter(|c| c.events > 0)
        .map(|c| c.level)
        .fold(f64::INFINITY, f64::min);
    if counts.iter().all(|c| c.level == counts[0].level) {
        return Err(FitError::OneLevel(counts[0].level));
    }
    if lowest_with >= highest_without {
        return Err(FitError::Separated {
            below: highest_without,
            above: lowest_with,
        });
    }

    let t: Vec<f64> = counts.iter().map(|c| c.level.ln()).collect();
    let n: Vec<f64> = counts.iter().map(|c| c.trials as f64).collect();
    let z: Vec<f64> = counts.iter().map(|c| c.events.min(c.trials) as f64).collect();
    let centre = t.iter().zip(&n).map(|(t, n)| t * n).sum::<f64>() / trials as f64;
    let spread = (t.iter().zip(&n).map(|(t, n)| n * (t - centre).powi(2)).sum::<f64>() / trials as f64).sqrt();
    // Start from a curve through the overall fraction at the centre, about as wide as the levels.
    let overall = events as f64 / trials as f64;
    let mut a = crate::study::normal_quantile(overall);
    let mut b = 1.0 / spread.max(1e-6);
    let log_likelihood = |a: f64, b: f64| -> f64 {
        let mut sum = 0.0;
        for j in 0..t.len() {
            let eta = a + b * (t[j] - centre);
            // ln Φ(η) and ln Φ(−η) from erfc, accurate in both tails.
            sum += z[j] * normal_cdf(eta).max(f64::MIN_POSITIVE).ln()
                + (n[j] - z[j]) * normal_cdf(-eta).max(f64::MIN_POSITIVE).ln();
        }
        sum
    };
    let mut ll = log_likelihood(a, b);
    let mut iteration = 0;
    let info = loop {
        if iteration == MAX_ITERATIONS {
            return Err(FitError::NoConvergence(MAX_ITERATIONS));
        }
        iteration += 1;
        let mut score = [0.0; 2];
        let mut info = [[0.0; 2]; 2];
        for j in 0..t.len() {
            let x = t[j] - centre;
            let eta = a + b * x;
            let p = normal_cdf(eta).max(1e-300);
            let q = normal_cdf(-eta).max(1e-300);
            let phi = (-0.5 * eta * eta).exp() / (2.0 * std::f64::consts::PI).sqrt();
            let s = phi * (z[j] - n[j] * p) / (p * q);
            let w = n[j] * phi * phi / (p * q);
            score[0] += s;
            score[1] += s * x;
            info[0][0] += w;
            info[0][1] += w * x;
            info[1][1] += w * x * x;
        }
        info[1][0] = info[0][1];
        let det = info[0][0] * info[1][1] - info[0][1] * info[1][0];
        if !(det > 0.0) {
            return Err(FitError::NoConvergence(iteration));
        }
        let da = (info[1][1] * score[0] - info[0][1] * score[1]) / det;
        let db = (info[0][0] * score[1] - info[1][0] * score[0]) / det;
        let mut step = 1.0;
        let (mut a_new, mut b_new, mut ll_new);
        loop {
            a_new = a + step * da;
            b_new = b + step * db;
            ll_new = log_likelihood(a_new, b_new);
            if ll_new >= ll - 1e-12 * ll.abs() || step < 1e-10 {
                break;
            }
            step *= 0.5;
        }
        let moved = (a_new - a).abs() + (b_new - b).abs() * spread;
        a = a_new;
        b = b_new;
        ll = ll_new;
        if moved < 1e-12 {
            break info;
        }
    };
    if !(b > 0.0) {
        return Err(FitError::NotIncreasing);
    }
    let beta = 1.0 / b;
    let ln_median = centre - a / b;
    // Covariance of (a, b) is the inverse information; ln θ = c − a/b and
    // β = 1/b by the delta method.
    let det = info[0][0] * info[1][1] - info[0][1] * info[1][0];
    let cov = [
        [info[1][1] / det, -info[0][1] / det],
        [-info[1][0] / det, info[0][0] / det],
    ];
    let g = [-1.0 / b, a / (b * b)];
    let var_ln_median = g[0] * g[0] * cov[0][0] + 2.0 * g[0] * g[1] * cov[0][1] + g[1] * g[1] * cov[1][1];
    let beta_se = cov[1][1].sqrt() / (b * b);
    Ok(LognormalFragility {
        median: ln_median.exp(),
        beta,
        log_likelihood: ll,
        ln_median_se: var_ln_median.max(0.0).sqrt(),
        beta_se,
    })
}
