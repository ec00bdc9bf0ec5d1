//! The editor application: its state, the actions menus and keys trigger, and the frame loop.

mod actions;
mod app_ui;
mod autosave;
mod editor_app;
mod launch;
mod layout_question;
mod new_document;
mod screenshot_request;
mod shortcuts;

pub use editor_app::{EditorApp, EditorOptions};
pub use launch::run_editor;
pub use layout_question::{LayoutAnswer, LayoutQuestion};
pub use new_document::new_document;
pub use screenshot_request::{ScreenshotRequest, save_png};

/// The tabs of the right-hand panel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SideTab {
    /// Exact values of the selection, or of the scenario.
    #[default]
    Properties,
    /// The record, its scaling and its plot.
    GroundMotion,
    /// Run controls and progress.
    Run,
    /// Results of the last run.
    Results,
    /// Problems found by the checks.
    Issues,
    /// A study's fragility curves and risk map.
    Studies,
}

/// Something that would lose unsaved edits, waiting for the user's answer.
#[derive(Clone, Debug, PartialEq)]
pub enum PendingAction {
    /// File → New.
    New,
    /// Open this file.
    Open(std::path::PathBuf),
    /// Show the Open dialog.
    OpenDialog,
    /// Quit.
    Quit,
}
