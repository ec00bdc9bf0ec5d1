//! quakesway-sim: the pure simulation core of quakesway.
//!
//! Operators modelled as pairs of cart-type double inverted pendulums with
//! balance control and walking, distinct-element contacts, ground motion, the
//! scenario schema and the runner. See `MODEL.md` for the physics. This crate
//! does no UI and no recording: results leave it as plain data or through
//! [`runner::FrameSink`].

pub mod contact;
pub mod control;
pub mod ground_motion;
pub mod injury;
pub mod obstacle;
pub mod operator;
mod parallel;
pub mod runner;
pub mod scenario;
pub mod study;
pub mod walking;
