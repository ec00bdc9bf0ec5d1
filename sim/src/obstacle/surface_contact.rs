use glam::DVec3;

/// A particle touching an obstacle's surface (MODEL.md §4: `Ri > d`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceContact {
    /// Index of the obstacle in its [`super::ObstacleSet`].
    pub obstacle: usize,
    /// Normal overlap `δn = Ri − d`, m (positive when touching).
    pub overlap_m: f64,
    /// Unit normal from the surface towards the particle centre.
    pub normal: DVec3,
    /// The contact point on the surface, m.
    pub point_m: DVec3,
}
