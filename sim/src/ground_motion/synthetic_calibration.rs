//! Calibration helpers of the synthetic generator: the trigger sample, the
//! one-dimensional intensity solves, and the final check of the targets
//! (MODEL.md §5 "Synthetic record", §7).

use super::ground_motion::GroundMotion;
use super::jma_intensity::reported_value;
use super::synthetic_params::SyntheticParams;

/// The composite of the running-maximum sample (a sample larger than every
/// earlier one) in the trigger window that lies nearest the target time; or,
/// if the window holds none, `Err` with the running maximum at the window's end.
pub(crate) fn trigger_sample(params: &SyntheticParams, onset: &[Vec<f64>; 3], dt_secs: f64) -> Result<f64, f64> {
    let (w0, w1) = params.trigger_window_secs;
    let n = onset.iter().map(Vec::len).min().unwrap_or(0);
    let mut running_max = 0.0;
    let mut best: Option<(f64, f64)> = None;
    for i in 0..n {
        let t = i as f64 * dt_secs;
        if t > w1 + 1e-9 {
            break;
        }
        let [x, y, z] = [0, 1, 2].map(|c| onset[c][i]);
        let composite = (x * x + y * y + z * z).sqrt();
        if t >= w0 - 1e-9 && composite > running_max {
            let distance = (t - params.trigger_target_secs).abs();
            if best.is_none_or(|(d, _)| distance < d) {
                best = Some((distance, composite));
            }
        }
        running_max = f64::max(running_max, composite);
    }
    best.map(|(_, composite)| composite).ok_or(running_max)
}

/// `Σ_p scales[p] · parts[p][c]` for each component `c`.
pub(crate) fn combine(parts: &[[Vec<f64>; 3]; 3], scales: [f64; 3]) -> [Vec<f64>; 3] {
    std::array::from_fn(|c| {
        let n = parts.iter().map(|p| p[c].len()).max().unwrap_or(0);
        (0..n)
            .map(|i| {
                (0..3)
                    .map(|p| scales[p] * parts[p][c].get(i).copied().unwrap_or(0.0))
                    .sum()
            })
            .collect()
    })
}

/// `scales` with entry `index` replaced by `value`.
pub(crate) fn with(mut scales: [f64; 3], index: usize, value: f64) -> [f64; 3] {
    scales[index] = value;
    scales
}

/// A scale `s > 0` with `f(s) ≈ target` (within 1e-6), by bisection on
/// `ln s`, starting from the scaling law (the unrounded intensity rises by 2
/// per decade of the part that dominates it) and widening the bracket until
/// it holds the target. Should no bracket be found, the middle is kept and
/// the final check reports the miss.
pub(crate) fn solve(f: impl Fn(f64) -> f64, target: f64, guess: f64) -> f64 {
    let guess = if guess > 0.0 && guess.is_finite() { guess } else { 1.0 };
    let first = f(guess);
    let start = if first.is_finite() {
        guess * 10f64.powf(((target - first) / 2.0).clamp(-6.0, 6.0))
    } else {
        guess
    };
    let (mut lo, mut hi) = (start.ln() - 0.2, start.ln() + 0.2);
    for _ in 0..40 {
        if f(lo.exp()) <= target {
            break;
        }
        lo -= 1.0;
    }
    for _ in 0..40 {
        if f(hi.exp()) >= target {
            break;
        }
        hi += 1.0;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let value = f(mid.exp());
        if (value - target).abs() < 1e-6 {
            return mid.exp();
        }
        if value < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (0.5 * (lo + hi)).exp()
}

/// The targets, checked on the final record through the public API.
pub(crate) fn check(params: &SyntheticParams, motion: &GroundMotion, had_trigger_sample: bool) -> Result<(), String> {
    if !had_trigger_sample {
        return Err("no running-maximum sample in the trigger window".to_owned());
    }
    let (w0, w1) = params.trigger_window_secs;
    match motion.first_time_composite_reaches(params.trigger_threshold_m_s2) {
        Some(t) if t >= w0 - 1e-9 && t <= w1 + 1e-9 => {}
        other => return Err(format!("trigger at {other:?} s, outside [{w0}, {w1}] s")),
    }
    let whole = motion.jma_intensity();
    if whole.value != reported_value(params.whole_intensity) {
        return Err(format!("whole-record intensity {} (raw {})", whole.value, whole.raw));
    }
    let span = motion.windowed(0.0, params.first_span_secs).jma_intensity();
    if span.value != reported_value(params.first_span_intensity) {
        return Err(format!("first-span intensity {} (raw {})", span.value, span.raw));
    }
    let peak_secs = motion.composite_peak_time_secs();
    if peak_secs <= params.first_span_secs {
        return Err(format!("composite peak at {peak_secs} s, not after the first span"));
    }
    Ok(())
}
