use egui::{Color32, Label, ProgressBar, RichText, Slider, SliderClamping, Ui};

use super::run_panel::progress_text;
use crate::editor::EditorApp;
use crate::editor::run::{Command, RunStatus};

/// The tool's hint, the run's progress and controls, and the time slider.
pub fn status_bar_ui(ui: &mut Ui, app: &mut EditorApp) {
    let issues = &app.check.issues;
    let issues_text = format!("{} errors, {} warnings", issues.errors.len(), issues.warnings.len());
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
            let reserved = trailing_points(ui, &issues_text);
            ui.spacing_mut().slider_width = time_slider_width(ui.available_width(), reserved);
            ui.add(
                Slider::new(&mut app.run.cursor_secs, 0.0..=end)
                    .step_by(step)
                    .suffix(" s")
                    .fixed_decimals(2)
                    // Only a drag snaps to the output frames: `Always` would
                    // round the cursor to a frame on every repaint, undoing
                    // the contact inspector's one-step moves.
                    .clamping(SliderClamping::Edits),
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
            playback_speed_ui(ui, &mut app.run.playback_speed);
            if app.run.playing {
                let dt = f64::from(ui.input(|i| i.stable_dt));
                app.run.cursor_secs += dt * app.run.playback_speed;
                if app.run.cursor_secs >= end {
                    app.run.cursor_secs = end;
                    app.run.playing = false;
                }
            }
            ui.checkbox(&mut app.run.show_run, "show run");
        }
        ui.separator();
        ui.label(issues_text);
        ui.separator();
        // The hint gives way to the slider: cut short, in full on hover.
        ui.add(Label::new(RichText::new(app.tool.hint()).weak()).truncate());
    });
}

/// The playback speeds offered, simulated seconds per second: down to
/// 0.01×, at which a 5 ms impact lasts half a second on screen.
pub const PLAYBACK_SPEEDS: [f64; 7] = [1.0, 0.5, 0.25, 0.1, 0.05, 0.02, 0.01];

fn speed_text(speed: f64) -> String {
    format!("{speed}×")
}

/// The playback speed, chosen from [`PLAYBACK_SPEEDS`].
fn playback_speed_ui(ui: &mut Ui, speed: &mut f64) {
    // Labelled, so that a screen reader (and a test) can name it.
    egui::ComboBox::new("playback speed", "speed")
        .selected_text(speed_text(*speed))
        .width(64.0)
        .show_ui(ui, |ui| {
            for s in PLAYBACK_SPEEDS {
                ui.selectable_value(speed, s, speed_text(s));
            }
        })
        .response
        .on_hover_text("playback speed: simulated seconds per second");
}

/// The time slider's rail never gets narrower than this, points: a 120 s
/// run is still scrubbed in steps of well under a second.
pub const MIN_TIME_SLIDER_POINTS: f32 = 200.0;

/// The rail width of the time slider: whatever of `available_points` the
/// controls after it (`reserved_points`) leave, but not below
/// [`MIN_TIME_SLIDER_POINTS`].
pub fn time_slider_width(available_points: f32, reserved_points: f32) -> f32 {
    (available_points - reserved_points).max(MIN_TIME_SLIDER_POINTS)
}

/// Room for what follows the slider's rail on the status bar, points: its
/// value box, the frame and play buttons, the playback speed, the "show run" box, the issue
/// count and a short start of the tool hint.
fn trailing_points(ui: &Ui, issues_text: &str) -> f32 {
    let font = egui::TextStyle::Body.resolve(ui.style());
    let text = |t: &str| {
        ui.painter()
            .layout_no_wrap(t.to_owned(), font.clone(), Color32::WHITE)
            .size()
            .x
    };
    let spacing = ui.spacing();
    let button = |t: &str| text(t) + 2.0 * spacing.button_padding.x;
    let value_box = text("120.00 s") + 2.0 * spacing.button_padding.x;
    let controls = button("◀") + button("Stop") + button("▶");
    let checkbox = spacing.icon_width + spacing.icon_spacing + text("show run");
    let speed = 64.0 + spacing.icon_width + 2.0 * spacing.button_padding.x;
    let separators = 2.0 * (spacing.item_spacing.x + 6.0);
    let hint = 160.0;
    value_box + controls + speed + checkbox + text(issues_text) + separators + hint + 9.0 * spacing.item_spacing.x
}

#[cfg(test)]
mod tests {
    use super::{MIN_TIME_SLIDER_POINTS, time_slider_width};

    #[test]
    fn the_slider_takes_what_the_controls_leave_but_not_less_than_the_minimum() {
        assert_eq!(time_slider_width(1500.0, 600.0), 900.0);
        assert_eq!(time_slider_width(500.0, 600.0), MIN_TIME_SLIDER_POINTS);
    }
}
