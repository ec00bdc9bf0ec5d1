use egui::{CentralPanel, Id, Modal, Panel, RichText};

use super::{EditorApp, PendingAction};
use crate::editor::files::DialogOutcome;
use crate::editor::panels;
use crate::editor::plan::plan_view_ui;

impl EditorApp {
    /// Draws the whole editor for one frame.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        let started = std::time::Instant::now();
        if let Some(last) = self.last_frame_at.replace(started) {
            self.frame_interval_secs = last.elapsed().as_secs_f32();
        }
        self.run.poll();
        self.motion.poll();
        self.check.update(&self.doc);
        let repaint_ctx = ctx.clone();
        self.motion.request(
            &self.doc.scenario.ground_motion,
            self.files.base_dir(),
            self.doc.scenario.walk_threshold_gal,
            move || repaint_ctx.request_repaint(),
        );
        self.handle_close_request(&ctx);
        self.autosave_if_due(&ctx);

        Panel::top("menu bar").show(ui, |ui| panels::menu_bar_ui(ui, self));
        Panel::bottom("status bar").show(ui, |ui| panels::status_bar_ui(ui, self));
        Panel::left("tools")
            .resizable(true)
            .default_size(190.0)
            .show(ui, |ui| panels::tools_panel_ui(ui, self));
        // Wide enough by default for the contacts table's six columns; the
        // minimum keeps the operator results and the inspector readable.
        Panel::right("side panel")
            .resizable(true)
            .default_size(520.0)
            .min_size(340.0)
            .show(ui, |ui| panels::side_panel_ui(ui, self));
        CentralPanel::no_frame().show(ui, |ui| plan_view_ui(ui, self));

        self.dialogs_ui(&ctx);
        super::shortcuts::shortcuts(&ctx, self);
        if !ctx.egui_is_using_pointer() && ctx.memory(|m| m.focused().is_none()) {
            // A dragged value or a typed name is one edit until let go.
            self.history.seal();
        }
        if self.run.status.is_active() || self.run.playing {
            // Animate the run at display rate.
            ctx.request_repaint();
        }
        let busy = self.motion.is_loading();
        if let Some(shot) = &mut self.screenshot {
            shot.tick(&ctx, busy);
        }
        let title = self.window_title();
        if title != self.title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.title = title;
        }
        if self.quit_confirmed {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        self.frame_time_secs = started.elapsed().as_secs_f32();
    }

    fn handle_close_request(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.viewport().close_requested()) && !self.quit_confirmed && self.screenshot.is_none() {
            if self.is_dirty() {
                ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
                self.pending = Some(PendingAction::Quit);
            } else {
                self.drop_autosave();
                self.quit_confirmed = true;
            }
        }
    }

    fn dialogs_ui(&mut self, ctx: &egui::Context) {
        self.recovery_offer_ui(ctx);
        if let Some(dialog) = &mut self.dialog {
            match dialog.ui(ctx) {
                DialogOutcome::Open => {}
                DialogOutcome::Cancelled => {
                    self.dialog = None;
                    self.then_save_scenario = None;
                }
                DialogOutcome::Chosen(purpose, path) => {
                    self.dialog = None;
                    self.dialog_chose(purpose, path);
                }
            }
        }
        if self.dialog.is_none()
            && let Some(question) = &self.layout_question
            && let Some(answer) = question.ui(ctx)
        {
            self.answer_layout_question(answer);
        }
        if self.dialog.is_none()
            && self.layout_question.is_none()
            && let Some(action) = self.pending.clone()
        {
            let mut answer = None;
            Modal::new(Id::unique("unsaved changes")).show(ctx, |ui| {
                ui.heading("Unsaved changes");
                ui.label(format!(
                    "{} has changes that are not saved. Save them first?",
                    self.files.display_name()
                ));
                ui.horizontal(|ui| {
                    if ui.button("Save").clicked() {
                        answer = Some(1);
                    }
                    if ui.button("Discard changes").clicked() {
                        answer = Some(2);
                    }
                    if ui.button("Cancel").clicked() {
                        answer = Some(3);
                    }
                });
            });
            match answer {
                // Without a file name, save opens the Save As dialog and the
                // action waits for it.
                Some(1) if self.save() => {
                    self.pending = None;
                    self.perform(action);
                }
                Some(2) => {
                    self.pending = None;
                    self.perform(action);
                }
                Some(3) => self.pending = None,
                _ => {}
            }
        }
        if let Some(error) = self.error.clone() {
            let mut close = false;
            egui::Window::new("Error")
                .id(Id::unique("error window"))
                .collapsible(false)
                .resizable(true)
                .default_width(520.0)
                .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 60.0))
                .show(ctx, |ui| {
                    ui.label(RichText::new(error).color(ui.visuals().error_fg_color));
                    if ui.button("Dismiss").clicked() {
                        close = true;
                    }
                });
            if close {
                self.error = None;
            }
        }
    }
}

impl eframe::App for EditorApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        EditorApp::ui(self, ui);
    }

    fn on_exit(&mut self) {
        self.save_settings();
    }
}
