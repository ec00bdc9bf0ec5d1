use egui::{MenuBar, Ui};

use crate::editor::EditorApp;
use crate::editor::app::{PendingAction, SideTab};
use crate::editor::files::DialogPurpose;
use crate::editor::run::Command;

/// File, Edit, View and Run menus.
pub fn menu_bar_ui(ui: &mut Ui, app: &mut EditorApp) {
    MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| file_menu_ui(ui, app));
        ui.menu_button("Edit", |ui| edit_menu_ui(ui, app));
        ui.menu_button("View", |ui| {
            if ui.button("Fit the room").clicked() {
                app.camera.fitted = false;
            }
            ui.checkbox(&mut app.settings.show_debug_overlay, "Frame-time overlay");
            ui.checkbox(&mut app.run.show_run, "Show the run in the plan");
        });
        ui.menu_button("Run", |ui| {
            let active = app.run.status.is_active();
            if ui
                .add_enabled(!active && app.check.issues.is_ok(), egui::Button::new("Start run"))
                .clicked()
            {
                app.start_run(ui.ctx());
            }
            if ui.add_enabled(active, egui::Button::new("Cancel run")).clicked() {
                app.run_command(Command::Cancel);
            }
        });
        ui.separator();
        if let Some(notice) = &app.notice {
            ui.weak(notice);
        }
    });
}

fn file_menu_ui(ui: &mut Ui, app: &mut EditorApp) {
    if ui.button("New").clicked() {
        app.guard(PendingAction::New);
    }
    if ui.button("Open…").clicked() {
        app.guard(PendingAction::OpenDialog);
    }
    ui.menu_button("Open recent", |ui| {
        let recent = app.settings.recent_files.clone();
        if recent.is_empty() {
            ui.weak("nothing yet");
        }
        for path in recent {
            if ui.button(path.display().to_string()).clicked() {
                app.guard(PendingAction::Open(path));
            }
        }
    });
    ui.separator();
    if ui.button("Save").clicked() {
        app.save();
    }
    if ui.button("Save as…").clicked() {
        app.open_dialog(DialogPurpose::SaveScenarioAs);
    }
    ui.separator();
    if ui.button("Use layout file…").clicked() {
        app.open_dialog(DialogPurpose::OpenLayout);
    }
    if ui.button("Save layout as…").clicked() {
        app.open_dialog(DialogPurpose::SaveLayoutAs);
    }
    if !app.doc.layout_is_inline() && ui.button("Keep the layout inside the scenario").clicked() {
        let before = app.doc.clone();
        let selection = app.selection.clone();
        app.files.make_layout_inline(&mut app.doc);
        app.history.record("Keep the layout inline", before, selection);
    }
    ui.separator();
    if ui.button("Export results…").clicked() {
        app.open_dialog(DialogPurpose::ExportFolder);
    }
    ui.separator();
    if ui.button("Quit").clicked() {
        app.guard(PendingAction::Quit);
    }
}

fn edit_menu_ui(ui: &mut Ui, app: &mut EditorApp) {
    let undo = app.history.undo_label().map(|l| format!("Undo {l}"));
    if ui
        .add_enabled(
            undo.is_some(),
            egui::Button::new(undo.unwrap_or_else(|| "Undo".to_owned())),
        )
        .clicked()
    {
        app.undo();
    }
    let redo = app.history.redo_label().map(|l| format!("Redo {l}"));
    if ui
        .add_enabled(
            redo.is_some(),
            egui::Button::new(redo.unwrap_or_else(|| "Redo".to_owned())),
        )
        .clicked()
    {
        app.redo();
    }
    ui.separator();
    let any = !app.selection.is_empty();
    if ui.add_enabled(any, egui::Button::new("Copy")).clicked() {
        app.copy_selection();
    }
    if ui.add_enabled(any, egui::Button::new("Cut")).clicked() {
        app.copy_selection();
        app.delete_selection();
    }
    if ui
        .add_enabled(!app.clipboard.is_empty(), egui::Button::new("Paste"))
        .clicked()
    {
        app.paste();
    }
    if ui.add_enabled(any, egui::Button::new("Delete")).clicked() {
        app.delete_selection();
    }
    ui.separator();
    if ui.add_enabled(any, egui::Button::new("Rotate +15°")).clicked() {
        app.rotate_selection(15.0);
    }
    if ui.add_enabled(any, egui::Button::new("Rotate −15°")).clicked() {
        app.rotate_selection(-15.0);
    }
    if ui.button("Select all").clicked() {
        app.select_all();
    }
    if ui.button("Issues").clicked() {
        app.tab = SideTab::Issues;
    }
}
