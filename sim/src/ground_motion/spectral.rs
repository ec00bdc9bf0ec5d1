//! Frequency-domain filtering of real series, shared by the JMA intensity and
//! the synthetic generator.
//!
//! Uses rustfft's scalar planner on purpose: the SIMD planners are picked at
//! run time from the CPU's features, and their rounding differs, which would
//! make the synthetic record (calibrated through the JMA filter) differ in its
//! last bits between machines. MODEL.md §6 asks for bit-identical numbers.

use rustfft::FftPlannerScalar;
use rustfft::num_complex::Complex64;

/// Filters a real series with a frequency response `gain(f_hz)` by FFT.
///
/// The series is zero-padded to `n_fft` samples (circular convolution over
/// that length) and the first `out_len` samples of the result are returned.
/// `gain` is called with the signed frequency of each bin (negative for the
/// upper half of the spectrum), so a response with `gain(-f) = conj(gain(f))`
/// gives a real result; the imaginary residue is dropped.
pub(crate) fn filter_real(
    planner: &mut FftPlannerScalar<f64>,
    series: &[f64],
    n_fft: usize,
    out_len: usize,
    dt_secs: f64,
    gain: &dyn Fn(f64) -> Complex64,
) -> Vec<f64> {
    if n_fft == 0 {
        return vec![0.0; out_len];
    }
    let mut buffer: Vec<Complex64> = series.iter().take(n_fft).map(|&x| Complex64::new(x, 0.0)).collect();
    buffer.resize(n_fft, Complex64::new(0.0, 0.0));
    planner.plan_fft_forward(n_fft).process(&mut buffer);
    let df_hz = 1.0 / (n_fft as f64 * dt_secs);
    for (k, value) in buffer.iter_mut().enumerate() {
        let signed_bin = if k <= n_fft / 2 {
            k as f64
        } else {
            k as f64 - n_fft as f64
        };
        *value *= gain(signed_bin * df_hz);
    }
    planner.plan_fft_inverse(n_fft).process(&mut buffer);
    let norm = 1.0 / n_fft as f64;
    let mut out: Vec<f64> = buffer.iter().take(out_len).map(|c| c.re * norm).collect();
    out.resize(out_len, 0.0);
    out
}
