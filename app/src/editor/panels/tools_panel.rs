use egui::{RichText, ScrollArea, Ui};

use crate::editor::EditorApp;
use crate::editor::document::FurnitureTemplate;
use crate::editor::plan::Tool;

/// Tools, the furniture palette, snapping and the undo history.
pub fn tools_panel_ui(ui: &mut Ui, app: &mut EditorApp) {
    ui.label(RichText::new("Tools").strong());
    for (tool, label) in [
        (Tool::Select, "Select"),
        (Tool::Wall, "Wall"),
        (Tool::Door, "Door"),
        (Tool::Operator, "Operator"),
        (Tool::Waypoint, "Waypoint"),
        (Tool::Goal, "Goal"),
    ] {
        if ui.selectable_label(app.tool == tool, label).clicked() {
            app.tool = tool;
            app.wall_chain = None;
        }
    }
    ui.separator();
    ui.label(RichText::new("Furniture").strong());
    for t in FurnitureTemplate::PALETTE {
        let [w, d, h] = t.size_m;
        let selected = app.tool == Tool::Furniture(t.kind);
        if ui
            .selectable_label(selected, t.label)
            .on_hover_text(format!("{w} × {d} m, {h} m high"))
            .clicked()
        {
            app.tool = Tool::Furniture(t.kind);
        }
    }
    ui.separator();
    ui.label(RichText::new("Snapping").strong());
    let snap = &mut app.settings.snap;
    ui.horizontal(|ui| {
        let grid = ui.checkbox(&mut snap.grid, "Grid");
        ui.add(
            egui::DragValue::new(&mut snap.grid_step_m)
                .speed(0.01)
                .range(0.01..=5.0)
                .suffix(" m"),
        )
        .labelled_by(grid.id);
    });
    ui.horizontal(|ui| {
        let angle = ui.checkbox(&mut snap.angle, "Angle");
        ui.add(
            egui::DragValue::new(&mut snap.angle_step_deg)
                .speed(1.0)
                .range(1.0..=90.0)
                .suffix("°"),
        )
        .labelled_by(angle.id);
    });
    ui.separator();
    ui.label(RichText::new("History").strong());
    ui.horizontal(|ui| {
        let undo = app.history.undo_label().map(str::to_owned);
        let redo = app.history.redo_label().map(str::to_owned);
        if ui
            .add_enabled(undo.is_some(), egui::Button::new("Undo"))
            .on_hover_text(undo.unwrap_or_default())
            .clicked()
        {
            app.undo();
        }
        if ui
            .add_enabled(redo.is_some(), egui::Button::new("Redo"))
            .on_hover_text(redo.unwrap_or_default())
            .clicked()
        {
            app.redo();
        }
    });
    let mut steps_back = None;
    let mut steps_forward = None;
    ScrollArea::vertical().id_salt("history").show(ui, |ui| {
        let undo: Vec<String> = app.history.undo_labels().map(str::to_owned).collect();
        let n = undo.len();
        for (k, label) in undo.iter().enumerate() {
            if ui.selectable_label(k + 1 == n, label).clicked() {
                steps_back = Some(n - k - 1);
            }
        }
        for (k, label) in app.history.redo_labels().enumerate() {
            if ui
                .selectable_label(false, RichText::new(label).weak().italics())
                .clicked()
            {
                steps_forward = Some(k + 1);
            }
        }
        if n == 0 && app.history.redo_label().is_none() {
            ui.weak("No edits yet.");
        }
    });
    for _ in 0..steps_back.unwrap_or(0) {
        app.undo();
    }
    for _ in 0..steps_forward.unwrap_or(0) {
        app.redo();
    }
}
