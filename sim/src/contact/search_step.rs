use super::ContactBody;
use crate::obstacle::ObstacleSet;

/// What one step's contact search looks at: the bodies as they are, those
/// of them taking part (all when `None`), the obstacles, and the step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SearchStep<'a> {
    pub(crate) bodies: &'a [ContactBody],
    pub(crate) participants: Option<&'a [bool]>,
    pub(crate) obstacles: &'a ObstacleSet,
    pub(crate) time_secs: f64,
    pub(crate) dt_secs: f64,
}
