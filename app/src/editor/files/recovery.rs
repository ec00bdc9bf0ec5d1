use std::path::{Path, PathBuf};

use anyhow::Context as _;
use quakesway_sim::scenario::{DocumentFormat, Scenario, parse_document, read_text, write_document};
use serde::{Deserialize, Serialize};

use crate::editor::document::Document;
use crate::output::write_atomically;

/// Unsaved edits as the autosave keeps them: enough to rebuild the document
/// after a crash or a kill, and to find the file they belong to.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Recovery {
    /// The editor process that wrote it.
    pub pid: u32,
    /// The scenario file the edits belong to; `None` for one never saved.
    pub scenario_path: Option<PathBuf>,
    /// The scenario as edited, with its room written in.
    pub scenario: Scenario,
}

/// The autosave of one running editor: `recovery-<pid>.ron` in a folder of
/// its own, written atomically, removed once the edits are saved or
/// discarded. A file whose process is gone is a crashed editor's, offered at
/// the next start.
#[derive(Clone, Debug)]
pub struct RecoveryStore {
    dir: PathBuf,
    own: PathBuf,
    /// Whether `own` was written and not removed since: asked every frame,
    /// so kept here rather than asked of the file system.
    written: bool,
}

impl RecoveryStore {
    /// How often unsaved edits are autosaved, s.
    pub const INTERVAL_SECS: u64 = 30;

    /// The user's recovery folder: `recovery` in quakesway's data folder.
    pub fn default_dir() -> Option<PathBuf> {
        super::editor_settings::project_dirs().map(|d| d.data_dir().join("recovery"))
    }

    /// The store in `dir` (made on first write).
    pub fn new(dir: &Path) -> Self {
        Self {
            dir: dir.to_owned(),
            own: dir.join(format!("recovery-{}.ron", std::process::id())),
            written: false,
        }
    }

    /// Writes `doc`'s unsaved edits.
    pub fn write(&mut self, doc: &Document, scenario_path: Option<&Path>) -> anyhow::Result<()> {
        std::fs::create_dir_all(&self.dir).with_context(|| format!("cannot create {}", self.dir.display()))?;
        let recovery = Recovery {
            pid: std::process::id(),
            scenario_path: scenario_path.map(Path::to_owned),
            scenario: doc.scenario_for_run(),
        };
        let text = write_document(&recovery, DocumentFormat::Ron);
        write_atomically(&self.own, text.as_bytes())
            .with_context(|| format!("cannot autosave to {}", self.own.display()))?;
        self.written = true;
        Ok(())
    }

    /// Removes this editor's autosave, if it wrote one: its edits were saved
    /// or discarded.
    pub fn remove_own(&mut self) {
        if std::mem::take(&mut self.written) {
            // Already gone is as good as removed.
            let _ = std::fs::remove_file(&self.own);
        }
    }

    /// The autosaves of editors that are no longer running, oldest first by
    /// file name; files that cannot be read are passed over.
    pub fn orphans(&self) -> Vec<(PathBuf, Recovery)> {
        let Ok(entries) = std::fs::read_dir(&self.dir) else {
            return Vec::new();
        };
        let mut found: Vec<(PathBuf, Recovery)> = entries
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("recovery-") && n.ends_with(".ron"))
            })
            .filter_map(|p| {
                let text = read_text(&p).ok()?;
                let recovery: Recovery = parse_document(&text, DocumentFormat::Ron, &p).ok()?;
                (recovery.pid != std::process::id() && !process_is_running(recovery.pid)).then_some((p, recovery))
            })
            .collect();
        found.sort_by(|a, b| a.0.cmp(&b.0));
        found
    }
}

/// Whether process `pid` is running. Linux answers through `/proc`, where a
/// killed process not yet reaped (a zombie, state `Z`) is gone too; where it
/// cannot be asked, a process counts as gone, so that an autosave is offered
/// rather than kept hidden.
pub fn process_is_running(pid: u32) -> bool {
    if !cfg!(target_os = "linux") {
        return false;
    }
    let Ok(stat) = std::fs::read_to_string(Path::new("/proc").join(pid.to_string()).join("stat")) else {
        return false;
    };
    // `pid (name) state …`: the name may hold spaces and parentheses.
    let state = stat
        .rsplit_once(')')
        .and_then(|(_, rest)| rest.trim_start().chars().next());
    !matches!(state, Some('Z' | 'X') | None)
}
