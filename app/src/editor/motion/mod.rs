//! The ground motion as the editor previews it: loaded in the background, with peaks, intensity and a decimated plot.

mod motion_preview;
mod motion_stats;

pub use motion_preview::MotionPreview;
pub use motion_stats::{MotionStats, motion_as_run};
