//! What menus, buttons and keys do, in one place so that each is reachable
//! every way and tested once.

use std::path::{Path, PathBuf};

use glam::DVec2;

use super::{EditorApp, LayoutAnswer, LayoutQuestion, PendingAction, SideTab, new_document};
use crate::editor::document::{Document, Selection, items_label};
use crate::editor::files::{DialogPurpose, DocumentFiles, FileDialog, LayoutWrite, Opened, Saved, normalised};
use crate::editor::run::{Command, RunOptions, RunRequest, export_files};
use crate::editor::study::StudyView;

impl EditorApp {
    /// Applies an edit as one labelled history entry (none if nothing changed).
    pub(crate) fn edit(&mut self, label: impl Into<String>, f: impl FnOnce(&mut Document, &mut Selection)) {
        let before = self.doc.clone();
        let selection_before = self.selection.clone();
        f(&mut self.doc, &mut self.selection);
        if self.doc != before {
            self.history.record(label, before, selection_before);
        }
    }

    /// Undoes the last edit.
    pub fn undo(&mut self) {
        if let Some(r) = self.history.undo(&self.doc, &self.selection) {
            self.doc = r.document;
            self.selection = r.selection;
            self.notice = Some(format!("Undid: {}", r.label));
        }
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self) {
        if let Some(r) = self.history.redo(&self.doc, &self.selection) {
            self.doc = r.document;
            self.selection = r.selection;
            self.notice = Some(format!("Redid: {}", r.label));
        }
    }

    /// Brings the document to the state after the first `position` edits of
    /// the history (0: as opened), undoing or redoing every edit between.
    pub(crate) fn go_to_history(&mut self, position: usize) {
        let from = self.history.position();
        if let Some(r) = self.history.go_to(position, &self.doc, &self.selection) {
            self.doc = r.document;
            self.selection = r.selection;
            let steps = from.abs_diff(position);
            let what = if position < from { "Undid" } else { "Redid" };
            let edits = if steps == 1 { "edit" } else { "edits" };
            self.notice = Some(format!("{what} {steps} {edits}"));
        }
    }

    /// Deletes the selection.
    pub(crate) fn delete_selection(&mut self) {
        let items: Vec<_> = self.selection.items().collect();
        if items.is_empty() {
            return;
        }
        let label = items_label("Delete", &self.doc, &items);
        self.edit(label, |doc, selection| {
            doc.delete(&items);
            selection.clear();
        });
    }

    /// Copies the selection to the editor's clipboard.
    pub(crate) fn copy_selection(&mut self) {
        if !self.selection.is_empty() {
            self.clipboard = self.doc.copy_items(self.selection.items());
        }
    }

    /// Pastes the clipboard half a metre away from the originals and selects it.
    pub(crate) fn paste(&mut self) {
        if self.clipboard.is_empty() {
            return;
        }
        let clips = self.clipboard.clone();
        let label = if clips.len() == 1 {
            "Paste 1 item".to_owned()
        } else {
            format!("Paste {} items", clips.len())
        };
        self.edit(label, |doc, selection| {
            let pasted = doc.paste(&clips, DVec2::new(0.5, -0.5));
            selection.clear();
            for item in pasted {
                selection.add(item);
            }
        });
        // The next paste lands beside this one, not on top of it.
        self.clipboard = self.doc.copy_items(self.selection.items());
    }

    /// Turns every selected item about itself by `deg`.
    pub(crate) fn rotate_selection(&mut self, deg: f64) {
        let items: Vec<_> = self.selection.items().collect();
        if items.is_empty() {
            return;
        }
        let label = items_label("Rotate", &self.doc, &items);
        let snap = self.settings.snap;
        self.edit(label, |doc, _| {
            for item in items {
                if let Some(yaw) = doc.yaw_deg(item) {
                    doc.set_yaw_deg(item, snap.angle_deg(yaw + deg));
                }
            }
        });
    }

    /// Moves the selection by `delta_m`.
    pub(crate) fn nudge_selection(&mut self, delta_m: DVec2) {
        let items: Vec<_> = self.selection.items().collect();
        if items.is_empty() {
            return;
        }
        let label = items_label("Nudge", &self.doc, &items);
        self.edit(label, |doc, _| {
            for item in items {
                doc.translate(item, delta_m);
            }
        });
    }

    /// Selects every item.
    pub(crate) fn select_all(&mut self) {
        self.selection.clear();
        for item in self.doc.all_items() {
            self.selection.add(item);
        }
    }

    /// Runs `action` now, or after asking about unsaved changes.
    pub(crate) fn guard(&mut self, action: PendingAction) {
        if self.is_dirty() {
            self.pending = Some(action);
        } else {
            self.perform(action);
        }
    }

    /// Does an action that may lose edits, without asking.
    pub(crate) fn perform(&mut self, action: PendingAction) {
        match action {
            PendingAction::New => self.replace_document(new_document(), DocumentFiles::unsaved()),
            PendingAction::Open(path) => self.open_path(&path),
            PendingAction::OpenDialog => self.open_dialog(DialogPurpose::Open),
            PendingAction::Quit => {
                // Saved or knowingly discarded: nothing left to recover.
                self.drop_autosave();
                self.quit_confirmed = true;
            }
        }
    }

