use std::path::Path;

use serde::{Deserialize, Serialize};

use super::{Levels, StudyMotion, Variations};
use crate::scenario::{DocumentFormat, ScenarioError, parse_document, read_text};

/// A risk study: one scenario run over records, levels, building
/// orientations and variations of its operators. The cases are the
/// Cartesian product of these, in a stable order (see [`super::CasePlan`]).
///
/// The shipped format is RON with comments; JSON is accepted for `.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Study {
    /// Short name used in reports; defaults to the file name.
    #[serde(default)]
    pub name: String,
    /// What the study asks.
    #[serde(default)]
    pub description: String,
    /// The base scenario file, relative to the study file: room, operators
    /// and numerics. Its ground motion is replaced by each case's.
    pub scenario: String,
    /// The records.
    pub ground_motions: Vec<StudyMotion>,
    /// The levels every record is scaled to.
    pub levels: Levels,
    /// Building orientations, degrees (MODEL.md §5); empty: the scenario's.
    #[serde(default)]
    pub axis_rotations_deg: Vec<f64>,
    /// Simulated time of each case, s; by default each record's (windowed) length.
    #[serde(default)]
    pub duration_secs: Option<f64>,
    /// What varies among the operators.
    #[serde(default)]
    pub variations: Variations,
}

impl Study {
    /// Reads and parses a study file (RON, or JSON for `.json`): syntax and
    /// field names only; [`super::CasePlan::new`] checks the rest.
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = read_text(path)?;
        parse_document(&text, DocumentFormat::of_path(path), path)
    }
}
