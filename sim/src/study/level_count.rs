use serde::{Deserialize, Serialize};

/// Outcomes at one level: of `trials` cases, `events` had the outcome
/// (fell, or were hurt at least so badly).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LevelCount {
    /// The level, in the study's measure.
    pub level: f64,
    /// Cases at the level.
    pub trials: u64,
    /// Cases with the outcome.
    pub events: u64,
}
