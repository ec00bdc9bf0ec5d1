use egui::{ProgressBar, RichText, Ui};

use crate::editor::EditorApp;
use crate::editor::files::DialogPurpose;
use crate::editor::run::{Command, RunProgress, RunStatus};

/// Run, pause, resume and cancel; progress with simulated time, speed and
/// ETA; where the outputs go; Rerun.
pub fn run_panel_ui(ui: &mut Ui, app: &mut EditorApp) {
    ui.heading("Run");
    let errors = app.check.issues.errors.len();
    let status = app.run.status.clone();
    ui.horizontal(|ui| {
        let can_start = !status.is_active() && errors == 0;
        if ui
            .add_enabled(can_start, egui::Button::new("▶ Run"))
            .on_disabled_hover_text("fix the errors in the Issues tab first")
            .clicked()
        {
            app.start_run(ui.ctx());
        }
        match status {
            RunStatus::Running | RunStatus::Preparing if ui.button("Pause").clicked() => {
                app.run_command(Command::Pause);
            }
            RunStatus::Paused if ui.button("Resume").clicked() => app.run_command(Command::Resume),
            _ => {}
        }
        if status.is_active() && ui.button("Cancel").clicked() {
            app.run_command(Command::Cancel);
        }
    });
    if errors > 0 {
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("{errors} error(s) stop the run; see the Issues tab"),
        );
    }
    progress_ui(ui, &app.run.status, app.run.progress.as_ref());
    ui.separator();
    let l = ui.label("Write the results when the run completes");
    ui.horizontal(|ui| {
        ui.checkbox(&mut app.write_outputs, "to folder").labelled_by(l.id);
        ui.add_enabled(
            app.write_outputs,
            egui::TextEdit::singleline(&mut app.out_dir).desired_width(200.0),
        )
        .labelled_by(l.id);
    });
    ui.weak("summary.json, timeseries.csv and run.rrd appear there only when a run completes; a cancelled run writes nothing.");
    ui.separator();
    ui.label(RichText::new("Rerun").strong());
    ui.checkbox(
        &mut app.settings.stream_to_rerun,
        "Stream the next run live to a Rerun viewer",
    );
    ui.horizontal(|ui| {
        let has_rrd = app.run.result.as_ref().is_some_and(|r| r.has_rrd);
        if ui
            .add_enabled(has_rrd, egui::Button::new("Open in Rerun"))
            .on_disabled_hover_text("complete a run first")
            .clicked()
        {
            open_in_rerun(app);
        }
        if ui.add_enabled(has_rrd, egui::Button::new("Save .rrd…")).clicked() {
            app.open_dialog(DialogPurpose::SaveRecording);
        }
        let has_result = app.run.result.is_some();
        if ui
            .add_enabled(has_result, egui::Button::new("Export results…"))
            .clicked()
        {
            app.open_dialog(DialogPurpose::ExportFolder);
        }
    });
    let notes = match &app.run.result {
        Some(result) if !app.run.status.is_active() => &result.notes,
        _ => &app.run.notes,
    };
    for note in notes {
        ui.colored_label(ui.visuals().warn_fg_color, note);
    }
}

fn progress_ui(ui: &mut Ui, status: &RunStatus, progress: Option<&RunProgress>) {
    let text = match status {
        RunStatus::Idle => "No run yet.".to_owned(),
        RunStatus::Preparing => "Preparing: loading the ground motion, building the controllers…".to_owned(),
        RunStatus::Running => "Running".to_owned(),
        RunStatus::Paused => "Paused".to_owned(),
        RunStatus::Finished => "Finished".to_owned(),
        RunStatus::Cancelled => "Cancelled: nothing was written.".to_owned(),
        RunStatus::Failed(e) => format!("Failed: {e}"),
    };
    match status {
        RunStatus::Failed(_) => ui.colored_label(ui.visuals().error_fg_color, text),
        _ => ui.label(text),
    };
    if let Some(p) = progress {
        ui.add(ProgressBar::new(p.fraction()).show_percentage());
        ui.label(progress_text(p));
    }
}

/// `12.34 / 120.00 s simulated, 3.1× real time, ETA 35 s`.
pub fn progress_text(p: &RunProgress) -> String {
    let eta = if p.eta_secs.is_finite() {
        format!("ETA {:.0} s", p.eta_secs)
    } else {
        "ETA unknown".to_owned()
    };
    format!(
        "{:.2} / {:.2} s simulated, {:.2}× real time, {eta}",
        p.sim_secs, p.duration_secs, p.speed
    )
}

/// Opens the last run's recording in a Rerun viewer, or says how to get one.
fn open_in_rerun(app: &mut EditorApp) {
    open_in_rerun_at(app, None);
}

/// Opens the last run's recording in a Rerun viewer at `focus` (a time and
/// an operator), or says how to get one.
pub(super) fn open_in_rerun_at(app: &mut EditorApp, focus: Option<&crate::recording::ViewFocus>) {
    let Some(path) = app.run.result.as_ref().and_then(|r| r.rrd_path()) else {
        return;
    };
    match crate::recording::open_viewer(&path, focus) {
        Ok(shown) => {
            app.notice = Some(match focus {
                Some(f) => format!(
                    "Started a new Rerun viewer at {:.3} s, on a copy cut around it: {}",
                    f.secs,
                    shown.display()
                ),
                None => format!("Started a new Rerun viewer on {}", shown.display()),
            })
        }
        Err(e) => {
            app.error = Some(format!(
                "{e:#}. {} Or use \"Save .rrd…\" and open the file later.",
                rerun_install_hint()
            ));
        }
    }
}

/// How to install a viewer.
fn rerun_install_hint() -> &'static str {
    super::super::run::viewer_install_hint()
}
