use egui::{Color32, Grid, Rangef, RichText, Ui};
use egui_plot::{Line, Plot, PlotPoints, VLine};

use super::plot_ticks::PlotTicks;
use crate::editor::results::CurveState;
use crate::recording::ContactCurve;

const NORMAL_COLOUR: Color32 = Color32::from_rgb(255, 120, 200);
const TANGENTIAL_COLOUR: Color32 = Color32::from_rgb(90, 200, 230);

/// The selected contact's force curve, normal and tangential, at the rows
/// its recording holds (every step around an impact), with its overlap,
/// closing speed and impulse at the time cursor, and buttons that move the
/// cursor by one step or one output frame. Returns the time to move the
/// cursor to, if one was asked for.
pub fn contact_curve_ui(
    ui: &mut Ui,
    state: &CurveState,
    cursor_secs: f64,
    dt_secs: f64,
    frame_secs: f64,
) -> Option<f64> {
    let curve = match state {
        CurveState::Ready(curve) => curve,
        CurveState::Loading(_) => {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label("reading the contact's curve from the run's recording…");
            });
            ui.ctx().request_repaint_after(std::time::Duration::from_millis(50));
            return None;
        }
        CurveState::None => {
            ui.weak("No curve: the curve comes from the run's .rrd recording, and this run has none.");
            return None;
        }
        CurveState::Missing => {
            ui.weak("The run's recording holds no series of this contact.");
            return None;
        }
        CurveState::Failed(why) => {
            ui.colored_label(ui.visuals().error_fg_color, format!("Cannot show the curve: {why}"));
            return None;
        }
    };
    force_plot_ui(ui, curve, cursor_secs);
    let mut moved = None;
    ui.horizontal_wrapped(|ui| {
        let first = curve.times_secs.first().copied().unwrap_or(0.0);
        let last = curve.times_secs.last().copied().unwrap_or(0.0);
        let clamp = |t: f64| t.clamp(first, last);
        if ui
            .button("◀ frame")
            .on_hover_text(format!("{:.0} ms back", frame_secs * 1e3))
            .clicked()
        {
            moved = Some(clamp(cursor_secs - frame_secs));
        }
        if ui
            .button("◀ step")
            .on_hover_text(format!("{} s back", dt_secs))
            .clicked()
        {
            moved = Some(clamp(cursor_secs - dt_secs));
        }
        if ui.button("step ▶").on_hover_text(format!("{} s on", dt_secs)).clicked() {
            moved = Some(clamp(cursor_secs + dt_secs));
        }
        if ui
            .button("frame ▶")
            .on_hover_text(format!("{:.0} ms on", frame_secs * 1e3))
            .clicked()
        {
            moved = Some(clamp(cursor_secs + frame_secs));
        }
    });
    values_ui(ui, curve, cursor_secs);
    moved
}

/// Normal and tangential force, kN, against time, with the time cursor.
fn force_plot_ui(ui: &mut Ui, curve: &ContactCurve, cursor_secs: f64) {
    let points = |values: &[f64]| -> PlotPoints<'static> {
        curve
            .times_secs
            .iter()
            .zip(values)
            .map(|(t, f)| [*t, f / 1000.0])
            .collect::<Vec<_>>()
            .into()
    };
    let time_ticks = PlotTicks { min_label_points: 64.0 };
    let force_ticks = PlotTicks { min_label_points: 24.0 };
    Plot::new(("contact curve", curve.episode.as_str()))
        .height(170.0)
        .grid_spacing(Rangef::new(PlotTicks::GRID_MIN_POINTS, 300.0))
        .x_grid_spacer(move |input| time_ticks.marks(input))
        .y_grid_spacer(move |input| force_ticks.marks(input))
        .x_axis_formatter(|mark, _| PlotTicks::format(mark))
        .y_axis_formatter(|mark, _| PlotTicks::format(mark))
        .x_axis_label("time (s)")
        .y_axis_label("force (kN)")
        .y_axis_min_width(36.0)
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.line(
                Line::new("normal", points(&curve.normal_n))
                    .color(NORMAL_COLOUR)
                    .width(1.5),
            );
            plot.line(Line::new("tangential", points(&curve.tangential_n)).color(TANGENTIAL_COLOUR));
            plot.vline(VLine::new("time cursor", cursor_secs).color(Color32::WHITE));
        });
    ui.horizontal(|ui| {
        ui.label(RichText::new("━ normal").color(NORMAL_COLOUR));
        ui.label(RichText::new("━ tangential").color(TANGENTIAL_COLOUR));
        ui.weak(format!("{} rows", curve.times_secs.len()));
    });
}

/// The contact's state at the row in effect at the cursor.
fn values_ui(ui: &mut Ui, curve: &ContactCurve, cursor_secs: f64) {
    let Some(i) = curve.row_at(cursor_secs) else {
        ui.weak(format!("The cursor at {cursor_secs:.4} s is before the contact."));
        return;
    };
    Grid::new("contact at cursor")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            let mut row = |key: &str, value: String| {
                ui.weak(key);
                ui.label(value);
                ui.end_row();
            };
            row("At", format!("{:.4} s", curve.times_secs[i]));
            row("Normal force", format!("{:.0} N", curve.normal_n[i]));
            row("Tangential force", format!("{:.0} N", curve.tangential_n[i]));
            row("Overlap", format!("{:.2} mm", curve.overlap_mm[i]));
            row("Closing speed", format!("{:.3} m/s", curve.closing_speed_m_s[i]));
            row("Impulse", format!("{:.2} N·s", curve.impulse_n_s[i]));
        });
}
