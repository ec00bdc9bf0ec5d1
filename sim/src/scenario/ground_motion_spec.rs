use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::ground_motion::{GroundMotion, GroundMotionError, RecordFormat, SyntheticPreset, load_record, synthetic};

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

impl GroundMotionSpec {
    /// A synthetic record, unscaled, on the floor's own axes, in the window
    /// given (or whole).
    pub fn synthetic(preset: SyntheticPreset, seed: u64, window_secs: Option<[f64; 2]>) -> Self {
        Self {
            source: GroundMotionSource::Synthetic { preset, seed },
            scale: Scaling::None,
            axis_rotation_deg: 0.0,
            window_secs,
        }
    }

    /// The record as a run uses it, but whole: loaded (files relative to
    /// `base`), scaled, and rotated onto the floor axes (MODEL.md §5).
    pub fn load_unwindowed(&self, base: &Path) -> Result<GroundMotion, GroundMotionError> {
        let motion = match &self.source {
            GroundMotionSource::Record { files, format } => {
                let paths: Vec<PathBuf> = files.iter().map(|f| base.join(f)).collect();
                load_record(&paths, *format)?
            }
            GroundMotionSource::Synthetic { preset, seed } => synthetic(*preset, *seed)?,
            GroundMotionSource::Still => GroundMotion {
                dt_secs: 0.01,
                components_m_s2: [vec![0.0; 2], vec![0.0; 2], vec![0.0; 2]],
                source: "still floor".to_owned(),
            },
        };
        let motion = match self.scale {
            Scaling::None => motion,
            Scaling::Factor(f) => motion.scaled(f),
            Scaling::PgaGal(gal) => motion.scaled_to_pga(gal * 0.01)?,
            Scaling::JmaIntensity(i) => motion.scaled_to_jma_intensity(i)?,
        };
        Ok(motion.rotated_onto_floor(self.axis_rotation_deg.to_radians()))
    }

    /// The record exactly as a run uses it: [`Self::load_unwindowed`], then
    /// the window, re-origined to its start.
    pub fn load(&self, base: &Path) -> Result<GroundMotion, GroundMotionError> {
        let motion = self.load_unwindowed(base)?;
        Ok(match self.window_secs {
            Some([start, end]) => motion.windowed(start, end),
            None => motion,
        })
    }
}
