//! The Studies tab's runtime state: a study's results opened from their folder, and the risk map the plan view overlays.

mod study_view;

pub use study_view::StudyView;
