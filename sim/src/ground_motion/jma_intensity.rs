//! JMA instrumental seismic intensity (計測震度), MODEL.md §5.
//!
//! The method is JMA's (気象庁告示第4号, 1996): FFT of each component, the
//! product of three filters, inverse FFT, vector sum of the three filtered
//! components, the level `a` (gal) that the vector sum reaches or exceeds for
//! 0.3 s in total, `I = 2 log10 a + 0.94`, rounded to two decimals and then
//! truncated to one.
//!
//! **High-cut filter [checked choice].** JMA defines it as
//! `(1 + 0.694y² + 0.241y⁴ + 0.0557y⁶ + 0.009664y⁸ + 0.00134y¹⁰ + 0.000155y¹²)^(-1/2)`
//! with `y = f/10`, i.e. the polynomial `1 + 0.694X + 0.241X² + … + 0.000155X⁶`
//! in `X = (f/10)²`, as MODEL.md §5 writes it. The notification and its usual
//! restatements put even powers of `f/10`, and only that form is a magnitude
//! response (a rational function of f²) that recursive real-time
//! approximations of the JMA filter can match. The alternative reading, the
//! same polynomial in `X = f/10`, cuts more between 1 and 10 Hz (0.84 instead
//! of 0.92 at 5 Hz) and is not used.

use rustfft::FftPlannerScalar;
use rustfft::num_complex::Complex64;
use serde::Serialize;

use super::jma_class::JmaClass;
use super::spectral::filter_real;

/// Total time, s, for which the vector sum must reach the level `a`.
const LEVEL_DURATION_SECS: f64 = 0.3;
/// Zeros appended before the FFT so that the filters' (acausal, a few seconds
/// long) impulse response does not wrap the end of a record onto its start.
const PAD_SECS: f64 = 10.0;
/// gal per m/s²: JMA's formula takes `a` in gal.
const GAL_PER_M_S2: f64 = 100.0;

/// The JMA instrumental intensity of a record.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct JmaIntensity {
    /// `2 log10 a + 0.94`, unrounded; `-inf` for a still record.
    pub raw: f64,
    /// As JMA reports it: `raw` rounded to two decimals, then truncated to one.
    pub value: f64,
    /// The class of `value`.
    pub class: JmaClass,
    /// The level `a`, gal: the vector sum of the filtered components reaches
    /// it for 0.3 s in total (the `round(0.3 × rate)`-th largest sample).
    pub level_gal: f64,
}

impl JmaIntensity {
    /// The intensity for a level `a` in gal (MODEL.md §5).
    pub fn from_level_gal(level_gal: f64) -> JmaIntensity {
        let raw = if level_gal > 0.0 {
            2.0 * level_gal.log10() + 0.94
        } else {
            f64::NEG_INFINITY
        };
        let value = reported_value(raw);
        JmaIntensity {
            raw,
            value,
            class: JmaClass::from_value(value),
            level_gal,
        }
    }
}

/// JMA's rounding: to two decimals (half up), then truncated to one. The
/// truncation floors, which for negative values (class 0 anyway) rounds away
/// from zero. Non-finite values pass through.
pub fn reported_value(raw: f64) -> f64 {
    if !raw.is_finite() {
        return raw;
    }
    let hundredths = (raw * 100.0).round();
    (hundredths / 10.0).floor() / 10.0
}

/// Gain of the product of JMA's three filters at frequency `freq_hz`: period
/// effect `1/√f`, high-cut (polynomial in `(f/10)²`, see the module doc) and
/// low-cut `√(1 − exp(−(f/0.5)³))`. Even in `f`, zero at `f = 0`.
pub fn jma_filter_gain(freq_hz: f64) -> f64 {
    let f = freq_hz.abs();
    if f == 0.0 || !f.is_finite() {
        return 0.0;
    }
    let period_effect = 1.0 / f.sqrt();
    let x = (f / 10.0).powi(2);
    let polynomial = 1.0 + x * (0.694 + x * (0.241 + x * (0.0557 + x * (0.009664 + x * (0.00134 + x * 0.000155)))));
    let high_cut = 1.0 / polynomial.sqrt();
    let low_cut = (1.0 - (-(f / 0.5).powi(3)).exp()).sqrt();
    period_effect * high_cut * low_cut
}

/// FFT length used for a record of `n` samples: at least `n` plus
/// [`PAD_SECS`] of zeros, rounded up to a power of two. `None` if `dt_secs`
/// is invalid or the length overflows.
fn fft_len(n: usize, dt_secs: f64) -> Option<usize> {
    if !(dt_secs > 0.0 && dt_secs.is_finite()) {
        return None;
    }
    let pad = (PAD_SECS / dt_secs).ceil();
    if pad >= 1e9 {
        return None;
    }
    n.checked_add(pad as usize)?.checked_next_power_of_two()
}

/// The three components after JMA's filters, in m/s², each as long as the
/// longest input (shorter ones are zero after they end). Linear in the input:
/// the synthetic generator combines filtered parts instead of refiltering.
pub(crate) fn jma_filtered(components: [&[f64]; 3], dt_secs: f64) -> [Vec<f64>; 3] {
    let n = components.iter().map(|c| c.len()).max().unwrap_or(0);
    let Some(n_fft) = fft_len(n, dt_secs) else {
        return [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    };
    let mut planner = FftPlannerScalar::new();
    let gain = |f: f64| Complex64::new(jma_filter_gain(f), 0.0);
    components.map(|c| {
        // A non-finite sample would spread over the whole spectrum; the
        // readers reject them, so only a hand-made record can carry one.
        let clean: Vec<f64> = c.iter().map(|&a| if a.is_finite() { a } else { 0.0 }).collect();
        filter_real(&mut planner, &clean, n_fft, n, dt_secs, &gain)
    })
}

/// The intensity from already filtered components (m/s²) sampled at `dt_secs`.
pub(crate) fn intensity_from_filtered(filtered: [&[f64]; 3], dt_secs: f64) -> JmaIntensity {
    let n = filtered.iter().map(|c| c.len()).max().unwrap_or(0);
    let get = |c: &[f64], i: usize| c.get(i).copied().unwrap_or(0.0);
    let mut vector_sum: Vec<f64> = (0..n)
        .map(|i| {
            let [x, y, z] = filtered.map(|c| get(c, i));
            (x * x + y * y + z * z).sqrt()
        })
        .collect();
    JmaIntensity::from_level_gal(level_exceeded_for(&mut vector_sum, dt_secs) * GAL_PER_M_S2)
}

/// The level reached or exceeded by `values` (sampled at `dt_secs`) for 0.3 s
/// in total: the `k`-th largest, `k = round(0.3 / dt)` (30 at 100 Hz). O(n)
/// selection, not a sort. Zero if the record is shorter than 0.3 s.
fn level_exceeded_for(values: &mut [f64], dt_secs: f64) -> f64 {
    if dt_secs.is_nan() || dt_secs <= 0.0 {
        return 0.0;
    }
    let k = (LEVEL_DURATION_SECS / dt_secs).round().max(1.0);
    if k.is_nan() || k > values.len() as f64 {
        return 0.0;
    }
    let index = values.len() - k as usize;
    let (_, kth, _) = values.select_nth_unstable_by(index, f64::total_cmp);
    *kth
}

/// JMA intensity of three components (m/s², any lengths) sampled at `dt_secs`.
pub(crate) fn jma_intensity_of(components: [&[f64]; 3], dt_secs: f64) -> JmaIntensity {
    let filtered = jma_filtered(components, dt_secs);
    let [x, y, z] = &filtered;
    intensity_from_filtered([x, y, z], dt_secs)
}
