use egui::{ComboBox, Grid, Ui};
use quakesway_sim::scenario::{FurnitureKind, Scenario};

use super::fields::{OptionalNumber, number_row, optional_number_row, point_row, set_label, text_row};
use super::operator_properties::operator_ui;
use crate::editor::EditorApp;
use crate::editor::document::{Document, ItemId};

/// Exact values of the selection (or of the scenario and room when nothing
/// is selected). Changes to one field merge into one undo step until the
/// value is let go.
pub fn properties_ui(ui: &mut Ui, app: &mut EditorApp) {
    let before = app.doc.clone();
    let selection_before = app.selection.clone();
    let items: Vec<ItemId> = app.selection.items().collect();
    let changed = match items.as_slice() {
        [] => scenario_ui(ui, &mut app.doc),
        [item] => {
            let name = app.doc.item_name(*item);
            ui.heading(&name);
            match *item {
                ItemId::Furniture(i) => furniture_ui(ui, &mut app.doc, i, &name),
                ItemId::Wall(i) => wall_ui(ui, &mut app.doc, i, &name),
                ItemId::Door(i) => door_ui(ui, &mut app.doc, i, &name),
                ItemId::Operator(i) => operator_ui(ui, &mut app.doc, i, &name),
            }
        }
        many => {
            ui.heading(format!("{} items selected", many.len()));
            ui.horizontal(|ui| {
                if ui.button("Rotate +15°").clicked() {
                    app.rotate_selection(15.0);
                }
                if ui.button("Delete selected").clicked() {
                    app.delete_selection();
                }
            });
            None
        }
    };
    if let Some(label) = changed
        && app.doc != before
    {
        app.history.record_coalesced(label, before, selection_before);
    }
}

fn scenario_ui(ui: &mut Ui, doc: &mut Document) -> Option<String> {
    let mut changed = None;
    ui.heading("Scenario");
    Grid::new("scenario grid").num_columns(2).striped(true).show(ui, |ui| {
        let s = &mut doc.scenario;
        if text_row(ui, "Name", &mut s.name) {
            changed = Some(set_label("scenario name", ""));
        }
        if text_row(ui, "Description", &mut s.description) {
            changed = Some(set_label("description", ""));
        }
        if number_row(
            ui,
            "Walking threshold",
            &mut s.walk_threshold_gal,
            1.0,
            0.1..=2000.0,
            " gal",
        ) {
            changed = Some(set_label("walking threshold", ""));
        }
        if number_row(ui, "Time step", &mut s.dt_secs, 1e-5, 1e-6..=0.01, " s") {
            changed = Some(set_label("time step", ""));
        }
        // docs/step-control.md: off is the fixed step of MODEL.md §6.
        let coarse = OptionalNumber {
            toggle: "step control",
            default: Scenario::RECOMMENDED_COARSE_DT_SECS,
            speed: 1e-4,
            range: 1e-5..=0.01,
            suffix: " s",
            absent: "(the time step throughout)",
        };
        if optional_number_row(ui, "Coarse step", &mut s.coarse_dt_secs, coarse) {
            changed = Some(set_label("coarse step", ""));
        }
        let duration = OptionalNumber {
            toggle: "fixed",
            default: 10.0,
            speed: 0.5,
            range: 0.01..=100_000.0,
            suffix: " s",
            absent: "(the ground motion's length)",
        };
        if optional_number_row(ui, "Duration", &mut s.duration_secs, duration) {
            changed = Some(set_label("duration", ""));
        }
        if number_row(ui, "Output rate", &mut s.output_rate_hz, 1.0, 1.0..=10_000.0, " Hz") {
            changed = Some(set_label("output rate", ""));
        }
        let l = ui.label("Vertical motion");
        if ui
            .checkbox(&mut s.vertical_motion, "changes gravity")
            .labelled_by(l.id)
            .changed()
        {
            changed = Some(set_label("vertical motion", ""));
        }
        ui.end_row();
    });
    ui.separator();
    ui.heading("Room");
    Grid::new("room grid").num_columns(2).striped(true).show(ui, |ui| {
        if text_row(ui, "Room name", &mut doc.layout.name) {
            changed = Some(set_label("room name", ""));
        }
        if point_row(ui, "Floor size", &mut doc.layout.floor_size_m, 0.1) {
            changed = Some(set_label("floor size", ""));
        }
    });
    ui.weak(if doc.layout_is_inline() {
        "The room is stored inside the scenario file. File → Save layout as… makes it a file of its own that other scenarios can use."
    } else {
        "The room is its own layout file, which other scenarios may share: saving a changed room asks first."
    });
    changed
}

fn furniture_ui(ui: &mut Ui, doc: &mut Document, i: usize, name: &str) -> Option<String> {
    let f = doc.furniture_mut(i)?;
    let mut changed = None;
    Grid::new("furniture grid").num_columns(2).striped(true).show(ui, |ui| {
        if text_row(ui, "Name", &mut f.name) {
            changed = Some(set_label("name", name));
        }
        let l = ui.label("Kind");
        ComboBox::from_id_salt("furniture kind")
            .selected_text(f.kind.name())
            .show_ui(ui, |ui| {
                for kind in FurnitureKind::ALL {
                    if ui.selectable_value(&mut f.kind, kind, kind.name()).changed() {
                        changed = Some(set_label("kind", name));
                    }
                }
            })
            .response
            .labelled_by(l.id);
        ui.end_row();
        if point_row(ui, "Centre", &mut f.centre_m, 0.05) {
            changed = Some(set_label("centre", name));
        }
        for (k, label) in ["Width", "Depth", "Height"].into_iter().enumerate() {
            if number_row(ui, label, &mut f.size_m[k], 0.01, 0.01..=50.0, " m") {
                changed = Some(set_label(&label.to_lowercase(), name));
            }
        }
        if number_row(ui, "Yaw", &mut f.yaw_deg, 1.0, -360.0..=360.0, "°") {
            changed = Some(set_label("yaw", name));
        }
    });
    changed
}

fn wall_ui(ui: &mut Ui, doc: &mut Document, i: usize, name: &str) -> Option<String> {
    let w = doc.wall_mut(i)?;
    let mut changed = None;
    Grid::new("wall grid").num_columns(2).striped(true).show(ui, |ui| {
        if text_row(ui, "Name", &mut w.name) {
            changed = Some(set_label("name", name));
        }
        if point_row(ui, "From", &mut w.from_m, 0.05) {
            changed = Some(set_label("start", name));
        }
        if point_row(ui, "To", &mut w.to_m, 0.05) {
            changed = Some(set_label("end", name));
        }
        if number_row(ui, "Thickness", &mut w.thickness_m, 0.01, 0.01..=2.0, " m") {
            changed = Some(set_label("thickness", name));
        }
        if number_row(ui, "Height", &mut w.height_m, 0.05, 0.1..=20.0, " m") {
            changed = Some(set_label("height", name));
        }
    });
    changed
}

fn door_ui(ui: &mut Ui, doc: &mut Document, i: usize, name: &str) -> Option<String> {
    let d = doc.door_mut(i)?;
    let mut changed = None;
    Grid::new("door grid").num_columns(2).striped(true).show(ui, |ui| {
        if text_row(ui, "Name", &mut d.name) {
            changed = Some(set_label("name", name));
        }
        if point_row(ui, "Centre", &mut d.centre_m, 0.05) {
            changed = Some(set_label("centre", name));
        }
        if number_row(ui, "Width", &mut d.width_m, 0.05, 0.3..=20.0, " m") {
            changed = Some(set_label("width", name));
        }
    });
    changed
}
