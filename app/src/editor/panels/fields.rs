//! Labelled value fields for the property grids: every field is tied to its
//! label, so screen readers and the UI tests can find it by name.

use std::ops::RangeInclusive;

use egui::{DragValue, Ui};

/// One row of a two-column grid: `label` and a number dragged in steps of
/// `speed`, shown with `suffix`. Returns whether it changed.
pub fn number_row(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    speed: f64,
    range: RangeInclusive<f64>,
    suffix: &str,
) -> bool {
    let l = ui.label(label);
    let changed = ui
        .add(
            DragValue::new(value)
                .speed(speed)
                .range(range)
                .suffix(suffix)
                .max_decimals(4),
        )
        .labelled_by(l.id)
        .changed();
    ui.end_row();
    changed
}

/// How an optional number is edited: see [`optional_number_row`].
pub struct OptionalNumber {
    /// The checkbox that turns the number on.
    pub toggle: &'static str,
    /// The value it starts at when turned on.
    pub default: f64,
    /// Drag speed.
    pub speed: f64,
    /// Allowed values.
    pub range: RangeInclusive<f64>,
    /// Unit after the number.
    pub suffix: &'static str,
    /// What is shown instead while it is off.
    pub absent: &'static str,
}

/// One row of a two-column grid for a number that may be absent: a checkbox
/// that turns it on at its default, the number while on, and a hint while
/// off. Returns whether it changed.
pub fn optional_number_row(ui: &mut Ui, label: &str, value: &mut Option<f64>, how: OptionalNumber) -> bool {
    let l = ui.label(label);
    let mut changed = false;
    ui.horizontal(|ui| {
        let mut on = value.is_some();
        if ui.checkbox(&mut on, how.toggle).labelled_by(l.id).changed() {
            *value = on.then_some(how.default);
            changed = true;
        }
        if let Some(v) = value
            && ui
                .add(DragValue::new(v).speed(how.speed).range(how.range).suffix(how.suffix))
                .labelled_by(l.id)
                .changed()
        {
            changed = true;
        }
        if value.is_none() {
            ui.weak(how.absent);
        }
    });
    ui.end_row();
    changed
}

/// A point as two numbers in one row.
pub fn point_row(ui: &mut Ui, label: &str, p: &mut [f64; 2], speed: f64) -> bool {
    let l = ui.label(label);
    let mut changed = false;
    ui.horizontal(|ui| {
        for (k, axis) in ["x", "y"].into_iter().enumerate() {
            changed |= ui
                .add(
                    DragValue::new(&mut p[k])
                        .speed(speed)
                        .prefix(format!("{axis} "))
                        .suffix(" m")
                        .max_decimals(4),
                )
                .labelled_by(l.id)
                .on_hover_text(format!("{label}, {axis}"))
                .changed();
        }
    });
    ui.end_row();
    changed
}

/// One row with a single-line text field.
pub fn text_row(ui: &mut Ui, label: &str, text: &mut String) -> bool {
    let l = ui.label(label);
    let changed = ui.text_edit_singleline(text).labelled_by(l.id).changed();
    ui.end_row();
    changed
}

/// A field name for history labels: `Set width of console-1`.
pub fn set_label(field: &str, item: &str) -> String {
    if item.is_empty() {
        format!("Set {field}")
    } else {
        format!("Set {field} of {item}")
    }
}
