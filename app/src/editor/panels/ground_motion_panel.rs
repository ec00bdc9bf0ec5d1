use egui::{Color32, ComboBox, Grid, Rangef, RichText, Ui};
use egui_plot::{HLine, Line, Plot, PlotPoints, VLine};
use quakesway_sim::ground_motion::{DEFAULT_SEED, JmaClass, SyntheticPreset};
use quakesway_sim::scenario::{GroundMotionSource, Scaling};

use super::fields::number_row;
use super::plot_ticks::PlotTicks;
use crate::editor::EditorApp;
use crate::editor::files::DialogPurpose;
use crate::editor::motion::MotionStats;

/// The ground motion: source (record files, a synthetic preset and seed, or
/// a still floor), scaling, axis rotation and window; a plot of the three
/// components and the composite with the walking threshold and trigger; PGA
/// and JMA intensity with its class.
pub fn ground_motion_ui(ui: &mut Ui, app: &mut EditorApp) {
    let before = app.doc.clone();
    let selection = app.selection.clone();
    let mut label = None;
    let mut choose_file = false;
    let gm = &mut app.doc.scenario.ground_motion;
    ui.heading("Ground motion");
    let kind = match gm.source {
        GroundMotionSource::Record { .. } => 0,
        GroundMotionSource::Synthetic { .. } => 1,
        GroundMotionSource::Still => 2,
    };
    ui.horizontal(|ui| {
        let mut chosen = kind;
        ui.radio_value(&mut chosen, 1, "Synthetic");
        ui.radio_value(&mut chosen, 0, "Record files");
        ui.radio_value(&mut chosen, 2, "Still floor");
        if chosen != kind {
            gm.source = match chosen {
                0 => GroundMotionSource::Record {
                    files: Vec::new(),
                    format: None,
                },
                1 => GroundMotionSource::Synthetic {
                    preset: SyntheticPreset::TohokuLike,
                    seed: DEFAULT_SEED,
                },
                _ => GroundMotionSource::Still,
            };
            label = Some("Change ground-motion source".to_owned());
        }
    });
    match &mut gm.source {
        GroundMotionSource::Record { files, .. } => {
            let mut remove = None;
            for (k, f) in files.iter().enumerate() {
                ui.horizontal(|ui| {
                    ui.monospace(f);
                    if ui.button("Remove").on_hover_text(format!("Remove {f}")).clicked() {
                        remove = Some(k);
                    }
                });
            }
            if let Some(k) = remove {
                files.remove(k);
                label = Some("Remove record file".to_owned());
            }
            if ui.button("Add record file…").clicked() {
                choose_file = true;
            }
            ui.weak("K-NET/KiK-net and PEER .AT2 hold one component per file; JMA and plain CSV hold all three.");
        }
        GroundMotionSource::Synthetic { preset, seed } => {
            Grid::new("synthetic grid").num_columns(2).show(ui, |ui| {
                let l = ui.label("Preset");
                ComboBox::from_id_salt("preset")
                    .selected_text(preset.name())
                    .show_ui(ui, |ui| {
                        ui.selectable_value(preset, SyntheticPreset::TohokuLike, SyntheticPreset::TohokuLike.name());
                    })
                    .response
                    .labelled_by(l.id);
                ui.end_row();
                let l = ui.label("Seed");
                if ui.add(egui::DragValue::new(seed)).labelled_by(l.id).changed() {
                    label = Some("Set seed".to_owned());
                }
                ui.end_row();
            });
        }
        GroundMotionSource::Still => {
            ui.weak("The floor does not move.");
        }
    }
    ui.separator();
    Grid::new("scaling grid").num_columns(2).show(ui, |ui| {
        let l = ui.label("Scale");
        let current = match gm.scale {
            Scaling::None => "as recorded",
            Scaling::Factor(_) => "by a factor",
            Scaling::PgaGal(_) => "to a PGA",
            Scaling::JmaIntensity(_) => "to a JMA intensity",
        };
        ComboBox::from_id_salt("scaling")
            .selected_text(current)
            .show_ui(ui, |ui| {
                for (name, value) in [
                    ("as recorded", Scaling::None),
                    ("by a factor", Scaling::Factor(1.0)),
                    ("to a PGA", Scaling::PgaGal(400.0)),
                    ("to a JMA intensity", Scaling::JmaIntensity(6.0)),
                ] {
                    if ui.selectable_label(current == name, name).clicked() && current != name {
                        gm.scale = value;
                        label = Some("Change scaling".to_owned());
                    }
                }
            })
            .response
            .labelled_by(l.id);
        ui.end_row();
        let changed = match &mut gm.scale {
            Scaling::None => false,
            Scaling::Factor(f) => number_row(ui, "Factor", f, 0.01, 0.0..=100.0, "×"),
            Scaling::PgaGal(g) => number_row(ui, "Target PGA", g, 1.0, 0.01..=10_000.0, " gal"),
            Scaling::JmaIntensity(i) => number_row(ui, "Target intensity", i, 0.1, 0.0..=7.5, ""),
        };
        if changed {
            label = Some("Set scaling".to_owned());
        }
        if number_row(ui, "Axis rotation", &mut gm.axis_rotation_deg, 1.0, -360.0..=360.0, "°") {
            label = Some("Set axis rotation".to_owned());
        }
        let l = ui.label("Window");
        ui.horizontal(|ui| {
            let mut has = gm.window_secs.is_some();
            if ui.checkbox(&mut has, "part of the record").labelled_by(l.id).changed() {
                gm.window_secs = has.then_some([0.0, 62.0]);
                label = Some("Set window".to_owned());
            }
            if let Some(w) = &mut gm.window_secs {
                let a = ui
                    .add(egui::DragValue::new(&mut w[0]).speed(0.5).suffix(" s"))
                    .labelled_by(l.id);
                ui.label("to");
                let b = ui
                    .add(egui::DragValue::new(&mut w[1]).speed(0.5).suffix(" s"))
                    .labelled_by(l.id);
                if a.changed() || b.changed() {
                    label = Some("Set window".to_owned());
                }
            }
        });
        ui.end_row();
    });
    if let Some(label) = label
        && app.doc != before
    {
        app.history.record_coalesced(label, before, selection);
    }
    if choose_file {
        app.open_dialog(DialogPurpose::ChooseRecord);
    }
    ui.separator();
    stats_ui(ui, app);
}

