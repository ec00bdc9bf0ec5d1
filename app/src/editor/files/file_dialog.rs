use std::path::{Path, PathBuf};

use egui::{Id, Key, Modal, RichText, ScrollArea};

/// What a file dialog is for; the editor acts on the chosen path accordingly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DialogPurpose {
    /// Open a scenario or a layout.
    Open,
    /// Use a layout file for the current scenario.
    OpenLayout,
    /// Save the scenario under a new name.
    SaveScenarioAs,
    /// Save the room on its own.
    SaveLayoutAs,
    /// Add a ground-motion record file.
    ChooseRecord,
    /// Pick the folder to export results to.
    ExportFolder,
    /// Pick where to save the run's `.rrd` recording.
    SaveRecording,
}

impl DialogPurpose {
    fn title(self) -> &'static str {
        match self {
            Self::Open => "Open scenario or layout",
            Self::OpenLayout => "Use layout file",
            Self::SaveScenarioAs => "Save scenario as",
            Self::SaveLayoutAs => "Save layout as",
            Self::ChooseRecord => "Choose ground-motion record",
            Self::ExportFolder => "Export results to folder",
            Self::SaveRecording => "Save recording as",
        }
    }

    fn saves(self) -> bool {
        matches!(self, Self::SaveScenarioAs | Self::SaveLayoutAs | Self::SaveRecording)
    }

    fn picks_folder(self) -> bool {
        self == Self::ExportFolder
    }

    /// Whether choosing `path` would replace something already there: a file
    /// a save writes over, or the results an export writes over.
    fn would_replace(self, path: &Path) -> bool {
        match self {
            Self::SaveScenarioAs | Self::SaveLayoutAs | Self::SaveRecording => path.exists(),
            Self::ExportFolder => crate::editor::run::RESULT_FILES
                .iter()
                .any(|name| path.join(name).exists()),
            Self::Open | Self::OpenLayout | Self::ChooseRecord => false,
        }
    }

    fn shows(self, path: &Path) -> bool {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or_default()
            .to_ascii_lowercase();
        match self {
            Self::Open | Self::OpenLayout | Self::SaveScenarioAs | Self::SaveLayoutAs => ext == "ron" || ext == "json",
            Self::SaveRecording => ext == "rrd",
            Self::ChooseRecord | Self::ExportFolder => true,
        }
    }
}

/// The answer of a dialog.
#[derive(Clone, Debug, PartialEq)]
pub enum DialogOutcome {
    /// Still open.
    Open,
    /// Closed without a choice.
    Cancelled,
    /// A file (or for [`DialogPurpose::ExportFolder`] a folder) was chosen.
    Chosen(DialogPurpose, PathBuf),
}

/// A file dialog drawn by egui itself: it works the same on every platform,
/// under Xvfb and in the tests, and needs no system toolkit.
#[derive(Clone, Debug)]
pub struct FileDialog {
    purpose: DialogPurpose,
    folder: PathBuf,
    folder_text: String,
    file_name: String,
    entries: Vec<(String, bool)>,
    error: Option<String>,
    /// An existing file a save would replace, waiting for the user to say so.
    replace: Option<PathBuf>,
}

impl FileDialog {
    /// A dialog starting in `folder`, with `file_name` proposed when saving.
    pub fn new(purpose: DialogPurpose, folder: &Path, file_name: &str) -> Self {
        let folder = super::normalised(folder);
        let mut dialog = Self {
            purpose,
            folder_text: folder.display().to_string(),
            folder,
            file_name: file_name.to_owned(),
            entries: Vec::new(),
            error: None,
            replace: None,
        };
        dialog.refresh();
        dialog
    }

    /// What the dialog is for.
    pub fn purpose(&self) -> DialogPurpose {
        self.purpose
    }

    fn refresh(&mut self) {
        self.error = None;
        self.entries.clear();
        match std::fs::read_dir(&self.folder) {
            Ok(dir) => {
                for entry in dir.flatten() {
                    let path = entry.path();
                    let name = entry.file_name().to_string_lossy().into_owned();
                    if name.starts_with('.') {
                        continue;
                    }
                    let is_dir = path.is_dir();
                    if is_dir || (!self.purpose.picks_folder() && self.purpose.shows(&path)) {
                        self.entries.push((name, is_dir));
                    }
                }
                self.entries.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
            }
            Err(e) => self.error = Some(format!("cannot list {}: {e}", self.folder.display())),
        }
    }

    fn go_to(&mut self, folder: PathBuf) {
        self.folder = super::normalised(&folder);
        self.folder_text = self.folder.display().to_string();
        self.refresh();
    }

