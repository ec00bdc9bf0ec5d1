use glam::DVec3;

use super::{ContactKey, ContactLaw};

/// A contact found in this step, before its force (which takes the
/// contact's history, ContactSet::resolve).
#[derive(Clone, Copy, Debug)]
pub(super) struct Touch {
    pub(super) key: ContactKey,
    pub(super) overlap_m: f64,
    pub(super) normal: DVec3,
    pub(super) point_m: DVec3,
    pub(super) v_rel_m_s: DVec3,
    pub(super) law: ContactLaw,
}
