use std::path::PathBuf;

use quakesway_sim::study::{CasePlan, LevelMeasure};
use serde::{Deserialize, Serialize};

/// `study.json` in a study's output directory: what `collect` needs to know
/// which cases to expect. Every shard writes the same one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StudyManifest {
    /// The study's name.
    pub name: String,
    /// The study file, absolute.
    pub study_file: PathBuf,
    /// How many cases the study has.
    pub cases: u64,
    /// What the levels measure.
    pub measure: LevelMeasure,
    /// The levels.
    pub levels: Vec<f64>,
    /// The base scenario's operators, in order.
    pub operators: Vec<String>,
}

impl StudyManifest {
    /// The manifest of a plan.
    pub fn of(plan: &CasePlan) -> Self {
        Self {
            name: plan.name.clone(),
            study_file: plan.study_path.clone(),
            cases: plan.len(),
            measure: plan.measure(),
            levels: plan.levels.clone(),
            operators: plan.base.operators.iter().map(|o| o.name.clone()).collect(),
        }
    }
}
