use serde::{Deserialize, Serialize};

use super::{Gait, GridPoint, HeadingVariation};

/// One case of a study: its place in each dimension. The same id is the
/// same run on every machine, for the same study file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StudyCase {
    /// Index in the study's case order.
    pub id: u64,
    /// The record, as [`super::MotionCase::label`].
    pub motion: String,
    /// The level, in the study's measure.
    pub level: f64,
    /// Building orientation, degrees.
    pub axis_rotation_deg: f64,
    /// The operator placed on a grid, if positions vary.
    pub position: Option<GridPoint>,
    /// The heading of the varied operators, if headings vary.
    pub heading: Option<HeadingVariation>,
    /// The gait of the varied operators, if gaits vary.
    pub gait: Option<Gait>,
    /// Which draw of stature and delay.
    pub draw: u32,
}
