//! quakesway-app: the `quakesway` binary's parts: the headless command line,
//! the run outputs, the Rerun recording and the scenario editor.
//!
//! They live in a library so that the end-to-end tests in `tests/` can drive
//! them directly.

pub mod cli;
pub mod editor;
pub mod output;
pub mod recording;
