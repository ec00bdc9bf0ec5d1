use serde::{Deserialize, Serialize};

use super::DrawStream;

/// One case run on two layouts, A and B: how many of its operators had the
/// outcome on each. The case is the unit a bootstrap resamples, so that
/// operators of one case, who share a record and a floor, stay together.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PairedCounts {
    /// Operators compared in the case.
    pub operators: u32,
    /// Of them, those with the outcome on layout A.
    pub events_a: u32,
    /// Those with the outcome on layout B.
    pub events_b: u32,
}

/// The change in a probability from layout A to layout B over a set of
/// paired cases, with a paired bootstrap confidence interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProbabilityChange {
    /// Paired cases.
    pub cases: u64,
    /// Operators over those cases.
    pub operators: u64,
    /// The fraction with the outcome on A.
    pub p_a: f64,
    /// On B.
    pub p_b: f64,
    /// `p_b − p_a`: negative where B is safer.
    pub change: f64,
    /// The confidence interval of the change, lower bound.
    pub ci_low: f64,
    /// Upper bound.
    pub ci_high: f64,
}

impl ProbabilityChange {
    /// `B`, `A`, or `neither` when the interval holds 0.
    pub fn safer(&self) -> &'static str {
        if self.ci_high < 0.0 {
            "B"
        } else if self.ci_low > 0.0 {
            "A"
        } else {
            "neither"
        }
    }
}

fn change_of(cases: impl Iterator<Item = PairedCounts>) -> (u64, u64, u64) {
    cases.fold((0, 0, 0), |(n, a, b), c| {
        (
            n + u64::from(c.operators),
            a + u64::from(c.events_a),
            b + u64::from(c.events_b),
        )
    })
}

/// The change over `cases` and its percentile bootstrap interval at
/// `confidence` (Efron & Tibshirani 1993, ch. 13): `resamples` times, as
/// many cases drawn with replacement, each resample's change, and the
/// `(1 ± confidence)/2` quantiles of those (nearest rank from each end). The draws come
/// from a ChaCha8 stream seeded with `seed`, so the interval is the same on
/// every machine. `None` when no operator was compared.
pub fn paired_change(cases: &[PairedCounts], resamples: u32, confidence: f64, seed: u64) -> Option<ProbabilityChange> {
    let (operators, a, b) = change_of(cases.iter().copied());
    if operators == 0 {
        return None;
    }
    let n = operators as f64;
    let (p_a, p_b) = (a as f64 / n, b as f64 / n);
    let mut changes: Vec<f64> = Vec::with_capacity(resamples as usize);
    let mut stream = DrawStream::new(seed, 0);
    for _ in 0..resamples {
        let drawn = (0..cases.len()).map(|_| {
            let i = ((stream.next_uniform() * cases.len() as f64) as usize).min(cases.len() - 1);
            cases[i]
        });
        let (n, a, b) = change_of(drawn);
        if n > 0 {
            changes.push((b as f64 - a as f64) / n as f64);
        }
    }
    changes.sort_by(f64::total_cmp);
    // The `r`-th smallest and the `r`-th largest, `r = ⌈tail · B⌉`: the
    // interval is the same, mirrored, with A and B swapped.
    let tail = 0.5 * (1.0 - confidence);
    let (ci_low, ci_high) = if changes.is_empty() {
        (p_b - p_a, p_b - p_a)
    } else {
        let r = ((tail * changes.len() as f64).ceil() as usize).clamp(1, changes.len());
        (changes[r - 1], changes[changes.len() - r])
    };
    Some(ProbabilityChange {
        cases: cases.len() as u64,
        operators,
        p_a,
        p_b,
        change: p_b - p_a,
        ci_low,
        ci_high,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(a: bool, b: bool) -> PairedCounts {
        PairedCounts {
            operators: 1,
            events_a: u32::from(a),
            events_b: u32::from(b),
        }
    }

    #[test]
    fn the_same_outcomes_on_both_layouts_change_nothing_with_certainty() {
        let cases: Vec<_> = (0..50).map(|i| one(i % 3 == 0, i % 3 == 0)).collect();
        let c = paired_change(&cases, 500, 0.95, 1).unwrap();
        assert_eq!((c.change, c.ci_low, c.ci_high), (0.0, 0.0, 0.0));
        assert_eq!(c.safer(), "neither");
        assert!(paired_change(&[], 500, 0.95, 1).is_none());
    }

    #[test]
    fn everyone_falling_on_a_and_nobody_on_b_makes_b_safer_by_one() {
        let cases: Vec<_> = (0..20).map(|_| one(true, false)).collect();
        let c = paired_change(&cases, 200, 0.95, 7).unwrap();
        assert_eq!((c.change, c.ci_low, c.ci_high), (-1.0, -1.0, -1.0));
        assert_eq!(c.safer(), "B");
    }

    /// Independent Bernoulli outcomes, P 0.5 on A and 0.3 on B, one operator
    /// per case: the change's standard error is
    /// `√((p_a(1−p_a) + p_b(1−p_b))/n)`, so the 95 % interval is about
    /// `±1.96` of it around the change.
    #[test]
    fn the_interval_has_the_width_of_the_analytical_standard_error() {
        let n = 4000;
        let mut u = DrawStream::new(99, 3);
        let cases: Vec<_> = (0..n)
            .map(|_| one(u.next_uniform() < 0.5, u.next_uniform() < 0.3))
            .collect();
        let c = paired_change(&cases, 2000, 0.95, 5).unwrap();
        let se = ((c.p_a * (1.0 - c.p_a) + c.p_b * (1.0 - c.p_b)) / n as f64).sqrt();
        let half_width = 0.5 * (c.ci_high - c.ci_low);
        assert!(
            (half_width / (1.96 * se) - 1.0).abs() < 0.1,
            "{half_width} against {}",
            1.96 * se
        );
        assert!(c.ci_low < c.change && c.change < c.ci_high);
        assert!((c.change + 0.2).abs() < 4.0 * se, "{}", c.change);
        assert_eq!(c.safer(), "B");
    }

    #[test]
    fn swapping_the_layouts_negates_the_change_and_its_interval() {
        let mut u = DrawStream::new(3, 0);
        let cases: Vec<_> = (0..300)
            .map(|_| PairedCounts {
                operators: 3,
                events_a: (u.next_uniform() * 4.0) as u32,
                events_b: (u.next_uniform() * 4.0) as u32,
            })
            .collect();
        let swapped: Vec<_> = cases
            .iter()
            .map(|c| PairedCounts {
                events_a: c.events_b,
                events_b: c.events_a,
                ..*c
            })
            .collect();
        let (c, s) = (
            paired_change(&cases, 400, 0.9, 11).unwrap(),
            paired_change(&swapped, 400, 0.9, 11).unwrap(),
        );
        assert_eq!(c.change, -s.change);
        assert_eq!((c.ci_low, c.ci_high), (-s.ci_high, -s.ci_low));
    }
}
