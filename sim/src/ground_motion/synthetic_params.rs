//! Parameters of the synthetic record generator (MODEL.md §5 "Synthetic record").
//!
//! All the numbers that shape the built-in `tohoku-like` record live here, in
//! one struct, so that re-tuning it is a matter of editing
//! [`SyntheticParams::tohoku_like`] and re-running the synthetic tests.

use serde::{Deserialize, Serialize};

/// The Kanai-Tajimi ground filter with a Clough-Penzien low-cut.
///
/// White noise through `H_KT(ω) = (ω_g² + 2iζ_gω_gω) / (ω_g² − ω² + 2iζ_gω_gω)`
/// (a soil layer with its own frequency and damping) and then the
/// Clough-Penzien high-pass `H_CP(ω) = −ω² / (ω_f² − ω² + 2iζ_fω_fω)`, which
/// removes the very low frequencies that would make velocity and displacement
/// drift.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundFilter {
    /// Kanai-Tajimi ground frequency `ω_g / 2π`, Hz.
    pub ground_freq_hz: f64,
    /// Kanai-Tajimi ground damping ratio `ζ_g`.
    pub ground_damping: f64,
    /// Clough-Penzien low-cut frequency `ω_f / 2π`, Hz.
    pub low_cut_freq_hz: f64,
    /// Clough-Penzien damping ratio `ζ_f`.
    pub low_cut_damping: f64,
}

/// A packet's amplitude envelope (Jennings type, with compact support).
///
/// Zero before `start_secs`; rises as `((t − start) / rise)²`; 1 for
/// `plateau_secs`; then decays as `exp(−(t − t_decay) / decay_secs)` and is
/// tapered by a half cosine over the last `taper_secs` before `end_secs`;
/// zero after. Exactly zero outside `[start_secs, end_secs]`, so the record is
/// still there and calibrating one packet cannot disturb another.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Envelope {
    /// Start of the packet, s.
    pub start_secs: f64,
    /// Quadratic rise time, s.
    pub rise_secs: f64,
    /// Full-amplitude time, s.
    pub plateau_secs: f64,
    /// Exponential decay time constant, s.
    pub decay_secs: f64,
    /// End of the packet, s.
    pub end_secs: f64,
    /// Length of the final cosine taper, s.
    pub taper_secs: f64,
}

impl Envelope {
    /// The envelope at time `t_secs`, in [0, 1].
    pub fn at(&self, t_secs: f64) -> f64 {
        if !(t_secs > self.start_secs && t_secs < self.end_secs) {
            return 0.0;
        }
        let since = t_secs - self.start_secs;
        let decay_start = self.rise_secs + self.plateau_secs;
        let shape = if since < self.rise_secs {
            (since / self.rise_secs).powi(2)
        } else if since < decay_start {
            1.0
        } else {
            (-(since - decay_start) / self.decay_secs).exp()
        };
        let to_end = self.end_secs - t_secs;
        let taper = if to_end < self.taper_secs {
            0.5 * (1.0 - (std::f64::consts::PI * to_end / self.taper_secs).cos())
        } else {
            1.0
        };
        shape * taper
    }
}

/// One wave packet: its envelope and its ground filter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PacketParams {
    /// Amplitude envelope.
    pub envelope: Envelope,
    /// Filter shaping the white noise.
    pub filter: GroundFilter,
}

/// Everything that shapes and calibrates a synthetic record.
///
/// Generation (see [`super::synthetic()`]): for each packet and component,
/// seeded Gaussian white noise is filtered ([`GroundFilter`]), normalized to
/// unit standard deviation, multiplied by the envelope and by the component
/// gain. The first packet is split at `onset_split_secs` into an onset part
/// and a body part (a smooth hand-over), each scaled on its own; every part is
/// baseline-corrected on its own. Calibration, deterministic for a seed:
/// the onset is scaled so that a running-maximum composite sample within
/// `trigger_window_secs` (the one nearest `trigger_target_secs`) is exactly
/// the first to reach `trigger_threshold_m_s2`; the body so that the record's
/// first `first_span_secs` have unrounded JMA intensity `first_span_intensity`;
/// the main packet so that the whole record has `whole_intensity`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SyntheticParams {
    /// Sampling rate, Hz.
    pub sample_rate_hz: f64,
    /// Record length, s.
    pub duration_secs: f64,
    /// The moderate first packet (the one the walking trigger sees).
    pub first_packet: PacketParams,
    /// The strongest packet, after `first_span_secs`.
    pub main_packet: PacketParams,
    /// Relative amplitude of the [east, north, up] components (vertical weaker).
    pub component_gains: [f64; 3],
    /// Composite acceleration that triggers walking, m/s² (60 cm/s², MODEL.md §7).
    pub trigger_threshold_m_s2: f64,
    /// When the trigger should fire, s (29.7 s in the paper).
    pub trigger_target_secs: f64,
    /// Window in which the calibrated trigger sample must lie, s.
    pub trigger_window_secs: (f64, f64),
    /// The first packet's onset hands over to its body between these times, s.
    /// Must start at or after the trigger window's end, so that scaling the
    /// body cannot move the trigger.
    pub onset_split_secs: (f64, f64),
    /// The span the paper's cases use, s (0-62 s).
    pub first_span_secs: f64,
    /// Unrounded JMA intensity aimed at for the first span (mid 5弱: 4.75 → 4.7).
    pub first_span_intensity: f64,
    /// Unrounded JMA intensity aimed at for the whole record (mid 6強 band: 6.25 → 6.2).
    pub whole_intensity: f64,
    /// Sample streams tried (ChaCha stream numbers 0, 1, …) before giving up on
    /// a seed whose noise gives no usable trigger sample.
    pub max_attempts: u64,
}

impl SyntheticParams {
    /// The `tohoku-like` preset: a long two-packet subduction-like record,
    /// after the 2011 records in Miyagi (a first packet peaking around 40 s, the
    /// strongest one around 80-100 s), 100 Hz, 190 s.
    pub fn tohoku_like() -> SyntheticParams {
        SyntheticParams {
            sample_rate_hz: 100.0,
            duration_secs: 190.0,
            first_packet: PacketParams {
                envelope: Envelope {
                    start_secs: 18.0,
                    rise_secs: 18.0,
                    plateau_secs: 8.0,
                    decay_secs: 6.0,
                    end_secs: 68.0,
                    taper_secs: 8.0,
                },
                filter: GroundFilter {
                    ground_freq_hz: 2.5,
                    ground_damping: 0.6,
                    low_cut_freq_hz: 0.25,
                    low_cut_damping: 0.6,
                },
            },
            main_packet: PacketParams {
                envelope: Envelope {
                    start_secs: 52.0,
                    rise_secs: 34.0,
                    plateau_secs: 14.0,
                    decay_secs: 22.0,
                    end_secs: 188.0,
                    taper_secs: 10.0,
                },
                filter: GroundFilter {
                    ground_freq_hz: 1.8,
                    ground_damping: 0.5,
                    low_cut_freq_hz: 0.2,
                    low_cut_damping: 0.6,
                },
            },
            component_gains: [0.9, 1.0, 0.5],
            trigger_threshold_m_s2: 0.6,
            trigger_target_secs: 29.7,
            trigger_window_secs: (29.4, 30.0),
            onset_split_secs: (30.0, 34.0),
            first_span_secs: 62.0,
            first_span_intensity: 4.75,
            whole_intensity: 6.25,
            max_attempts: 64,
        }
    }
}
