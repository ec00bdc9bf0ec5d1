use quakesway_sim::runner::{GroundMotionSummary, OperatorSummary};
use quakesway_sim::study::{OperatorCoordinates, StudyCase};
use serde::{Deserialize, Serialize};

/// What one case of a study left: its coordinates, and either every
/// operator's summary or why it failed. One JSON file per case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// The case.
    pub case: StudyCase,
    /// How the case set up each operator, in scenario order.
    pub operators: Vec<OperatorCoordinates>,
    /// `None` when the case finished; otherwise why it failed.
    pub failure: Option<String>,
    /// The floor's motion as used.
    pub ground_motion: Option<GroundMotionSummary>,
    /// Each operator's summary, in scenario order (empty when failed).
    pub summaries: Vec<OperatorSummary>,
}

impl CaseResult {
    /// `finished` or `failed`.
    pub fn status(&self) -> &'static str {
        if self.failure.is_some() { "failed" } else { "finished" }
    }
}
