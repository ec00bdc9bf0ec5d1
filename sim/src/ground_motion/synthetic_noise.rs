//! Building blocks of the synthetic record: seeded Gaussian noise, the
//! Kanai-Tajimi / Clough-Penzien filter, baseline correction (MODEL.md §5).

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::RngCore;
use rustfft::FftPlannerScalar;
use rustfft::num_complex::Complex64;

use super::spectral::filter_real;
use super::synthetic_params::GroundFilter;

/// `n` independent standard normal numbers by Box-Muller.
///
/// Written out rather than taken from a distribution crate so that the
/// stream, and with it every synthetic record, cannot change under a
/// dependency update (MODEL.md §6: same scenario, same numbers).
pub(crate) fn standard_normals(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    // 53 random bits, offset by half a unit: strictly inside (0, 1), so the
    // logarithm is finite.
    let mut unit = || ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64);
    let mut out = Vec::with_capacity(n + 1);
    while out.len() < n {
        let radius = (-2.0 * unit().ln()).sqrt();
        let (sin, cos) = (std::f64::consts::TAU * unit()).sin_cos();
        out.push(radius * cos);
        out.push(radius * sin);
    }
    out.truncate(n);
    out
}

/// The filter's complex response at signed frequency `f_hz`.
fn response(filter: &GroundFilter, f_hz: f64) -> Complex64 {
    let w = std::f64::consts::TAU * f_hz;
    let wg = std::f64::consts::TAU * filter.ground_freq_hz;
    let wf = std::f64::consts::TAU * filter.low_cut_freq_hz;
    let i = Complex64::new(0.0, 1.0);
    let kanai_tajimi = (wg * wg + i * (2.0 * filter.ground_damping * wg * w))
        / (wg * wg - w * w + i * (2.0 * filter.ground_damping * wg * w));
    let clough_penzien = Complex64::new(-w * w, 0.0) / (wf * wf - w * w + i * (2.0 * filter.low_cut_damping * wf * w));
    kanai_tajimi * clough_penzien
}

/// `n` samples of stationary filtered noise with unit standard deviation.
///
/// White noise of `n_fft ≥ n` samples is filtered circularly over its whole
/// length, so the process is stationary everywhere (no start-up transient),
/// and divided by the filter's RMS gain (Parseval), so the result has unit
/// variance in expectation whatever the filter.
pub(crate) fn filtered_noise(
    planner: &mut FftPlannerScalar<f64>,
    rng: &mut ChaCha8Rng,
    n: usize,
    n_fft: usize,
    dt_secs: f64,
    filter: &GroundFilter,
) -> Vec<f64> {
    let white = standard_normals(rng, n_fft);
    let df_hz = 1.0 / (n_fft as f64 * dt_secs);
    let mean_square_gain = (0..n_fft)
        .map(|k| {
            let signed = if k <= n_fft / 2 {
                k as f64
            } else {
                k as f64 - n_fft as f64
            };
            response(filter, signed * df_hz).norm_sqr()
        })
        .sum::<f64>()
        / n_fft as f64;
    let norm = if mean_square_gain > 0.0 {
        1.0 / mean_square_gain.sqrt()
    } else {
        0.0
    };
    let gain = |f: f64| response(filter, f) * norm;
    filter_real(planner, &white, n_fft, n, dt_secs, &gain)
}

/// Removes from `samples` the combination `window · (c0 + c1 τ)` (τ affine in
/// the sample index) that makes both `Σ a` and `Σ i·a` vanish: the velocity
/// and the displacement at the end of the part are then zero (rectangle-rule
/// integration, exact in the discrete sense), so the part adds no drift.
/// Because the correction is shaped by the part's own window, the part stays
/// exactly zero wherever its window is zero.
pub(crate) fn baseline_correct(samples: &mut [f64], window: &[f64]) {
    let weight: f64 = window.iter().sum();
    if weight.is_nan() || weight <= 0.0 {
        return;
    }
    let centroid = window.iter().enumerate().map(|(i, w)| i as f64 * w).sum::<f64>() / weight;
    let spread = samples.len().max(1) as f64;
    let tau = |i: usize| (i as f64 - centroid) / spread;
    let (mut m00, mut m01, mut m11, mut r0, mut r1) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (i, (&a, &w)) in samples.iter().zip(window).enumerate() {
        let t = tau(i);
        m00 += w;
        m01 += w * t;
        m11 += w * t * t;
        r0 += a;
        r1 += a * t;
    }
    let det = m00 * m11 - m01 * m01;
    if det == 0.0 || !det.is_finite() {
        return;
    }
    let c0 = (r0 * m11 - r1 * m01) / det;
    let c1 = (m00 * r1 - m01 * r0) / det;
    for (i, (a, &w)) in samples.iter_mut().zip(window).enumerate() {
        *a -= w * (c0 + c1 * tau(i));
    }
}
