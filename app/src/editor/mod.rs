//! The scenario editor: a plan view of the room, editing tools, the ground-motion panel, background runs and their results.
//!
//! - [`document`]: what is saved (scenario and room) and the edits on it,
//!   apart from runtime state (selection, history, camera, runs).
//! - [`plan`]: the plan view, its tools and painting.
//! - [`panels`]: everything around the plan view, as thin `*_ui` functions.
//! - [`run`]: the run worker thread, its channels, and the frames kept for scrubbing.
//! - [`results`]: the Results tab's contacts table and what a contact caused.
//! - [`motion`]: the ground-motion preview.
//! - [`files`]: opening and saving, the file dialog, settings.
//! - [`study`]: a study's results, for the Studies tab and the plan's risk map.
//! - [`app`]: [`EditorApp`], tying them together.

pub mod app;
pub mod document;
pub mod files;
pub mod motion;
pub mod panels;
pub mod plan;
pub mod results;
pub mod run;
pub mod study;

pub use app::{EditorApp, EditorOptions, run_editor};
