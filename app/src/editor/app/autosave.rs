use std::path::PathBuf;
use std::time::{Duration, Instant};

use egui::{Id, Modal};
use quakesway_sim::scenario::LayoutSource;

use super::EditorApp;
use crate::editor::document::Document;
use crate::editor::files::{DocumentFiles, Opened, Recovery, RecoveryStore, process_is_running};

/// The autosave of unsaved edits and their recovery after a crash or a kill.
#[derive(Debug)]
pub(crate) struct Autosave {
    store: RecoveryStore,
    last: Instant,
    /// A crashed editor's edits, offered until the user answers.
    offer: Option<(PathBuf, Recovery)>,
}

impl Autosave {
    /// The autosave in `dir`, with the first crashed editor's edits found there.
    pub(crate) fn new(dir: &std::path::Path) -> Self {
        let store = RecoveryStore::new(dir);
        let offer = store.orphans().into_iter().next();
        Self {
            store,
            last: Instant::now(),
            offer,
        }
    }
}

impl EditorApp {
    /// Once a frame: writes unsaved edits every
    /// [`RecoveryStore::INTERVAL_SECS`], and drops the autosave once the
    /// document is saved.
    pub(crate) fn autosave_if_due(&mut self, ctx: &egui::Context) {
        if self.autosave.is_none() {
            return;
        }
        let dirty = self.is_dirty();
        let Some(autosave) = &mut self.autosave else {
            return;
        };
        if !dirty {
            autosave.store.remove_own();
            return;
        }
        let interval = Duration::from_secs(RecoveryStore::INTERVAL_SECS);
        match interval.checked_sub(autosave.last.elapsed()) {
            // An idle editor draws no frames: ask for one when it is due.
            Some(left) if !left.is_zero() => ctx.request_repaint_after(left),
            _ => {
                self.autosave_now();
                ctx.request_repaint_after(interval);
            }
        }
    }

    /// Writes the unsaved edits to the recovery file now.
    pub fn autosave_now(&mut self) {
        let Some(autosave) = &mut self.autosave else {
            return;
        };
        autosave.last = Instant::now();
        if let Err(e) = autosave.store.write(&self.doc, self.files.scenario_path.as_deref()) {
            // A notice, not the error window: a failing autosave must not
            // stop the work it protects.
            self.notice = Some(format!("Autosave failed: {e:#}"));
        }
    }

    /// Removes this editor's recovery file: on quitting, the edits were saved
    /// or knowingly discarded.
    pub(crate) fn drop_autosave(&mut self) {
        if let Some(autosave) = &mut self.autosave {
            autosave.store.remove_own();
        }
    }

    /// The offer of a crashed editor's edits, as a modal.
    pub(crate) fn recovery_offer_ui(&mut self, ctx: &egui::Context) {
        let Some((path, recovery)) = self.autosave.as_ref().and_then(|a| a.offer.clone()) else {
            return;
        };
        let mut answer = None;
        Modal::new(Id::unique("recovery offer")).show(ctx, |ui| {
            ui.heading("Recover unsaved edits?");
            let of = recovery
                .scenario_path
                .as_deref()
                .and_then(|p| p.file_name())
                .map_or_else(
                    || "an untitled scenario".to_owned(),
                    |n| n.to_string_lossy().into_owned(),
                );
            ui.label(format!(
                "An editor that stopped without saving left edits to {of}, autosaved in {}.",
                path.display()
            ));
            ui.horizontal(|ui| {
                if ui.button("Recover").clicked() {
                    answer = Some(true);
                }
                if ui.button("Discard them").clicked() {
                    answer = Some(false);
                }
            });
        });
        let Some(recover) = answer else {
            return;
        };
        if let Some(autosave) = &mut self.autosave {
            autosave.offer = None;
        }
        if recover {
            self.recover(recovery);
            // Kept as this editor's own autosave until saved.
            self.autosave_now();
        }
        let _ = std::fs::remove_file(&path);
    }

    /// Rebuilds the document from recovered edits: over the file they belong
    /// to when it still opens, so that saving writes back there.
    fn recover(&mut self, recovery: Recovery) {
        let LayoutSource::Inline(layout) = recovery.scenario.layout.clone() else {
            return;
        };
        let opened = recovery.scenario_path.as_deref().map(DocumentFiles::open);
        let (doc, files) = match opened {
            Some(Ok(Opened::Scenario(saved, files))) => {
                let mut scenario = recovery.scenario;
                // The room goes back to where the file keeps it.
                scenario.layout = saved.scenario.layout.clone();
                (Document::new(scenario, layout), *files)
            }
            _ => (Document::new(recovery.scenario, layout), DocumentFiles::unsaved()),
        };
        self.replace_document(doc, files);
        self.notice = Some("Recovered the unsaved edits; save them to keep them".to_owned());
    }
}

/// Removes the run scratch folders (`quakesway-run-<pid>-…` in the system's
/// temporary folder) of editors that are no longer running: a killed editor
/// cannot remove its own. Where it cannot be told whether a process runs,
/// nothing is removed.
pub(crate) fn remove_stale_run_folders() {
    if !cfg!(target_os = "linux") {
        return;
    }
    let Ok(entries) = std::fs::read_dir(std::env::temp_dir()) else {
        return;
    };
    for entry in entries.filter_map(Result::ok) {
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some(pid) = name
            .strip_prefix(crate::editor::run::SCRATCH_PREFIX)
            .and_then(|rest| rest.split('-').next())
            .and_then(|pid| pid.parse::<u32>().ok())
        else {
            continue;
        };
        if pid != std::process::id() && !process_is_running(pid) {
            // Best effort: another editor may be removing it too.
            let _ = std::fs::remove_dir_all(entry.path());
        }
    }
}
