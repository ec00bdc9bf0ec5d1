use glam::DVec3;

/// What the contact search needs to know about one operator's body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactBody {
    /// Particle centres (head, hip, foot), m.
    pub position_m: [DVec3; 3],
    /// Particle velocities relative to the floor, m/s.
    pub velocity_m_s: [DVec3; 3],
    /// Particle radii, m.
    pub radius_m: [f64; 3],
    /// Apparent mass at each particle, kg (MODEL.md §4).
    pub apparent_mass_kg: [f64; 3],
    /// Whether the head and hip can touch the floor, and whether the body still moves.
    pub posture: Posture,
}

/// How a body takes part in contacts (MODEL.md §3.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Posture {
    /// Standing or walking: the feet stand on the floor by construction.
    Upright,
    /// Falling: the head and hip may hit the floor.
    Falling,
    /// Lying on the floor, frozen: an infinitely heavy obstacle for the others.
    Down,
}
