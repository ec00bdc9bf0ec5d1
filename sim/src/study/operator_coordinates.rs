use serde::{Deserialize, Serialize};

use crate::operator::Stature;

/// One operator as a case sets them up: what the results table lists next
/// to the operator's summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OperatorCoordinates {
    /// Name.
    pub name: String,
    /// Whether the study's variations apply to this operator.
    pub varied: bool,
    /// Where the CoP starts, m.
    pub start_m: [f64; 2],
    /// The position grid's cell, for the operator a case places on one.
    pub cell: Option<[u32; 2]>,
    /// Initial heading, degrees, if set.
    pub heading_deg: Option<f64>,
    /// Standing or walking.
    pub gait: super::Gait,
    /// Height and mass, if scaled.
    pub stature: Option<Stature>,
    /// Reaction delay, s.
    pub reaction_delay_secs: f64,
}
