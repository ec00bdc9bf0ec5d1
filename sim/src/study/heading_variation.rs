use serde::{Deserialize, Serialize};

/// A heading given to the varied operators.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub enum HeadingVariation {
    /// Turned this many degrees counter-clockwise from the operator's heading in the scenario.
    Turn(f64),
    /// Facing this many degrees counter-clockwise from the floor's +x.
    Face(f64),
}

impl HeadingVariation {
    /// The heading, degrees, for an operator whose scenario heading is `base_deg`.
    pub fn heading_deg(self, base_deg: f64) -> f64 {
        match self {
            Self::Turn(d) => base_deg + d,
            Self::Face(d) => d,
        }
    }

    /// A short label, `turn 90` or `face 0`.
    pub fn label(self) -> String {
        match self {
            Self::Turn(d) => format!("turn {d}"),
            Self::Face(d) => format!("face {d}"),
        }
    }
}