    pub(crate) fn replace_document(&mut self, doc: Document, files: DocumentFiles) {
        self.doc = doc;
        self.files = files;
        self.selection.clear();
        self.history.clear();
        self.drag = None;
        self.wall_chain = None;
        self.camera.fitted = false;
        self.check.invalidate();
        self.out_dir = self.default_out_dir();
    }

    /// Opens a scenario (replacing the document) or a layout (into the
    /// current scenario), without asking about unsaved changes. Errors are
    /// shown, naming the file, the field and the problem.
    pub fn open_path(&mut self, path: &Path) {
        match DocumentFiles::open(path) {
            Ok(Opened::Scenario(doc, files)) => {
                self.replace_document(*doc, *files);
                self.error = None;
                self.notice = Some(format!("Opened {}", path.display()));
                self.settings.note_recent(&normalised(path));
                self.save_settings();
            }
            Ok(Opened::Layout(layout, layout_path)) => {
                let before = self.doc.clone();
                let selection = self.selection.clone();
                self.files.link_layout(&mut self.doc, layout, layout_path);
                self.history
                    .record(format!("Use layout {}", path.display()), before, selection);
                self.selection.clear();
                self.camera.fitted = false;
                self.error = None;
                self.settings.note_recent(&normalised(path));
                self.save_settings();
            }
            Err(e) => {
                // The error itself names the file with its full path.
                let name = path
                    .file_name()
                    .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
                self.error = Some(format!("Could not open {name}: {e:#}"));
            }
        }
    }

    /// Saves to the scenario's file, or asks where when it has none.
    pub fn save(&mut self) -> bool {
        match self.files.scenario_path.clone() {
            Some(path) => self.save_to(&path),
            None => {
                self.open_dialog(DialogPurpose::SaveScenarioAs);
                false
            }
        }
    }

    /// Saves the scenario to `path`. When the room changed and lives in a
    /// layout file of its own, nothing is written yet: the user is asked
    /// whether to update that shared file or save the room as a new one.
    pub fn save_to(&mut self, path: &Path) -> bool {
        self.save_with(path, LayoutWrite::Ask)
    }

    /// The answer to the shared-layout question of a stopped save.
    pub fn answer_layout_question(&mut self, answer: LayoutAnswer) {
        let Some(question) = self.layout_question.take() else {
            return;
        };
        match answer {
            LayoutAnswer::UpdateShared => {
                if self.save_with(&question.scenario_path, LayoutWrite::Update)
                    && let Some(action) = self.pending.take()
                {
                    self.perform(action);
                }
            }
            LayoutAnswer::SaveAs => {
                self.then_save_scenario = Some(question.scenario_path);
                self.open_dialog(DialogPurpose::SaveLayoutAs);
            }
            LayoutAnswer::Cancel => {}
        }
    }

    fn save_with(&mut self, path: &Path, layout: LayoutWrite) -> bool {
        match self.files.save_scenario(&mut self.doc, path, layout) {
            Ok(Saved::LayoutChanged { layout_path, users }) => {
                self.layout_question = Some(LayoutQuestion {
                    scenario_path: path.to_owned(),
                    layout_path,
                    users,
                });
                false
            }
            Ok(Saved::Done) => {
                self.error = None;
                self.notice = Some(format!("Saved {}", path.display()));
                self.settings.note_recent(&normalised(path));
                self.save_settings();
                if self.out_dir.is_empty() || self.out_dir == "out/untitled" {
                    self.out_dir = self.default_out_dir();
                }
                true
            }
            Err(e) => {
                self.error = Some(format!("Could not save {}: {e:#}", path.display()));
                false
            }
        }
    }

    /// Saves the room on its own file, which the scenario then uses.
    pub fn save_layout_to(&mut self, path: &Path) -> bool {
        match self.files.save_layout_as(&mut self.doc, path) {
            Ok(()) => {
                self.error = None;
                self.notice = Some(format!("Saved the layout to {}", path.display()));
                true
            }
            Err(e) => {
                self.error = Some(format!("Could not save {}: {e:#}", path.display()));
                false
            }
        }
    }

