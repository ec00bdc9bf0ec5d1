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
    history_list_ui(ui, app);
}

/// The history as a list, oldest first, under an entry for the document as
/// opened: a click brings the document to the state after that entry, and
/// the entry shown now is highlighted. Redoable entries are in italics.
fn history_list_ui(ui: &mut Ui, app: &mut EditorApp) {
    let current = app.history.position();
    let labels: Vec<String> = std::iter::once(HISTORY_START.to_owned())
        .chain(app.history.undo_labels().map(str::to_owned))
        .chain(app.history.redo_labels().map(str::to_owned))
        .collect();
    let mut go_to = None;
    ScrollArea::vertical().id_salt("history").show(ui, |ui| {
        for (position, label) in labels.iter().enumerate() {
            let text = if position == current {
                RichText::new(label).strong()
            } else if position > current {
                RichText::new(label).weak().italics()
            } else {
                RichText::new(label)
            };
            let hover = if position == current {
                "The document as it is now"
            } else {
                "Click to bring the document back to this state"
            };
            if ui
                .selectable_label(position == current, text)
                .on_hover_text(hover)
                .clicked()
            {
                go_to = Some(position);
            }
        }
        if labels.len() == 1 {
            ui.weak("No edits yet.");
        }
    });
    if let Some(position) = go_to {
        app.go_to_history(position);
        // This list, the buttons above it and the live check were drawn
        // from the document before the jump: without another frame they
        // would show it until the pointer next moves, as if the click did nothing.
        ui.ctx().request_repaint();
    }
}

/// The history's first entry: the document before any edit.
const HISTORY_START: &str = "As opened";
