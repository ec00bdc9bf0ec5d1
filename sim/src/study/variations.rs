use serde::{Deserialize, Serialize};

use super::{Distribution, Gait, HeadingVariation, PositionGrid, StatureDistribution};

/// What varies between the operators of one record and level. Each list
/// left empty is one value: the scenario's own.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Variations {
    /// The operators that headings, gaits, statures and delays apply to, by
    /// name; empty: every operator.
    #[serde(default)]
    pub operators: Vec<String>,
    /// Start grids; a case moves one operator to one point of one grid.
    #[serde(default)]
    pub positions: Vec<PositionGrid>,
    /// Headings.
    #[serde(default)]
    pub headings: Vec<HeadingVariation>,
    /// Standing, walking the scenario's route, or both.
    #[serde(default)]
    pub gaits: Vec<Gait>,
    /// Stature drawn per operator and draw (MODEL.md §2.4).
    #[serde(default)]
    pub stature: Option<StatureDistribution>,
    /// Reaction delay drawn per operator and draw, s (MODEL.md §3.2).
    #[serde(default)]
    pub reaction_delay_secs: Option<Distribution>,
    /// How many draws of stature and delay; each draw is a case. Draw `k`
    /// gives the same people at every record and level.
    #[serde(default = "Variations::default_draws")]
    pub draws: u32,
    /// Seed of the draws.
    #[serde(default)]
    pub seed: u64,
}

impl Variations {
    fn default_draws() -> u32 {
        1
    }
}

impl Default for Variations {
    fn default() -> Self {
        Self {
            operators: Vec::new(),
            positions: Vec::new(),
            headings: Vec::new(),
            gaits: Vec::new(),
            stature: None,
            reaction_delay_secs: None,
            draws: Self::default_draws(),
            seed: 0,
        }
    }
}