fn stats_ui(ui: &mut Ui, app: &EditorApp) {
    if app.motion.is_loading() {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.label("loading the ground motion…");
        });
    }
    match &app.motion.current {
        None => {}
        Some(Err(e)) => {
            ui.colored_label(ui.visuals().error_fg_color, format!("ground motion: {e}"));
        }
        Some(Ok(stats)) => {
            let class = JmaClass::from_value(stats.jma.value);
            ui.label(RichText::new(&stats.source).weak());
            Grid::new("motion stats").num_columns(2).show(ui, |ui| {
                ui.label("PGA");
                ui.label(format!(
                    "x {:.1}, y {:.1}, z {:.1} gal",
                    stats.pga_gal[0], stats.pga_gal[1], stats.pga_gal[2]
                ));
                ui.end_row();
                ui.label("Composite peak");
                ui.label(format!("{:.1} gal", stats.composite_peak_gal));
                ui.end_row();
                ui.label("JMA intensity");
                ui.label(
                    RichText::new(format!(
                        "{:.1}  (class {} / {})",
                        stats.jma.value,
                        class.label(),
                        class.ascii_label()
                    ))
                    .strong(),
                );
                ui.end_row();
                ui.label("Walking trigger");
                ui.label(match stats.trigger_secs {
                    Some(t) => format!("{t:.2} s (composite reaches {} gal)", stats.threshold_gal),
                    None => format!("never (composite stays below {} gal)", stats.threshold_gal),
                });
                ui.end_row();
                ui.label("Duration");
                ui.label(format!("{:.2} s", stats.duration_secs));
                ui.end_row();
            });
            let cursor = app.run.frame_to_show().map(|f| f.time_secs);
            motion_plot_ui(ui, stats, cursor);
        }
    }
}

/// The colours and names of the plotted components, in `MotionStats::plot` order.
const SERIES: [(Color32, &str); 4] = [
    (Color32::from_rgb(90, 170, 255), "x (east)"),
    (Color32::from_rgb(255, 140, 90), "y (north)"),
    (Color32::from_rgb(160, 200, 90), "z (up)"),
    (Color32::from_rgb(235, 235, 235), "composite"),
];
const THRESHOLD_COLOUR: Color32 = Color32::from_rgb(255, 80, 80);
const TRIGGER_COLOUR: Color32 = Color32::from_rgb(255, 200, 60);

/// The three components and the composite against time, with the walking
/// threshold, the trigger and the run's time cursor. The key is a line of
/// its own under the plot: inside, it covered the trigger, which comes
/// early in most records.
fn motion_plot_ui(ui: &mut Ui, stats: &MotionStats, cursor_secs: Option<f64>) {
    let time_ticks = PlotTicks { min_label_points: 64.0 };
    let accel_ticks = PlotTicks { min_label_points: 30.0 };
    let threshold = stats.threshold_gal;
    let trigger = stats.trigger_secs;
    let response = Plot::new("ground motion plot")
        .height(240.0)
        .grid_spacing(Rangef::new(PlotTicks::GRID_MIN_POINTS, 300.0))
        .x_grid_spacer(move |input| time_ticks.marks(input))
        .y_grid_spacer(move |input| accel_ticks.marks(input))
        .x_axis_formatter(|mark, _| PlotTicks::format(mark))
        .y_axis_formatter(|mark, _| PlotTicks::format(mark))
        .x_axis_label("time (s)")
        .y_axis_label("acceleration (gal)")
        .y_axis_min_width(36.0)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (k, (colour, name)) in SERIES.iter().enumerate() {
                let points = PlotPoints::from(stats.plot[k].clone());
                plot.line(
                    Line::new(*name, points)
                        .color(*colour)
                        .width(if k == 3 { 1.5 } else { 1.0 }),
                );
            }
            plot.hline(HLine::new("walking threshold", threshold).color(THRESHOLD_COLOUR));
            if let Some(t) = trigger {
                plot.vline(VLine::new("walking trigger", t).color(TRIGGER_COLOUR));
            }
            if let Some(t) = cursor_secs {
                plot.vline(VLine::new("time cursor", t).color(Color32::WHITE));
            }
        })
        .response;
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "Ground-motion plot"));
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 10.0;
        for (colour, name) in SERIES {
            key_ui(ui, colour, name);
        }
        key_ui(ui, THRESHOLD_COLOUR, &format!("walking threshold {threshold} gal"));
        if let Some(t) = trigger {
            key_ui(ui, TRIGGER_COLOUR, &format!("walking trigger {t:.2} s"));
        }
        if let Some(t) = cursor_secs {
            key_ui(ui, Color32::WHITE, &format!("time cursor {t:.2} s"));
        }
    });
}

/// One entry of the plot's key: a short line in the series' colour, and its name.
/// An entry is never broken over two lines: the row wraps between entries.
fn key_ui(ui: &mut Ui, colour: Color32, name: &str) {
    ui.add(egui::Label::new(RichText::new(format!("━ {name}")).color(colour)).wrap_mode(egui::TextWrapMode::Extend));
}
