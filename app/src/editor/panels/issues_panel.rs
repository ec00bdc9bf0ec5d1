use egui::{RichText, ScrollArea, Ui};
use glam::DVec2;

use crate::editor::EditorApp;
use crate::editor::document::ItemId;

/// Every problem the checks of `quakesway check` find, errors first;
/// clicking one selects its item and centres the plan view on it.
pub fn issues_panel_ui(ui: &mut Ui, app: &mut EditorApp) {
    let (errors, warnings) = (app.check.issues.errors.len(), app.check.issues.warnings.len());
    ui.heading(format!("Issues: {errors} errors, {warnings} warnings"));
    if errors + warnings == 0 {
        ui.label("No problems found.");
        return;
    }
    let mut go = None;
    ScrollArea::vertical().id_salt("issues").show(ui, |ui| {
        for (issue, is_error) in app.check.all() {
            let color = if is_error {
                ui.visuals().error_fg_color
            } else {
                ui.visuals().warn_fg_color
            };
            let kind = if is_error { "error" } else { "warning" };
            let text = RichText::new(format!("{kind}: {issue}")).color(color);
            if ui.selectable_label(false, text).clicked() {
                go = Some((ItemId::from_field_path(&issue.field), issue.at_m));
            }
        }
    });
    if let Some((item, at)) = go {
        if let Some(item) = item.filter(|i| app.doc.contains(*i)) {
            app.selection.set(item);
        }
        if let Some(at) = at.map(DVec2::from).or_else(|| item.and_then(|i| app.doc.anchor_m(i))) {
            app.camera.centre_m = at;
        }
    }
}
