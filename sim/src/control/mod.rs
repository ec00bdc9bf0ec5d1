//! Balance control: LQR gains, effort limits and the step-out limit (MODEL.md §3.1, §3.3).

mod error;
mod linear_plane;
mod lqr;
mod plane_controller;

pub use error::ControlError;
pub use linear_plane::LinearPlane;
pub use lqr::{Lqr, solve_care};
pub use plane_controller::{ControlOutput, PlaneController};
