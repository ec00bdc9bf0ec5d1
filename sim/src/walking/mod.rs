//! Walking: the CoP reference moving along an operator's route (MODEL.md §3.2).

mod route_follower;

pub use route_follower::{RouteFollower, RouteReference};
