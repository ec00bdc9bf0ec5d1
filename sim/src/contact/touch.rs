use glam::DVec3;

use super::{ContactForce, ContactKey, ContactLaw};

/// A contact found in this step, with its force.
#[derive(Clone, Copy, Debug)]
pub(super) struct Touch {
    pub(super) key: ContactKey,
    pub(super) overlap_m: f64,
    pub(super) normal: DVec3,
    pub(super) point_m: DVec3,
    pub(super) v_rel_m_s: DVec3,
    /// Whether the contact is new in this step.
    pub(super) onset: bool,
    /// Its force in this step.
    pub(super) force: ContactForce,
    /// Its tangential spring after this step, m.
    pub(super) spring_m: DVec3,
}

/// A contact as the search finds it, before its force.
pub(super) struct Found {
    pub(super) key: ContactKey,
    pub(super) overlap_m: f64,
    pub(super) normal: DVec3,
    pub(super) point_m: DVec3,
    pub(super) v_rel_m_s: DVec3,
    pub(super) law: ContactLaw,
}
