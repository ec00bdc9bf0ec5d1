use serde::{Deserialize, Serialize};

use super::Distribution;

/// How a study draws each varied operator's height and mass (MODEL.md §2.4:
/// the body is scaled from 1.70 m, 65 kg to the drawn stature).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StatureDistribution {
    /// Standing height, m.
    pub height_m: Distribution,
    /// Body mass, kg.
    pub mass_kg: Distribution,
}
