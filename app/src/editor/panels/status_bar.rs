use egui::{ProgressBar, Slider, Ui};

use super::run_panel::progress_text;
use crate::editor::EditorApp;
use crate::editor::run::{Command, RunStatus};

/// The tool's hint, the run's progress and controls, and the time slider.
pub fn status_bar_ui(ui: &mut Ui, app: &mut EditorApp) {
    ui.horizontal(|ui| {
        let status = app.run.status.clone();
        if status.is_active() {
            if let Some(p) = app.run.progress {
                ui.add(ProgressBar::new(p.fraction()).desired_width(220.0).show_percentage());
                ui.label(progress_text(&p));
            } else {
                ui.spinner();
                ui.label("preparing the run…");
            }
            if status == RunStatus::Paused {
                if ui.button("Resume").clicked() {
                    app.run_command(Command::Resume);
                }
            } else if ui.button("Pause").clicked() {
                app.run_command(Command::Pause);
            }
            if ui.button("Cancel").clicked() {
                app.run_command(Command::Cancel);
            }
        } else if let Some(result) = &app.run.result {
            let frames = result.frames.frames();
            let end = result.frames.end_secs();
            let step = frames.get(1).map_or(0.01, |f| f.time_secs - frames[0].time_secs);
            let l = ui.label("Time");
            ui.add(
                Slider::new(&mut app.run.cursor_secs, 0.0..=end)
                    .step_by(step)
                    .suffix(" s")
                    .fixed_decimals(2),
            )
            .labelled_by(l.id);
            if ui.button("◀").on_hover_text("Previous frame").clicked() {
                app.run.cursor_secs = (app.run.cursor_secs - step).max(0.0);
            }
            let play = if app.run.playing { "Stop" } else { "Play" };
            if ui.button(play).clicked() {
                app.run.playing = !app.run.playing;
                app.run.show_run = true;
            }
            if ui.button("▶").on_hover_text("Next frame").clicked() {
                app.run.cursor_secs = (app.run.cursor_secs + step).min(end);
            }
            if app.run.playing {
                let dt = f64::from(ui.input(|i| i.stable_dt));
                app.run.cursor_secs += dt;
                if app.run.cursor_secs >= end {
                    app.run.cursor_secs = end;
                    app.run.playing = false;
                }
            }
            ui.checkbox(&mut app.run.show_run, "show run");
        }
        ui.separator();
        let issues = &app.check.issues;
        ui.label(format!(
            "{} errors, {} warnings",
            issues.errors.len(),
            issues.warnings.len()
        ));
        ui.separator();
        ui.weak(app.tool.hint());
    });
}
