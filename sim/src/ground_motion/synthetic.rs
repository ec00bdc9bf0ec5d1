//! The seeded synthetic record (MODEL.md §5 "Synthetic record" [choice]).
//!
//! The paper's input (JMA, Wakuya, 11 March 2011) cannot be shipped, so a
//! generator makes a two-packet subduction-like record and calibrates it, for
//! every seed, to what the paper's cases rely on: walking triggers (60 cm/s²
//! composite) at 29.7 ± 0.3 s, the first 62 s are 5弱 (people can still walk),
//! and the whole record is 6強 with its strongest packet after 62 s.
//! Parameters: [`SyntheticParams`].

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rustfft::FftPlannerScalar;
use serde::{Deserialize, Serialize};

use super::error::GroundMotionError;
use super::ground_motion::GroundMotion;
use super::jma_intensity::{intensity_from_filtered, jma_filtered};
use super::synthetic_calibration::{check, combine, solve, trigger_sample, with};
use super::synthetic_noise::{baseline_correct, filtered_noise};
use super::synthetic_params::SyntheticParams;

/// The seed used when a scenario does not give one (the year of the record
/// the preset stands in for).
pub const DEFAULT_SEED: u64 = 2011;

/// Built-in synthetic records.
#[derive(Serialize, Deserialize, schemars::JsonSchema, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SyntheticPreset {
    /// Long two-packet record standing in for the 2011 Tohoku record at Wakuya.
    TohokuLike,
}

impl SyntheticPreset {
    /// The preset's parameters.
    pub fn params(self) -> SyntheticParams {
        match self {
            SyntheticPreset::TohokuLike => SyntheticParams::tohoku_like(),
        }
    }

    /// The preset's name as scenarios spell it.
    pub fn name(self) -> &'static str {
        match self {
            SyntheticPreset::TohokuLike => "tohoku_like",
        }
    }
}

/// The preset's record for `seed`: deterministic, bit-identical for a seed on
/// a given build (the FFTs use rustfft's scalar code, so not even the CPU's
/// SIMD features change it).
///
/// About 4 in 10 sample streams have no usable trigger sample and are
/// skipped (cheaply, before the main packet is drawn); seeds 0-1000 all
/// calibrate within 7 streams of the 64 allowed. Should a seed ever defeat
/// the calibration, it is an error naming the seed rather than a record
/// that silently misses its targets.
pub fn synthetic(preset: SyntheticPreset, seed: u64) -> Result<GroundMotion, GroundMotionError> {
    let label = format!("synthetic {}, seed {seed}", preset.name());
    generate(&preset.params(), seed, &label).map_err(|failed| GroundMotionError::Synthetic {
        what: failed.1,
        source_description: label,
    })
}

/// A calibrated record from custom parameters (for re-tuning the preset).
/// Errors if the parameters are invalid or no attempt meets the targets.
pub fn synthetic_with(params: &SyntheticParams, seed: u64) -> Result<GroundMotion, GroundMotionError> {
    let label = format!("synthetic (custom parameters), seed {seed}");
    generate(params, seed, &label).map_err(|failed| GroundMotionError::Synthetic {
        what: failed.1,
        source_description: label,
    })
}

/// Tries sample streams 0, 1, … until one meets every target.
fn generate(params: &SyntheticParams, seed: u64, label: &str) -> Result<GroundMotion, Failed> {
    let still = || GroundMotion {
        dt_secs: 1.0 / params.sample_rate_hz,
        components_m_s2: [Vec::new(), Vec::new(), Vec::new()],
        source: label.to_owned(),
    };
    if let Err(why) = validate(params) {
        return Err(Box::new((still(), why)));
    }
    let attempts = params.max_attempts.max(1);
    let mut last = Box::new((still(), "no attempt made".to_owned()));
    for stream in 0..attempts {
        let source = if stream == 0 {
            label.to_owned()
        } else {
            format!("{label}, sample stream {stream}")
        };
        match attempt(params, seed, stream, source, stream + 1 == attempts) {
            Outcome::Met(motion) => return Ok(motion),
            Outcome::Missed(failed) => last = failed,
            Outcome::NoTrigger => {}
        }
    }
    Err(last)
}

fn validate(params: &SyntheticParams) -> Result<(), String> {
    let n = params.duration_secs * params.sample_rate_hz;
    if params.sample_rate_hz.is_nan() || params.sample_rate_hz <= 0.0 || !(1.0..1e8).contains(&n) {
        return Err("sample rate and duration must be positive and give under 1e8 samples".to_owned());
    }
    if params.onset_split_secs.0 < params.trigger_window_secs.1
        || params.onset_split_secs.1 <= params.onset_split_secs.0
    {
        return Err("the onset split must start after the trigger window and have a positive length".to_owned());
    }
    if params.main_packet.envelope.start_secs < params.trigger_window_secs.1 {
        return Err("the main packet must start after the trigger window".to_owned());
    }
    Ok(())
}

/// A record that missed its targets, and why (boxed: it is large).
type Failed = Box<(GroundMotion, String)>;