    /// Opens a file dialog for `purpose`.
    pub(crate) fn open_dialog(&mut self, purpose: DialogPurpose) {
        let base = self.files.base_dir();
        let (folder, name) = match purpose {
            DialogPurpose::SaveScenarioAs => (base, self.files.display_name().replace("untitled", "scenario.ron")),
            DialogPurpose::SaveLayoutAs => {
                let folder = self
                    .files
                    .layout_path
                    .as_deref()
                    .and_then(Path::parent)
                    .map_or(base, Path::to_owned);
                let name = match (&self.then_save_scenario, self.files.layout_path.as_deref()) {
                    // From the shared-layout question: a new file, never the shared one.
                    (Some(scenario), _) => format!(
                        "{}-room.ron",
                        scenario
                            .file_stem()
                            .map_or_else(|| "scenario".into(), |s| s.to_string_lossy())
                    ),
                    (None, Some(layout)) => layout
                        .file_name()
                        .map_or_else(|| "layout.ron".to_owned(), |n| n.to_string_lossy().into_owned()),
                    (None, None) => "layout.ron".to_owned(),
                };
                (folder, name)
            }
            DialogPurpose::SaveRecording => (base, "run.rrd".to_owned()),
            DialogPurpose::ExportFolder => (PathBuf::from(&self.out_dir), String::new()),
            _ => (base, String::new()),
        };
        let folder = if folder.is_dir() { folder } else { PathBuf::from(".") };
        self.dialog = Some(FileDialog::new(purpose, &folder, &name));
    }

    /// Acts on a file chosen in a dialog.
    pub(crate) fn dialog_chose(&mut self, purpose: DialogPurpose, path: PathBuf) {
        match purpose {
            DialogPurpose::Open | DialogPurpose::OpenLayout => self.open_path(&path),
            DialogPurpose::SaveScenarioAs => {
                if self.save_to(&path)
                    && let Some(action) = self.pending.take()
                {
                    self.perform(action);
                }
            }
            DialogPurpose::SaveLayoutAs => {
                // From the shared-layout question: the scenario follows its room.
                // Taken first, so that a failed save does not leave it for
                // the next File → Save layout as….
                let then_save = self.then_save_scenario.take();
                if self.save_layout_to(&path)
                    && let Some(scenario) = then_save
                    && self.save_to(&scenario)
                    && let Some(action) = self.pending.take()
                {
                    self.perform(action);
                }
            }
            DialogPurpose::ChooseRecord => self.add_record_file(&path),
            DialogPurpose::ExportFolder => self.export_results(&path),
            DialogPurpose::SaveRecording => self.save_recording(&path),
        }
    }

    /// Starts a run of the document as it is now, saved or not.
    pub fn start_run(&mut self, ctx: &egui::Context) {
        let path = self
            .files
            .scenario_path
            .clone()
            .unwrap_or_else(|| PathBuf::from("untitled.ron"));
        let options = RunOptions {
            out_dir: self
                .write_outputs
                .then(|| PathBuf::from(self.out_dir.trim()))
                .filter(|p| !p.as_os_str().is_empty()),
            stream_to_rerun: self.settings.stream_to_rerun,
            record_rrd: true,
            max_frames: 0,
        };
        let request = RunRequest {
            scenario: self.doc.scenario_for_run(),
            path,
            options,
        };
        let ctx = ctx.clone();
        self.run.start(request, move || ctx.request_repaint());
        self.tab = SideTab::Run;
    }

    /// Sends pause, resume or cancel to the running worker.
    pub fn run_command(&mut self, command: Command) {
        self.run.command(command);
    }

    /// Copies the last run's `summary.json`, `timeseries.csv` and `.rrd` to `folder`.
    pub(crate) fn export_results(&mut self, folder: &Path) {
        let Some(result) = &self.run.result else {
            return;
        };
        match export_files(result.scratch.path(), folder, result.has_rrd) {
            Ok(()) => self.notice = Some(format!("Exported the results to {}", folder.display())),
            Err(e) => self.error = Some(format!("Could not export the results: {e:#}")),
        }
    }

    /// Saves the last run's recording to `path`.
    pub(crate) fn save_recording(&mut self, path: &Path) {
        let Some(rrd) = self.run.result.as_ref().and_then(|r| r.rrd_path()) else {
            self.error = Some("the last run has no recording".to_owned());
            return;
        };
        match crate::editor::run::copy_atomically(&rrd, path) {
            Ok(()) => self.notice = Some(format!("Saved the recording to {}", path.display())),
            Err(e) => self.error = Some(format!("Could not save the recording: {e:#}")),
        }
    }

    /// Adds a record file to the ground motion (switching it to records).
    pub(crate) fn add_record_file(&mut self, path: &Path) {
        use quakesway_sim::scenario::GroundMotionSource;
        let relative = crate::editor::files::relative_path(&self.files.base_dir(), path);
        self.edit("Add record file", |doc, _| {
            let source = &mut doc.scenario.ground_motion.source;
            match source {
                GroundMotionSource::Record { files, .. } => files.push(relative),
                _ => {
                    *source = GroundMotionSource::Record {
                        files: vec![relative],
                        format: None,
                    }
                }
            }
        });
    }

    /// Opens a study's output folder in the Studies tab; why it cannot be
    /// opened stays in the tab, and the study open before stays open.
    pub fn open_study(&mut self, dir: &Path) {
        self.study_dir = dir.display().to_string();
        self.tab = SideTab::Studies;
        match StudyView::open(dir) {
            Ok(view) => {
                self.study = Some(view);
                self.study_error = None;
            }
            Err(e) => self.study_error = Some(format!("{e:#}")),
        }
    }
}
