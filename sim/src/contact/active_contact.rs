use glam::DVec3;

use super::ContactKey;

/// A contact in one step, as frames and recordings show it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActiveContact {
    /// Who touches whom.
    pub key: ContactKey,
    /// Contact point, m: the middle of the overlap between two particles, the
    /// surface point of an obstacle or the floor.
    pub point_m: DVec3,
    /// Unit normal, pointing towards the first particle.
    pub normal: DVec3,
    /// Normal overlap, m.
    pub overlap_m: f64,
    /// Force on the first particle, N, floor frame (the second feels the opposite).
    pub force_n: DVec3,
    /// Whether the contact slides (Coulomb cap active).
    pub sliding: bool,
    /// How fast the parties close along the normal, m/s (positive when
    /// approaching, negative when separating): what tells an impact from a
    /// body resting on something.
    pub closing_speed_m_s: f64,
}

/// A contact beginning or ending.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactEvent {
    /// When, s.
    pub secs: f64,
    /// Who touches whom.
    pub key: ContactKey,
    /// Start or end.
    pub kind: ContactEventKind,
    /// Where it began, m (zero for an end).
    pub point_m: DVec3,
    /// At a start, how fast the parties were closing along the normal, m/s
    /// (positive when approaching); zero for an end. For the floor this is
    /// the impact speed of MODEL.md §3.4.
    pub normal_speed_m_s: f64,
}

/// Whether a contact began or ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactEventKind {
    /// The particles (or the particle and the surface) began to overlap.
    Started,
    /// They separated.
    Ended {
        /// When the contact began, s.
        started_secs: f64,
        /// Largest force magnitude during the contact, N.
        peak_force_n: f64,
        /// When that peak came, s.
        peak_secs: f64,
    },
}
