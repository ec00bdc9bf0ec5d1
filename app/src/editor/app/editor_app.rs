use std::path::{Path, PathBuf};

use egui::Pos2;
use glam::DVec2;

use super::{LayoutQuestion, PendingAction, ScreenshotRequest, SideTab, new_document};
use crate::editor::document::{ClipItem, Document, History, LiveCheck, Selection};
use crate::editor::files::{DocumentFiles, EditorSettings, FileDialog};
use crate::editor::motion::MotionPreview;
use crate::editor::plan::{PlacementPreview, PlanCamera, PlanDrag, Tool};
use crate::editor::results::{ContactTable, CurveLoader, CurveState};
use crate::editor::run::RunView;
use crate::editor::study::StudyView;

/// How the editor starts.
#[derive(Clone, Debug, Default)]
pub struct EditorOptions {
    /// The scenario (or layout) to open; a new scenario without one.
    pub open: Option<PathBuf>,
    /// Where settings (recent files) are kept; `None` keeps them in memory
    /// only, as the tests do.
    pub settings_path: Option<PathBuf>,
    /// Render, save a PNG here and quit.
    pub screenshot: Option<PathBuf>,
    /// Where unsaved edits are autosaved, and a crashed editor's are found;
    /// `None` autosaves nothing.
    pub recovery_dir: Option<PathBuf>,
    /// A study's output folder to open in the Studies tab.
    pub study: Option<PathBuf>,
}

/// The scenario editor: the document it edits, and everything else, which is
/// runtime state only (selection, camera, tool, history, runs, dialogs).
pub struct EditorApp {
    pub(crate) doc: Document,
    pub(crate) files: DocumentFiles,
    pub(crate) selection: Selection,
    pub(crate) history: History,
    pub(crate) camera: PlanCamera,
    pub(crate) tool: Tool,
    pub(crate) drag: Option<PlanDrag>,
    /// The last corner of the wall polyline being drawn.
    pub(crate) wall_chain: Option<DVec2>,
    pub(crate) clipboard: Vec<ClipItem>,
    pub(crate) check: LiveCheck,
    pub(crate) motion: MotionPreview,
    pub(crate) run: RunView,
    /// The Results tab's contacts table: sort, filters, selection.
    pub(crate) contacts: ContactTable,
    /// The selected contact's curve, read from the run's recording.
    pub(crate) contact_curve: CurveLoader,
    /// Whether a completed run copies its files to `out_dir`.
    pub(crate) write_outputs: bool,
    /// The folder a completed run writes to.
    pub(crate) out_dir: String,
    pub(crate) tab: SideTab,
    pub(crate) dialog: Option<FileDialog>,
    pub(crate) pending: Option<PendingAction>,
    pub(crate) autosave: Option<super::autosave::Autosave>,
    /// A save waiting for the user to say what to do with a changed shared layout.
    pub(crate) layout_question: Option<LayoutQuestion>,
    /// The scenario to save once "Save layout as…" has saved the room.
    pub(crate) then_save_scenario: Option<PathBuf>,
    /// An error for the user, naming file, field and problem.
    pub(crate) error: Option<String>,
    /// A passing note: saved, exported, and so on.
    pub(crate) notice: Option<String>,
    pub(crate) settings: EditorSettings,
    pub(crate) settings_path: Option<PathBuf>,
    /// CPU time of the last frame's UI code, s.
    pub(crate) frame_time_secs: f32,
    /// Time between the last two frames, s: the display rate while animating.
    pub(crate) frame_interval_secs: f32,
    pub(crate) last_frame_at: Option<std::time::Instant>,
    pub(crate) screenshot: Option<ScreenshotRequest>,
    pub(crate) title: String,
    /// Set once the user agreed to quit with unsaved changes.
    pub(crate) quit_confirmed: bool,
    /// The floor point under the pointer in the last frame.
    pub(crate) pointer_m: Option<DVec2>,
    /// What a click of the placing tool would put down, as drawn in the last frame.
    pub(crate) placement_preview: Option<PlacementPreview>,
    /// The plan's labels shown in the last frame, with their screen rectangles.
    pub(crate) plan_labels: Vec<(String, egui::Rect)>,
    /// The study open in the Studies tab.
    pub(crate) study: Option<StudyView>,
    /// The Studies tab's folder field.
    pub(crate) study_dir: String,
    /// Why the folder in the field could not be opened.
    pub(crate) study_error: Option<String>,
    /// The risk map's legend as the plan drew it in the last frame.
    pub(crate) risk_map_drawn: Option<String>,
}

