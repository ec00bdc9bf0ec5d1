use std::collections::VecDeque;

use super::{HicWindow, TIME_TOLERANCE_SECS};

/// Streaming Head Injury Criterion over a run (MODEL.md §8; FMVSS 208,
/// 49 CFR 571.208 S6.2):
/// `HIC = max (t2 − t1) · [∫ a dt / (t2 − t1)]^2.5` over windows
/// `t2 − t1 ≤ max_window_secs`, `a` in g.
///
/// The head acceleration is piecewise constant over each integration step, so
/// `∫ a dt` is exact and linear inside a step. Over one step of constant `a`
/// the HIC of a window is `a^2.5 (t2 − t1)`, growing with the window, so the
/// maximum always has its ends on step boundaries: those are the only
/// candidates, as in the regulation's own sampled evaluation.
///
/// The meter keeps the boundaries of the last `max_window_secs` with their
/// cumulative integrals, and evaluates only the windows that end where a step
/// of positive acceleration ends. A window ending after a step of zero
/// acceleration has the same integral as the one ending before it and is
/// longer, so its HIC (`I^2.5 / (t2 − t1)^1.5`) is smaller. While the last
/// window holds no acceleration at all (most of a run: the head touches
/// nothing) the buffer is cleared to its newest boundary and a step costs O(1).
/// Memory is bounded by the number of steps in one window.
#[derive(Clone, Debug)]
pub struct HicMeter {
    /// Longest window, s (0.015 for HIC15).
    max_window_secs: f64,
    /// `(time s, ∫ a dt from the last reset g·s)` at the step boundaries of the
    /// last `max_window_secs`, oldest first.
    boundaries: VecDeque<(f64, f64)>,
    /// `∫ a dt` since the last time the buffer was cleared, g·s. Restarting it
    /// at every clear keeps window integrals free of cancellation against a
    /// large total accumulated over a long run.
    integral_g_secs: f64,
    /// The worst window so far.
    best: Option<HicWindow>,
    /// `(start s, a g)` of the steps of positive acceleration that start at
    /// or after the oldest boundary, each larger than every later one: the
    /// front is the largest acceleration any window ending now can hold.
    peaks: VecDeque<(f64, f64)>,
}

impl HicMeter {
    /// How much the bound on a window's HIC is widened before it rules the
    /// windows out: far more than the rounding of their arithmetic.
    const BOUND_MARGIN: f64 = 1.001;

    /// A meter for windows of at most `max_window_secs` (0.015 for HIC15).
    pub fn new(max_window_secs: f64) -> Self {
        Self {
            max_window_secs,
            boundaries: VecDeque::new(),
            integral_g_secs: 0.0,
            best: None,
            peaks: VecDeque::new(),
        }
    }

    /// Longest window, s.
    pub fn max_window_secs(&self) -> f64 {
        self.max_window_secs
    }

    /// One integration step: the head acceleration was `accel_g` (g, ≥ 0) over
    /// `[t_start_secs, t_start_secs + dt_secs]`. Steps come in time order and
    /// are contiguous; a gap between them counts as zero acceleration.
    pub fn push(&mut self, t_start_secs: f64, dt_secs: f64, accel_g: f64) {
        debug_assert!(dt_secs > 0.0, "HicMeter::push: dt must be positive, got {dt_secs}");
        debug_assert!(
            accel_g >= 0.0,
            "HicMeter::push: acceleration must be ≥ 0 g, got {accel_g}"
        );
        let limit_secs = self.max_window_secs + TIME_TOLERANCE_SECS;
        let t_end_secs = t_start_secs + dt_secs;
        match self.boundaries.back() {
            None => self.boundaries.push_back((t_start_secs, self.integral_g_secs)),
            Some(&(t_last, _)) => {
                debug_assert!(
                    t_start_secs >= t_last - TIME_TOLERANCE_SECS,
                    "HicMeter::push: step at {t_start_secs} s overlaps the previous one ending at {t_last} s"
                );
                if t_start_secs > t_last + TIME_TOLERANCE_SECS {
                    self.boundaries.push_back((t_start_secs, self.integral_g_secs));
                }
            }
        }
        // `!(a > 0)` also takes a NaN as no acceleration rather than poisoning
        // every later window.
        let accel_g = if accel_g > 0.0 { accel_g } else { 0.0 };
        self.integral_g_secs += accel_g * dt_secs;
        self.boundaries.push_back((t_end_secs, self.integral_g_secs));
        while let Some(&(t, _)) = self.boundaries.front()
            && t_end_secs - t > limit_secs
        {
            self.boundaries.pop_front();
        }
        if accel_g > 0.0 {
            while self.peaks.back().is_some_and(|&(_, a)| a <= accel_g) {
                self.peaks.pop_back();
            }
            self.peaks.push_back((t_start_secs, accel_g));
        }
        if let Some(&(oldest, _)) = self.boundaries.front() {
            while self
                .peaks
                .front()
                .is_some_and(|&(t, _)| t < oldest - TIME_TOLERANCE_SECS)
            {
                self.peaks.pop_front();
            }
        }
        if accel_g == 0.0 {
            // Nothing but zero acceleration left in the window: a later window
            // starting at any kept boundary has the same integral as one
            // starting at the newest and is longer, so only the newest is
            // worth keeping.
            if self.boundaries.front().is_some_and(|&(_, i)| i == self.integral_g_secs) {
                self.boundaries.clear();
                self.peaks.clear();
                self.integral_g_secs = 0.0;
                self.boundaries.push_back((t_end_secs, 0.0));
            }
            return;
        }
        self.evaluate_windows_ending_last();
    }

