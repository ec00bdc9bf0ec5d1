use glam::{DQuat, DVec3};
use rapier3d_f64::parry::query::{self, DefaultQueryDispatcher};
use rapier3d_f64::parry::shape::Ball;
use rapier3d_f64::prelude::{
    Aabb, BroadPhaseBvh, ColliderBuilder, ColliderHandle, ColliderSet, IntegrationParameters, Pose, QueryFilter,
    RigidBodySet,
};

use super::{ObstacleBox, SurfaceContact};

/// The room's walls and furniture, held as rapier3d colliders for geometry
/// queries only: rapier does no dynamics here (MODEL.md §4).
///
/// The geometry is built once from the layout; the floor frame is rigid, so it
/// never moves.
pub struct ObstacleSet {
    boxes: Vec<ObstacleBox>,
    colliders: ColliderSet,
    handles: Vec<ColliderHandle>,
    /// Each obstacle's bounding box, in index order.
    bounds: Vec<Aabb>,
    broad_phase: BroadPhaseBvh,
    bodies: RigidBodySet,
}

impl ObstacleSet {
    /// How far beyond its radius a sphere must be from an obstacle's bounding
    /// box for [`Self::sphere_contact`] to answer without parry, m: far above
    /// the rounding of coordinates of a room (1e-15 m), far below any
    /// distance that matters.
    const BOUNDS_SLACK_M: f64 = 1e-9;

    /// Builds the colliders for `boxes`.
    pub fn new(boxes: Vec<ObstacleBox>) -> Self {
        let mut colliders = ColliderSet::new();
        let mut broad_phase = BroadPhaseBvh::new();
        let params = IntegrationParameters::default();
        let mut bounds = Vec::with_capacity(boxes.len());
        let handles: Vec<_> = boxes
            .iter()
            .enumerate()
            .map(|(index, b)| {
                let pose = Pose::from_parts(b.centre_m, DQuat::from_rotation_z(b.yaw_rad));
                let collider = ColliderBuilder::cuboid(b.half_extents_m.x, b.half_extents_m.y, b.half_extents_m.z)
                    .position(pose)
                    .user_data(index as u128)
                    .build();
                let aabb = collider.compute_aabb();
                bounds.push(aabb);
                let handle = colliders.insert(collider);
                broad_phase.set_aabb(&params, handle, aabb);
                handle
            })
            .collect();
        Self {
            boxes,
            colliders,
            handles,
            bounds,
            broad_phase,
            bodies: RigidBodySet::new(),
        }
    }

    /// The obstacles, in index order.
    pub fn boxes(&self) -> &[ObstacleBox] {
        &self.boxes
    }

    /// Whether there are no obstacles.
    pub fn is_empty(&self) -> bool {
        self.boxes.is_empty()
    }

    /// Appends to `out` the indices of every obstacle whose bounding box comes
    /// within `reach_m` of a sphere, in index order: a conservative candidate
    /// list from rapier's BVH.
    pub fn candidates_near(&self, centre_m: DVec3, reach_m: f64, out: &mut Vec<usize>) {
        let start = out.len();
        let pipeline = self.broad_phase.as_query_pipeline(
            &DefaultQueryDispatcher,
            &self.bodies,
            &self.colliders,
            QueryFilter::default(),
        );
        let half = DVec3::splat(reach_m);
        let aabb = Aabb::new(centre_m - half, centre_m + half);
        out.extend(
            pipeline
                .intersect_aabb_conservative(aabb)
                .map(|(_, collider)| collider.user_data as usize),
        );
        // Deterministic order, whatever the tree's traversal order.
        out[start..].sort_unstable();
    }

    /// The contact of a sphere with obstacle `index`, if it touches
    /// (overlap > 0), from parry's contact query.
    pub fn sphere_contact(&self, index: usize, centre_m: DVec3, radius_m: f64) -> Option<SurfaceContact> {
        // Most spheres asked about are near an obstacle, not in it (the
        // neighbour lists' skin, step control's reach): one clear of the
        // bounding box by more than rounding is clear of the box, and
        // parry's query (some 800 instructions) would say so too.
        let bounds = self.bounds.get(index)?;
        let outside = (bounds.mins - centre_m).max(centre_m - bounds.maxs).max(DVec3::ZERO);
        let clear_m = radius_m + Self::BOUNDS_SLACK_M;
        if outside.length_squared() > clear_m * clear_m {
            return None;
        }
        let collider = self.colliders.get(*self.handles.get(index)?)?;
        let ball = Ball::new(radius_m);
        let ball_pose = Pose::from_translation(centre_m);
        let contact = query::contact(&ball_pose, &ball, collider.position(), collider.shape(), 0.0).ok()??;
        if contact.dist >= 0.0 {
            return None;
        }
        Some(SurfaceContact {
            obstacle: index,
            overlap_m: -contact.dist,
            // normal1 points from the ball towards the box.
            normal: -contact.normal1,
            point_m: contact.point2,
        })
    }

    /// Every obstacle a sphere touches, in index order.
    pub fn sphere_contacts(&self, centre_m: DVec3, radius_m: f64) -> Vec<SurfaceContact> {
        let mut candidates = Vec::new();
        self.candidates_near(centre_m, radius_m, &mut candidates);
        candidates
            .into_iter()
            .filter_map(|index| self.sphere_contact(index, centre_m, radius_m))
            .collect()
    }
}

impl std::fmt::Debug for ObstacleSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ObstacleSet")
            .field("boxes", &self.boxes)
            .finish_non_exhaustive()
    }
}
