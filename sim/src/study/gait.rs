use serde::{Deserialize, Serialize};

/// Whether a varied operator stands or walks (MODEL.md §3.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Gait {
    /// Stands where placed: the scenario's route is dropped.
    Standing,
    /// Walks the scenario's route (waypoints and goal) once the floor shakes.
    Walking,
}

impl Gait {
    /// The name used in files and tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standing => "standing",
            Self::Walking => "walking",
        }
    }
}
