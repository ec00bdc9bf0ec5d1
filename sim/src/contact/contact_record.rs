use glam::DVec3;

use super::ContactKey;

/// The history a contact carries from step to step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct ContactRecord {
    pub(super) key: ContactKey,
    pub(super) spring_m: DVec3,
    pub(super) started_secs: f64,
    pub(super) peak_force_n: f64,
    pub(super) peak_secs: f64,
}
