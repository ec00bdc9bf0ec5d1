//! Files: opening and saving scenarios and layouts, the file dialog, recent files and other settings.

mod document_files;
mod editor_settings;
mod file_dialog;
mod recovery;
mod relative_path;
mod saved;

pub use document_files::{DocumentFiles, Opened};
pub use editor_settings::EditorSettings;
pub use file_dialog::{DialogOutcome, DialogPurpose, FileDialog};
pub use recovery::{Recovery, RecoveryStore, process_is_running};
pub use relative_path::{normalised, relative_path};
pub use saved::{LayoutWrite, Saved};
