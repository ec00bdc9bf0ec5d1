//! Runs in the background: the worker thread, its channels and commands, the frames kept for scrubbing, and the UI's view of a run.

mod frame_store;
mod rerun_output;
mod run_handle;
mod run_messages;
mod run_output;
mod run_view;
mod run_worker;

pub use frame_store::FrameStore;
pub use rerun_output::viewer_install_hint;
pub use run_handle::RunHandle;
pub use run_messages::{Command, RunOptions, RunProgress, RunRequest, RunResult, WorkerMessage};
pub use run_output::RunOutput;
pub use run_view::{RunStatus, RunView};
pub use run_worker::{RESULT_FILES, SCRATCH_PREFIX, copy_atomically, export_files};
