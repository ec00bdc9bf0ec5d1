use std::path::PathBuf;

/// What a save may do to the room's own layout file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayoutWrite {
    /// Leave it alone: a changed room stops the save, which then reports
    /// [`Saved::LayoutChanged`] and writes nothing.
    Ask,
    /// Write the changed room into it, for every scenario that uses it.
    Update,
}

/// What a save did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Saved {
    /// Written.
    Done,
    /// Nothing was written: the room changed and lives in a layout file of its
    /// own, which other scenarios may use. The caller asks the user.
    LayoutChanged {
        /// The layout file.
        layout_path: PathBuf,
        /// Other scenario files in the scenario's folder that use it.
        users: Vec<PathBuf>,
    },
}