/// What one attempt gave.
enum Outcome {
    /// Every target met.
    Met(GroundMotion),
    /// A record, but some target missed.
    Missed(Failed),
    /// The stream has no usable trigger sample; nothing else was computed.
    NoTrigger,
}

/// Indices of the separately scaled parts after the onset (index 0).
const BODY: usize = 1;
const MAIN: usize = 2;

/// One generation with ChaCha stream `stream`. Gives up early when the
/// stream has no usable trigger sample, unless `last_chance`.
fn attempt(params: &SyntheticParams, seed: u64, stream: u64, source: String, last_chance: bool) -> Outcome {
    let dt = 1.0 / params.sample_rate_hz;
    let n = (params.duration_secs * params.sample_rate_hz).round() as usize;
    let n_fft = n.next_power_of_two();
    let times: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    let mut planner = FftPlannerScalar::new();
    // Stationary noise, per component: the first packet's now, the main
    // packet's (later in the same stream) only if the trigger works out.
    let mut noise = |filter| -> [Vec<f64>; 3] {
        std::array::from_fn(|_| filtered_noise(&mut planner, &mut rng, n, n_fft, dt, filter))
    };
    let first_noise = noise(&params.first_packet.filter);

    let (split_start, split_end) = params.onset_split_secs;
    let onset_weight = |t: f64| {
        if t <= split_start {
            1.0
        } else if t >= split_end {
            0.0
        } else {
            0.5 * (1.0 + (std::f64::consts::PI * (t - split_start) / (split_end - split_start)).cos())
        }
    };
    // Each part is shaped by its window and baseline-corrected on its own,
    // so that any scaling of the parts keeps the record free of drift.
    let shaped = |noise: &[Vec<f64>; 3], window: &[f64]| -> [Vec<f64>; 3] {
        std::array::from_fn(|c| {
            let gain = params.component_gains[c];
            let window: Vec<f64> = window.iter().map(|w| w * gain).collect();
            let mut samples: Vec<f64> = noise[c].iter().zip(&window).map(|(x, w)| x * w).collect();
            baseline_correct(&mut samples, &window);
            samples
        })
    };
    let first_env: Vec<f64> = times.iter().map(|&t| params.first_packet.envelope.at(t)).collect();
    let onset_window: Vec<f64> = times
        .iter()
        .zip(&first_env)
        .map(|(&t, e)| e * onset_weight(t))
        .collect();
    let body_window: Vec<f64> = times
        .iter()
        .zip(&first_env)
        .map(|(&t, e)| e * (1.0 - onset_weight(t)))
        .collect();
    let onset = shaped(&first_noise, &onset_window);

    // The onset alone moves before the split, so its composite running
    // maxima are the record's: scale it so the chosen one is exactly the first
    // to reach the threshold.
    let trigger = trigger_sample(params, &onset, dt);
    let onset_scale = match trigger {
        // A hair above the exact ratio, so that rounding cannot leave the
        // trigger sample a hair below the threshold.
        Ok(composite) => params.trigger_threshold_m_s2 / composite * (1.0 + 1e-9),
        Err(_) if !last_chance => return Outcome::NoTrigger,
        Err(running_max) => params.trigger_threshold_m_s2 / running_max.max(f64::MIN_POSITIVE),
    };
    let main_window: Vec<f64> = times.iter().map(|&t| params.main_packet.envelope.at(t)).collect();
    let main_noise = noise(&params.main_packet.filter);
    let parts = [
        onset,
        shaped(&first_noise, &body_window),
        shaped(&main_noise, &main_window),
    ];

    // Intensities are linear in the parts: filter each part once, then combine.
    let span_len = ((params.first_span_secs / dt + 1e-9).floor() as usize + 1).min(n);
    let filtered_whole = parts.each_ref().map(|p| jma_filtered([&p[0], &p[1], &p[2]], dt));
    let filtered_span = parts
        .each_ref()
        .map(|p| jma_filtered([&p[0][..span_len], &p[1][..span_len], &p[2][..span_len]], dt));
    let raw = |filtered: &[[Vec<f64>; 3]; 3], scales: [f64; 3]| {
        let combined = combine(filtered, scales);
        intensity_from_filtered([&combined[0], &combined[1], &combined[2]], dt).raw
    };
    let mut scales = [onset_scale, onset_scale, onset_scale * 5.0];
    // The main packet barely touches the first span and the body barely the
    // whole record, so alternating the two one-dimensional solves converges
    // in a few rounds.
    for _ in 0..4 {
        scales[MAIN] = solve(
            |s| raw(&filtered_whole, with(scales, MAIN, s)),
            params.whole_intensity,
            scales[MAIN],
        );
        scales[BODY] = solve(
            |s| raw(&filtered_span, with(scales, BODY, s)),
            params.first_span_intensity,
            scales[BODY],
        );
    }

    let motion = GroundMotion {
        dt_secs: dt,
        components_m_s2: combine(&parts, scales),
        source,
    };
    match check(params, &motion, trigger.is_ok()) {
        Ok(()) => Outcome::Met(motion),
        Err(why) => Outcome::Missed(Box::new((motion, why))),
    }
}
