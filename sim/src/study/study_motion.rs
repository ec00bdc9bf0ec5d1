use serde::{Deserialize, Serialize};

use crate::ground_motion::{RecordFormat, SyntheticPreset};

/// Ground motions of a study, before expansion into records (MODEL.md §5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum StudyMotion {
    /// One record from its files, relative to the study file (one per
    /// component for K-NET and `.AT2`, one for JMA and plain CSV).
    Record {
        /// The files.
        files: Vec<String>,
        /// The format, when detection from the content is not wanted.
        #[serde(default)]
        format: Option<RecordFormat>,
        /// The part of the record to use, `[start, end]` s.
        #[serde(default)]
        window_secs: Option<[f64; 2]>,
    },
    /// Every subdirectory of this directory (relative to the study file) is
    /// one record made of all the files in it, in name order; files directly
    /// in the directory (a README) are not records.
    Directory {
        /// The directory.
        path: String,
        /// The format, when detection from the content is not wanted.
        #[serde(default)]
        format: Option<RecordFormat>,
        /// The part of each record to use, `[start, end]` s.
        #[serde(default)]
        window_secs: Option<[f64; 2]>,
    },
    /// The seeded synthetic generator, one record per seed.
    Synthetic {
        /// Which preset.
        preset: SyntheticPreset,
        /// The seeds.
        seeds: Vec<u64>,
        /// The part of each record to use, `[start, end]` s.
        #[serde(default)]
        window_secs: Option<[f64; 2]>,
    },
}
