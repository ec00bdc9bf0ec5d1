use egui::{Key, KeyboardShortcut, Modifiers};
use glam::DVec2;

use super::{EditorApp, PendingAction};
use crate::editor::plan::Tool;

const UNDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
const REDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z);
const REDO_Y: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Y);
const SAVE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
const OPEN: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::O);
const NEW: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::N);
const COPY: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::C);
const CUT: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::X);
const PASTE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::V);
const SELECT_ALL: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::A);

/// Keyboard shortcuts, unless a text field or dialog has the keyboard.
pub fn shortcuts(ctx: &egui::Context, app: &mut EditorApp) {
    if app.dialog.is_some() || app.pending.is_some() {
        return;
    }
    // File shortcuts work even while typing.
    if ctx.input_mut(|i| i.consume_shortcut(&SAVE)) {
        app.save();
    }
    if ctx.input_mut(|i| i.consume_shortcut(&OPEN)) {
        app.guard(PendingAction::OpenDialog);
    }
    if ctx.input_mut(|i| i.consume_shortcut(&NEW)) {
        app.guard(PendingAction::New);
    }
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    // Longest first: Ctrl+Shift+Z must not be taken for Ctrl+Z.
    if ctx.input_mut(|i| i.consume_shortcut(&REDO) || i.consume_shortcut(&REDO_Y)) {
        app.redo();
    }
    if ctx.input_mut(|i| i.consume_shortcut(&UNDO)) {
        app.undo();
    }
    // The platform turns Ctrl+C/X/V into Copy, Cut and Paste events; tests
    // and some platforms send the keys themselves.
    let (copy, cut, paste) = ctx.input_mut(|i| {
        let mut copy = i.consume_shortcut(&COPY);
        let mut cut = i.consume_shortcut(&CUT);
        let mut paste = i.consume_shortcut(&PASTE);
        for e in &i.events {
            match e {
                egui::Event::Copy => copy = true,
                egui::Event::Cut => cut = true,
                egui::Event::Paste(_) => paste = true,
                _ => {}
            }
        }
        (copy, cut, paste)
    });
    if copy || cut {
        app.copy_selection();
    }
    if cut {
        app.delete_selection();
    }
    if paste {
        app.paste();
    }
    if ctx.input_mut(|i| i.consume_shortcut(&SELECT_ALL)) {
        app.select_all();
    }
    let (delete, escape, enter, rotate, arrows, shift) = ctx.input(|i| {
        let step = |k| if i.key_pressed(k) { 1.0 } else { 0.0 };
        (
            i.key_pressed(Key::Delete) || i.key_pressed(Key::Backspace),
            i.key_pressed(Key::Escape),
            i.key_pressed(Key::Enter),
            i.key_pressed(Key::R),
            DVec2::new(
                step(Key::ArrowRight) - step(Key::ArrowLeft),
                step(Key::ArrowUp) - step(Key::ArrowDown),
            ),
            i.modifiers.shift,
        )
    });
    if delete {
        app.delete_selection();
    }
    if rotate {
        let step = app.settings.snap.angle_step_deg.max(1.0);
        app.rotate_selection(if shift { -step } else { step });
    }
    if arrows != DVec2::ZERO {
        let step = if app.settings.snap.grid {
            app.settings.snap.grid_step_m
        } else {
            0.01
        };
        app.nudge_selection(arrows * step);
    }
    if escape || (enter && app.tool == Tool::Wall) {
        app.wall_chain = None;
        if escape {
            app.tool = Tool::Select;
            app.drag = None;
        }
    }
}
