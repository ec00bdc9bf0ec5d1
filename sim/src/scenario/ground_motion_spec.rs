use serde::{Deserialize, Serialize};

use crate::ground_motion::{RecordFormat, SyntheticPreset};

/// The floor's motion as a scenario describes it (MODEL.md §5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GroundMotionSpec {
    /// Where the record comes from.
    pub source: GroundMotionSource,
    /// How to scale it.
    #[serde(default)]
    pub scale: Scaling,
    /// Building orientation: the floor's +x axis is this many degrees
    /// counter-clockwise from geographic east.
    #[serde(default)]
    pub axis_rotation_deg: f64,
    /// The part of the record to use, `[start, end]` in s of record time;
    /// simulation time 0 is the window's start.
    #[serde(default)]
    pub window_secs: Option<[f64; 2]>,
}

/// The source of a ground motion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum GroundMotionSource {
    /// Recorded files, relative to the scenario file. K-NET/KiK-net and PEER
    /// `.AT2` hold one component per file, oriented by their own headers; JMA
    /// and plain CSV files hold all three.
    Record {
        /// The files.
        files: Vec<String>,
        /// The format, when detection from the content is not wanted.
        #[serde(default)]
        format: Option<RecordFormat>,
    },
    /// The seeded synthetic generator (MODEL.md §5).
    Synthetic {
        /// Which preset.
        preset: SyntheticPreset,
        /// Random seed; the same seed gives the same record, bit for bit.
        #[serde(default = "GroundMotionSource::default_seed")]
        seed: u64,
    },
    /// A floor that does not move.
    Still,
}

impl GroundMotionSource {
    fn default_seed() -> u64 {
        crate::ground_motion::DEFAULT_SEED
    }
}

/// How a record is scaled before use (MODEL.md §5).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum Scaling {
    /// As recorded.
    #[default]
    None,
    /// Multiplied by a factor.
    Factor(f64),
    /// So that the largest single-component peak is this many gal (cm/s²).
    PgaGal(f64),
    /// So that the JMA instrumental intensity of the whole record (before
    /// windowing) is this value.
    JmaIntensity(f64),
}