    /// Every window ending at the newest boundary, against the best so far.
    fn evaluate_windows_ending_last(&mut self) {
        let Some(&(t2, i2)) = self.boundaries.back() else {
            return;
        };
        let mut best = self.best;
        // No window ending here can beat the best so far when even the
        // longest one, at the largest acceleration in it throughout, would
        // not (`HIC ≤ (t2 − t1) · a_max^2.5`). A head resting on the floor
        // after a hard impact is most of a fall's contact steps, and this
        // loop over a window's boundaries at each of them was a fifteenth of
        // a standing operator's run (BENCHMARKS.md). The margin covers
        // rounding many times over, so the result is the same bit for bit.
        if let (Some(b), Some(&(t_oldest, _)), Some(&(_, a_max))) = (best, self.boundaries.front(), self.peaks.front())
        {
            let bound = (t2 - t_oldest) * a_max * a_max * a_max.sqrt();
            if b.hic15 > Self::BOUND_MARGIN * bound {
                return;
            }
        }
        for &(t1, i1) in self.boundaries.iter().rev().skip(1) {
            let duration_secs = t2 - t1;
            let integral_g_secs = i2 - i1;
            if !(duration_secs > 0.0 && integral_g_secs > 0.0) {
                continue;
            }
            let mean_g = integral_g_secs / duration_secs;
            // `x^2.5 = x² √x`: a square root is much cheaper than `powf`, and
            // this loop runs once per boundary in the window at every step of
            // a contact.
            let hic = duration_secs * mean_g * mean_g * mean_g.sqrt();
            if best.is_none_or(|b| hic > b.hic15) {
                best = Some(HicWindow {
                    hic15: hic,
                    t1_secs: t1,
                    t2_secs: t2,
                });
            }
        }
        self.best = best;
    }

    /// The worst window so far; `None` while the acceleration has never been
    /// positive.
    pub fn best(&self) -> Option<HicWindow> {
        self.best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What the meter keeps: one boundary while nothing touches the head, at
    /// most a window's worth during and after a contact, and never more
    /// capacity than the longest contact needed.
    #[test]
    fn injury_hic_meter_buffer_stays_bounded_and_clears_between_contacts() {
        let dt = 1e-4;
        let mut meter = HicMeter::new(0.015);
        let mut t = 0.0;
        let mut step = |meter: &mut HicMeter, a: f64| {
            meter.push(t, dt, a);
            t += dt;
        };
        for _ in 0..10_000 {
            step(&mut meter, 0.0);
            assert_eq!(meter.boundaries.len(), 1);
        }
        let mut capacity = 0;
        for contact in 0..50 {
            for k in 0..(100 + 10 * contact) {
                step(&mut meter, 50.0 + (k % 7) as f64);
                // 150 steps of 0.1 ms fit in 15 ms: 151 boundaries, a few
                // more for rounding slack.
                assert!(meter.boundaries.len() <= 152, "{}", meter.boundaries.len());
            }
            for _ in 0..200 {
                step(&mut meter, 0.0);
            }
            assert_eq!(meter.boundaries.len(), 1, "cleared after the contact");
            assert_eq!(meter.integral_g_secs, 0.0, "integral restarted");
            if contact == 0 {
                capacity = meter.boundaries.capacity();
            }
            assert_eq!(meter.boundaries.capacity(), capacity, "no growth after warm-up");
        }
        assert!(meter.best().is_some());
    }
}