impl EditorApp {
    /// An editor, opening `options.open` if given. A file that cannot be
    /// opened leaves a new scenario and shows why.
    pub fn new(options: EditorOptions) -> Self {
        let settings = options
            .settings_path
            .as_deref()
            .map(EditorSettings::load)
            .unwrap_or_default();
        let mut app = Self {
            doc: new_document(),
            files: DocumentFiles::unsaved(),
            selection: Selection::default(),
            history: History::default(),
            camera: PlanCamera::default(),
            tool: Tool::Select,
            drag: None,
            wall_chain: None,
            clipboard: Vec::new(),
            check: LiveCheck::default(),
            motion: MotionPreview::default(),
            run: RunView::default(),
            contacts: ContactTable::default(),
            contact_curve: CurveLoader::default(),
            write_outputs: true,
            out_dir: String::new(),
            tab: SideTab::Properties,
            dialog: None,
            pending: None,
            autosave: options.recovery_dir.as_deref().map(super::autosave::Autosave::new),
            layout_question: None,
            then_save_scenario: None,
            error: None,
            notice: None,
            settings,
            settings_path: options.settings_path,
            frame_time_secs: 0.0,
            frame_interval_secs: 0.0,
            last_frame_at: None,
            screenshot: options.screenshot.map(ScreenshotRequest::new),
            title: String::new(),
            quit_confirmed: false,
            pointer_m: None,
            placement_preview: None,
            plan_labels: Vec::new(),
            study: None,
            study_dir: String::new(),
            study_error: None,
            risk_map_drawn: None,
        };
        app.out_dir = app.default_out_dir();
        if app.autosave.is_some() {
            super::autosave::remove_stale_run_folders();
        }
        if let Some(path) = options.open {
            app.open_path(&path);
        }
        if let Some(dir) = options.study {
            app.open_study(&dir);
        }
        app
    }

    /// The document being edited.
    pub fn document(&self) -> &Document {
        &self.doc
    }

    /// Where the document lives on disk.
    pub fn files(&self) -> &DocumentFiles {
        &self.files
    }

    /// The selected items.
    pub fn selection(&self) -> &Selection {
        &self.selection
    }

    /// The undo history.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// The current or last run.
    pub fn run_view(&self) -> &RunView {
        &self.run
    }

    /// The Results tab's contacts table.
    pub fn contact_table(&self) -> &ContactTable {
        &self.contacts
    }

    /// The selected contact's curve, as far as it has been read.
    pub fn contact_curve(&mut self) -> &CurveState {
        self.contact_curve.poll()
    }

    /// The live checks of the document.
    pub fn live_check(&self) -> &LiveCheck {
        &self.check
    }

    /// The error shown to the user, if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// The window title: file name, with `*` for unsaved changes.
    pub fn window_title(&self) -> String {
        let dirty = if self.is_dirty() { " *" } else { "" };
        format!("{}{dirty} — quakesway", self.files.display_name())
    }

    /// Whether there are unsaved changes.
    pub fn is_dirty(&self) -> bool {
        match self.files.scenario_path {
            Some(_) => self.files.is_dirty(&self.doc),
            // A new document counts as changed once it differs from the blank one.
            None => self.doc != new_document(),
        }
    }

    /// The screen position of a floor point in the plan view (as of the last frame).
    pub fn floor_to_screen(&self, p_m: [f64; 2]) -> Pos2 {
        self.camera.to_screen(DVec2::from(p_m))
    }

    /// What a click of the chosen placing tool would put down where the
    /// pointer is, as outlined in the last frame.
    pub fn placement_preview(&self) -> Option<&PlacementPreview> {
        self.placement_preview.as_ref()
    }

    /// The names shown on the plan in the last frame, with their screen
    /// rectangles (the ones left out so as not to overlap are not listed).
    pub fn plan_labels(&self) -> &[(String, egui::Rect)] {
        &self.plan_labels
    }

    /// The title of the risk map the plan drew in the last frame (`P(fall)
    /// at JMA instrumental intensity 7`), if it drew one.
    pub fn study_overlay_title(&self) -> Option<&str> {
        self.risk_map_drawn.as_deref()
    }

    /// Where a completed run copies its files; `None` writes nothing.
    pub fn set_output_folder(&mut self, folder: Option<PathBuf>) {
        self.write_outputs = folder.is_some();
        self.out_dir = folder.map(|f| f.display().to_string()).unwrap_or_default();
    }

    /// The folder a run writes to unless told otherwise: `out/<scenario file stem>`.
    pub(crate) fn default_out_dir(&self) -> String {
        let stem = self
            .files
            .scenario_path
            .as_deref()
            .and_then(Path::file_stem)
            .map_or_else(|| "untitled".to_owned(), |s| s.to_string_lossy().into_owned());
        format!("out/{stem}")
    }

    /// Saves the settings, if they have a home; failures only warn, since
    /// preferences are not worth interrupting work for.
    pub(crate) fn save_settings(&mut self) {
        if let Some(path) = &self.settings_path
            && let Err(e) = self.settings.save(path)
        {
            self.notice = Some(format!("could not save the editor settings: {e:#}"));
        }
    }
}
