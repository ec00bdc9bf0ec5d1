use egui::{ScrollArea, Ui};

use super::{ground_motion_ui, issues_panel_ui, properties_ui, results_panel_ui, run_panel_ui, studies_panel_ui};
use crate::editor::EditorApp;
use crate::editor::app::SideTab;

/// The right-hand panel: a tab strip and the chosen tab.
pub fn side_panel_ui(ui: &mut Ui, app: &mut EditorApp) {
    ui.horizontal_wrapped(|ui| {
        let errors = app.check.issues.errors.len();
        let issues = if errors > 0 {
            format!("Issues ({errors})")
        } else {
            "Issues".to_owned()
        };
        for (tab, label) in [
            (SideTab::Properties, "Properties".to_owned()),
            (SideTab::GroundMotion, "Ground motion".to_owned()),
            (SideTab::Run, "Runs".to_owned()),
            (SideTab::Results, "Results".to_owned()),
            (SideTab::Issues, issues),
            (SideTab::Studies, "Studies".to_owned()),
        ] {
            ui.selectable_value(&mut app.tab, tab, label);
        }
    });
    ui.separator();
    ScrollArea::vertical()
        .id_salt("side scroll")
        .show(ui, |ui| match app.tab {
            SideTab::Properties => properties_ui(ui, app),
            SideTab::GroundMotion => ground_motion_ui(ui, app),
            SideTab::Run => run_panel_ui(ui, app),
            SideTab::Results => results_panel_ui(ui, app),
            SideTab::Issues => issues_panel_ui(ui, app),
            SideTab::Studies => studies_panel_ui(ui, app),
        });
}
