use egui::{RichText, Ui};

use super::contact_curve_ui::contact_curve_ui;
use super::contact_inspector::{InspectorAction, contact_inspector_ui};
use super::contacts_table::contacts_table_ui;
use super::findings_list::findings_list_ui;
use super::operator_results::operator_results_ui;
use crate::editor::EditorApp;
use crate::recording::{ContactCurve, ViewFocus};

/// Per-operator results, the contacts of the last run with the selected
/// one's details, and the injury findings; choosing a contact or a finding
/// moves the time cursor to it.
pub fn results_panel_ui(ui: &mut Ui, app: &mut EditorApp) {
    ui.heading("Results");
    let Some(result) = &app.run.result else {
        ui.label("Run the scenario to see who walks, who falls and who hits what.");
        return;
    };
    let summary = &result.summary;
    ui.label(format!(
        "{}: {:.2} s simulated in {:.1} s",
        summary.scenario, summary.duration_secs, result.wall_secs
    ));
    if result.scenario.scenario != app.doc.scenario_for_run() {
        ui.colored_label(ui.visuals().warn_fg_color, "The scenario changed since this run.");
    }
    operator_results_ui(ui, summary);
    ui.separator();
    ui.label(RichText::new("Contacts").strong());
    app.contacts.sync(result.scratch.path(), summary);
    let mut jump = None;
    if let Some(i) = contacts_table_ui(ui, &mut app.contacts) {
        app.contacts.select(Some(i));
        jump = app.contacts.selected().map(|e| e.focus_secs());
    }
    let mut open_in_rerun = None;
    match (app.contacts.selected(), result.rrd_path()) {
        (Some(e), Some(rrd)) => app.contact_curve.want(
            &rrd,
            &ContactCurve::episode_base(&e.operator, e.particle, &e.other),
            e.started_secs,
        ),
        _ => app.contact_curve.clear(),
    }
    if let Some(episode) = app.contacts.selected() {
        ui.separator();
        match contact_inspector_ui(ui, episode, summary, result.has_rrd) {
            Some(InspectorAction::ShowAt(secs)) => jump = Some(secs),
            Some(InspectorAction::OpenInRerun) => {
                open_in_rerun = Some(ViewFocus {
                    secs: episode.focus_secs(),
                    operator: Some(episode.operator.clone()),
                });
            }
            None => {}
        }
        let spec = &result.scenario.scenario;
        if let Some(secs) = contact_curve_ui(
            ui,
            app.contact_curve.poll(),
            app.run.cursor_secs,
            spec.dt_secs,
            1.0 / spec.output_rate_hz,
        ) {
            jump = Some(secs);
        }
    }
    ui.separator();
    if let Some(secs) = findings_list_ui(ui, summary, app.run.cursor_secs) {
        jump = Some(secs);
    }
    if let Some(secs) = jump {
        app.run.cursor_secs = secs;
        app.run.show_run = true;
        app.run.playing = false;
    }
    if let Some(focus) = open_in_rerun {
        super::run_panel::open_in_rerun_at(app, Some(&focus));
    }
}
