use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore as _, SeedableRng as _};
use serde::{Deserialize, Serialize};

use super::{normal_cdf, normal_quantile};
use crate::scenario::Issues;

/// A distribution a study draws a quantity from (stature, reaction delay).
///
/// Every draw is by inverse CDF from one uniform number, so a truncated
/// normal needs no rejection loop and each draw costs the same.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum Distribution {
    /// Always this value.
    Fixed(f64),
    /// Uniform between `min` and `max`.
    Uniform {
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
    },
    /// Normal, optionally truncated to `[min, max]`.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        sd: f64,
        /// Lower truncation.
        #[serde(default)]
        min: Option<f64>,
        /// Upper truncation.
        #[serde(default)]
        max: Option<f64>,
    },
    /// Lognormal: `ln x` is normal with mean `ln median` and deviation `beta`.
    Lognormal {
        /// Median.
        median: f64,
        /// Logarithmic standard deviation.
        beta: f64,
    },
}

impl Distribution {
    /// The value for a uniform `u` in (0, 1).
    pub fn at(&self, u: f64) -> f64 {
        match *self {
            Self::Fixed(v) => v,
            Self::Uniform { min, max } => min + u * (max - min),
            Self::Normal { mean, sd, min, max } => {
                if sd == 0.0 {
                    return mean;
                }
                let lo = min.map_or(0.0, |m| normal_cdf((m - mean) / sd));
                let hi = max.map_or(1.0, |m| normal_cdf((m - mean) / sd));
                let x = mean + sd * normal_quantile(lo + u * (hi - lo));
                // Rounding near a bound must not step outside it.
                x.clamp(min.unwrap_or(f64::NEG_INFINITY), max.unwrap_or(f64::INFINITY))
            }
            Self::Lognormal { median, beta } => median * (beta * normal_quantile(u)).exp(),
        }
    }

    /// Checks the parameters; every value it can draw must lie in `[low, high]`.
    pub fn check(&self, field: &str, low: f64, high: f64, unit: &str, issues: &mut Issues) {
        let before = issues.errors.len();
        match *self {
            Self::Fixed(v) => issues.within(field, v, low, high, unit),
            Self::Uniform { min, max } => {
                issues.within(&format!("{field}.min"), min, low, high, unit);
                issues.within(&format!("{field}.max"), max, low, high, unit);
                if issues.errors.len() == before && max < min {
                    issues.error(field, format!("max {max} is below min {min}"));
                }
            }
            Self::Normal { mean, sd, min, max } => {
                issues.finite(&format!("{field}.mean"), mean);
                issues.non_negative(&format!("{field}.sd"), sd);
                // An untruncated normal reaches any value: bounds are needed.
                match (min, max) {
                    (Some(a), Some(b)) => {
                        issues.within(&format!("{field}.min"), a, low, high, unit);
                        issues.within(&format!("{field}.max"), b, low, high, unit);
                        if issues.errors.len() == before && b <= a {
                            issues.error(field, format!("max {b} must be above min {a}"));
                        }
                        if issues.errors.len() == before && sd > 0.0 {
                            let mass = normal_cdf((b - mean) / sd) - normal_cdf((a - mean) / sd);
                            if !(mass > 1e-9) {
                                issues.error(field, format!("[{a}, {b}] holds almost none of the distribution"));
                            }
                        }
                        if issues.errors.len() == before && sd == 0.0 && !(a..=b).contains(&mean) {
                            issues.error(field, format!("mean {mean} is outside [{a}, {b}]"));
                        }
                    }
                    _ => issues.error(
                        field,
                        format!("give min and max: a normal reaches any value, and this must stay within {low}-{high} {unit}"),
                    ),
                }
            }
            Self::Lognormal { median, beta } => {
                issues.positive(&format!("{field}.median"), median);
                issues.non_negative(&format!("{field}.beta"), beta);
                if issues.errors.len() == before && beta > 0.0 {
                    issues.error(
                        field,
                        format!("a lognormal is unbounded above; use Normal with min and max to stay within {low}-{high} {unit}"),
                    );
                } else {
                    issues.within(&format!("{field}.median"), median, low, high, unit);
                }
            }
        }
    }
}

/// The uniform numbers of one draw of a study: a ChaCha8 stream per draw
/// index, so draw `k` is the same people in every case, on every machine.
pub struct DrawStream {
    rng: ChaCha8Rng,
}

impl DrawStream {
    /// The stream of draw `draw` of a study seeded with `seed`.
    pub fn new(seed: u64, draw: u32) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(u64::from(draw));
        Self { rng }
    }

    /// The next uniform number, strictly inside (0, 1).
    pub fn next_uniform(&mut self) -> f64 {
        ((self.rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }
}
