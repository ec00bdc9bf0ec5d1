use std::path::{Path, PathBuf};

use quakesway_sim::scenario::{DocumentFormat, parse_document, read_text, write_document};
use serde::{Deserialize, Serialize};

use crate::editor::document::Snap;
use crate::output::write_atomically;

/// Editor preferences kept between sessions, in the user's config folder.
/// Every field has a default, so files from older versions keep loading.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EditorSettings {
    /// Most recently opened or saved files, newest first.
    pub recent_files: Vec<PathBuf>,
    /// Grid and angle snapping.
    pub snap: Snap,
    /// Whether the frame-time overlay is shown.
    pub show_debug_overlay: bool,
    /// Whether a run streams to the Rerun viewer as it goes.
    pub stream_to_rerun: bool,
}

impl Default for EditorSettings {
    fn default() -> Self {
        Self {
            recent_files: Vec::new(),
            snap: Snap::default(),
            show_debug_overlay: true,
            stream_to_rerun: false,
        }
    }
}

impl EditorSettings {
    /// At most this many recent files are listed.
    pub const MAX_RECENT: usize = 10;

    /// `editor.ron` in the user's config folder (e.g. `~/.config/quakesway`).
    pub fn default_path() -> Option<PathBuf> {
        project_dirs().map(|d| d.config_dir().join("editor.ron"))
    }

    /// The settings in `path`; defaults when it is missing or unreadable,
    /// since preferences are never worth refusing to start over.
    pub fn load(path: &Path) -> Self {
        read_text(path)
            .ok()
            .and_then(|text| parse_document(&text, DocumentFormat::Ron, path).ok())
            .unwrap_or_default()
    }

    /// Writes the settings to `path`, creating its folder.
    pub fn save(&self, path: &Path) -> anyhow::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        write_atomically(path, write_document(self, DocumentFormat::Ron).as_bytes())
    }

    /// Puts `path` first in the recent files.
    pub fn note_recent(&mut self, path: &Path) {
        let path = path.to_owned();
        self.recent_files.retain(|p| *p != path);
        self.recent_files.insert(0, path);
        self.recent_files.truncate(Self::MAX_RECENT);
    }
}

/// quakesway's folders for the user's settings and data, where the platform
/// has them.
pub(super) fn project_dirs() -> Option<directories::ProjectDirs> {
    directories::ProjectDirs::from("", "", "quakesway")
}

#[cfg(test)]
mod tests {
    use super::EditorSettings;

    #[test]
    fn settings_round_trip_and_tolerate_missing_fields() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("editor.ron");
        let mut s = EditorSettings::default();
        s.note_recent(std::path::Path::new("/a.ron"));
        s.note_recent(std::path::Path::new("/b.ron"));
        s.note_recent(std::path::Path::new("/a.ron"));
        s.save(&path).unwrap();
        let loaded = EditorSettings::load(&path);
        assert_eq!(loaded, s);
        assert_eq!(loaded.recent_files[0], std::path::Path::new("/a.ron"));
        std::fs::write(&path, "EditorSettings(show_debug_overlay: false)").unwrap();
        let partial = EditorSettings::load(&path);
        assert!(!partial.show_debug_overlay);
        assert!(partial.recent_files.is_empty());
    }
}