    /// The path the dialog would choose now.
    fn chosen_path(&self) -> Option<PathBuf> {
        if self.purpose.picks_folder() {
            // The folder as typed, whether or not Enter was pressed.
            let typed = self.folder_text.trim();
            return Some(if typed.is_empty() {
                self.folder.clone()
            } else {
                super::normalised(Path::new(typed))
            });
        }
        let name = self.file_name.trim();
        if name.is_empty() {
            return None;
        }
        let typed = Path::new(name);
        let path = if typed.is_absolute() {
            typed.to_owned()
        } else {
            self.folder.join(typed)
        };
        Some(path)
    }

    /// Draws the dialog; returns what the user decided.
    pub fn ui(&mut self, ctx: &egui::Context) -> DialogOutcome {
        let mut outcome = DialogOutcome::Open;
        // A changed name or folder asks again.
        if self.replace.is_some() && self.replace != self.chosen_path() {
            self.replace = None;
        }
        let response = Modal::new(Id::unique("file dialog")).show(ctx, |ui| {
            ui.set_width(520.0);
            ui.heading(self.purpose.title());
            ui.horizontal(|ui| {
                let label = ui.label("Folder");
                let field = ui.add(egui::TextEdit::singleline(&mut self.folder_text).desired_width(360.0));
                let field = field.labelled_by(label.id);
                if field.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter)) {
                    self.go_to(PathBuf::from(self.folder_text.clone()));
                }
                if ui.button("Up").on_hover_text("Parent folder").clicked()
                    && let Some(parent) = self.folder.parent()
                {
                    self.go_to(parent.to_owned());
                }
            });
            ui.separator();
            let mut go = None;
            let mut pick = None;
            ScrollArea::vertical().max_height(260.0).show(ui, |ui| {
                for (name, is_dir) in &self.entries {
                    let text = if *is_dir { format!("📁 {name}/") } else { name.clone() };
                    let selected = !is_dir && *name == self.file_name;
                    let r = ui.selectable_label(selected, text);
                    if r.double_clicked() || (r.clicked() && *is_dir) {
                        if *is_dir {
                            go = Some(self.folder.join(name));
                        } else {
                            pick = Some((name.clone(), true));
                        }
                    } else if r.clicked() {
                        pick = Some((name.clone(), false));
                    }
                }
                if self.entries.is_empty() {
                    ui.weak("(nothing here)");
                }
            });
            if let Some(folder) = go {
                self.go_to(folder);
            }
            let mut confirm = false;
            if let Some((name, confirm_now)) = pick {
                self.file_name = name;
                confirm = confirm_now;
            }
            ui.separator();
            if !self.purpose.picks_folder() {
                ui.horizontal(|ui| {
                    let label = ui.label("File name");
                    let field = ui
                        .add(egui::TextEdit::singleline(&mut self.file_name).desired_width(400.0))
                        .labelled_by(label.id);
                    if field.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter)) {
                        confirm = true;
                    }
                });
            }
            if let Some(error) = &self.error {
                ui.colored_label(ui.visuals().error_fg_color, RichText::new(error));
            }
            if let Some(path) = self.replace.clone() {
                let name = path
                    .file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                let (question, keep) = if self.purpose.picks_folder() {
                    (format!("{name} holds results already. Replace them?"), "Keep them")
                } else {
                    (
                        format!("{name} already exists. Replace it? Its contents will be lost."),
                        "Keep it",
                    )
                };
                ui.colored_label(ui.visuals().warn_fg_color, question);
                ui.horizontal(|ui| {
                    if ui.button("Replace").clicked() {
                        outcome = DialogOutcome::Chosen(self.purpose, path);
                    }
                    if ui.button(keep).clicked() {
                        self.replace = None;
                    }
                });
            }
            ui.horizontal(|ui| {
                let verb = if self.purpose.picks_folder() {
                    "Choose this folder"
                } else if self.purpose.saves() {
                    "Save"
                } else {
                    "Open"
                };
                if ui.button(verb).clicked() {
                    confirm = true;
                }
                if ui.button("Cancel").clicked() {
                    outcome = DialogOutcome::Cancelled;
                }
            });
            if confirm {
                match self.chosen_path() {
                    Some(path) if path.is_dir() && !self.purpose.picks_folder() => self.go_to(path),
                    // An export makes the folder it is given.
                    Some(path) if !self.purpose.saves() && !self.purpose.picks_folder() && !path.exists() => {
                        self.error = Some(format!("{} does not exist", path.display()));
                    }
                    // Nothing is replaced without being asked.
                    Some(path) if self.purpose.would_replace(&path) => self.replace = Some(path),
                    Some(path) => outcome = DialogOutcome::Chosen(self.purpose, path),
                    None => self.error = Some("type a file name".to_owned()),
                }
            }
        });
        if response.should_close() && outcome == DialogOutcome::Open {
            outcome = DialogOutcome::Cancelled;
        }
        outcome
    }
}
