use std::fmt;

use super::Timing;

/// How much faster one timing ran than another of the same work, taken in
/// turn (`bench --compare-one-thread`, `--compare-fixed`): over all the
/// runs, and run for run.
pub(super) struct SpeedUp {
    whole: f64,
    /// What the ratio is of: "faster", or "the work" done in the same time.
    what: &'static str,
    /// Each turn's ratio, sorted.
    turns: Vec<f64>,
}

impl SpeedUp {
    /// `faster` against `slower`, with each turn's `[1, ratio]` of
    /// slower's wall time over faster's.
    pub(super) fn of(slower: &Timing, faster: &Timing, turns: Vec<[f64; 2]>) -> Self {
        let mut turns: Vec<f64> = turns.into_iter().map(|[_, r]| r).collect();
        turns.sort_by(f64::total_cmp);
        Self {
            whole: slower.wall_secs / faster.wall_secs,
            what: "faster",
            turns,
        }
    }

    /// The ratios `k` times over: how much work `k` runs at once did
    /// against one run alone, from how much faster one alone was.
    pub(super) fn times(self, k: f64) -> Self {
        Self {
            whole: k * self.whole,
            what: "the work",
            turns: self.turns.into_iter().map(|r| k * r).collect(),
        }
    }

    /// The middle turn's ratio.
    fn median(&self) -> f64 {
        super::median(&self.turns)
    }
}

impl fmt::Display for SpeedUp {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (first, last) = (self.turns.first(), self.turns.last());
        write!(
            f,
            "{:.2}x {} over {} turn{}; run for run, median {:.2}x, from {:.2}x to {:.2}x",
            self.whole,
            self.what,
            self.turns.len(),
            if self.turns.len() == 1 { "" } else { "s" },
            self.median(),
            first.copied().unwrap_or(f64::NAN),
            last.copied().unwrap_or(f64::NAN),
        )
    }
}
