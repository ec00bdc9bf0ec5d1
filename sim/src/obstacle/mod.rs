//! Obstacles: walls and furniture as boxes in a rapier3d collider set, queried for particle contacts (MODEL.md §4).

mod obstacle_box;
mod obstacle_set;
mod surface_contact;

pub use obstacle_box::{ObstacleBox, ObstacleKind};
pub use obstacle_set::ObstacleSet;
pub use surface_contact::SurfaceContact;
