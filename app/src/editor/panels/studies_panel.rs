use std::path::PathBuf;

use egui::{Color32, RichText, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points, VLine};

use crate::cli::study::{FragilityCurve, RiskOutcome, level_axis, measure_label};
use crate::editor::EditorApp;
use crate::editor::study::StudyView;

/// The outcomes' colours in the fragility plot: those of `fragility.png`.
const OUTCOME_COLOURS: [Color32; 3] = [
    Color32::from_rgb(31, 119, 180),
    Color32::from_rgb(214, 39, 40),
    Color32::from_rgb(44, 160, 44),
];

/// The Studies tab: open a study's output folder, see its fragility curves,
/// and choose the level and outcome of the risk map on the plan.
pub fn studies_panel_ui(ui: &mut Ui, app: &mut EditorApp) {
    ui.heading("Studies");
    ui.horizontal(|ui| {
        let label = ui.label("Results folder");
        let edit = ui.text_edit_singleline(&mut app.study_dir).labelled_by(label.id);
        let enter = edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if ui.button("Open").clicked() || enter {
            let dir = PathBuf::from(app.study_dir.trim());
            app.open_study(&dir);
        }
    });
    if let Some(error) = &app.study_error {
        ui.colored_label(ui.visuals().error_fg_color, error);
    }
    let mut open_scenario = None;
    let Some(view) = &mut app.study else {
        ui.label(
            "Open the --out folder of `quakesway study run`, after `quakesway study collect`, \
             to see its fragility curves and its risk map on the plan.",
        );
        return;
    };
    let results = &view.results;
    ui.label(RichText::new(&results.manifest.name).strong());
    ui.label(format!(
        "{} cases, {} finished; levels in {}",
        results.manifest.cases,
        results.fragility.finished_cases,
        measure_label(results.manifest.measure)
    ));
    if let Some(scenario) = &results.scenario {
        // The study's scenario is canonical already (StudyResults::open).
        let same = app
            .files
            .scenario_path
            .as_ref()
            .is_some_and(|p| std::fs::canonicalize(p).unwrap_or_else(|_| p.clone()) == *scenario);
        if !same {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("The study's room is that of {}.", scenario.display()),
            );
            if ui.button("Open the study's scenario").clicked() {
                open_scenario = Some(scenario.clone());
            }
        }
    }
    ui.separator();
    ui.label(RichText::new("Fragility, all operators").strong());
    fragility_plot_ui(ui, view);
    ui.separator();
    risk_map_controls_ui(ui, view);
    if let Some(path) = open_scenario {
        app.open_path(&path);
    }
}

fn fragility_plot_ui(ui: &mut Ui, view: &StudyView) {
    let curves: Vec<&FragilityCurve> = view
        .results
        .fragility
        .curves
        .iter()
        .filter(|c| c.group == "overall")
        .collect();
    let (lo, hi) = level_axis(&curves, view.results.manifest.measure);
    Plot::new("study fragility")
        .height(200.0)
        .legend(Legend::default())
        .include_y(0.0)
        .include_y(1.0)
        .x_axis_label(measure_label(view.results.manifest.measure))
        .y_axis_label("probability")
        .allow_scroll(false)
        .show(ui, |plot| {
            for (i, curve) in curves.iter().enumerate() {
                let colour = OUTCOME_COLOURS[i % OUTCOME_COLOURS.len()];
                let name = curve.outcome.replace('_', " ");
                let fractions: Vec<[f64; 2]> = curve
                    .counts
                    .iter()
                    .filter(|n| n.trials > 0)
                    .map(|n| [n.level, n.events as f64 / n.trials as f64])
                    .collect();
                plot.points(Points::new(name.clone(), fractions).color(colour).radius(4.0));
                if let (Some(fit), true) = (&curve.fit, hi > lo && lo.is_finite()) {
                    let line: PlotPoints<'_> = (0..=120)
                        .map(|k| {
                            let x = lo + (hi - lo) * f64::from(k) / 120.0;
                            [x, if x > 0.0 { fit.probability(x) } else { 0.0 }]
                        })
                        .collect();
                    plot.line(Line::new(name, line).color(colour).width(2.0));
                }
            }
            if let Some(level) = view.level_value() {
                plot.vline(VLine::new("risk map level", level).color(Color32::GRAY));
            }
        });
    for c in &curves {
        match (&c.fit, &c.problem) {
            (Some(f), _) => ui.label(format!(
                "{}: median {:.2}, β {:.2}",
                c.outcome.replace('_', " "),
                f.median,
                f.beta
            )),
            (None, Some(p)) => ui.weak(format!("{}: no curve: {p}", c.outcome.replace('_', " "))),
            (None, None) => ui.weak(c.outcome.replace('_', " ")),
        };
    }
}

fn risk_map_controls_ui(ui: &mut Ui, view: &mut StudyView) {
    ui.label(RichText::new("Risk map").strong());
    let Some(map) = view.risk_map() else {
        ui.label("This study places no operator on a position grid, so it has no risk map.");
        return;
    };
    let levels = map.levels.clone();
    let measure = map.measure;
    ui.checkbox(&mut view.overlay, "Show on the plan");
    ui.horizontal_wrapped(|ui| {
        ui.label("Outcome");
        for outcome in RiskOutcome::ALL {
            ui.selectable_value(&mut view.outcome, outcome, outcome.label());
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(measure_label(measure));
        for (i, level) in levels.iter().enumerate() {
            ui.selectable_value(&mut view.level, i, format!("{level}"));
        }
    });
    let mut cells: Vec<(String, f64)> = view
        .cells()
        .into_iter()
        .filter_map(|(c, _, p)| {
            p.map(|p| {
                (
                    format!("{} at ({:.1}, {:.1}) m", c.operator, c.point_m[0], c.point_m[1]),
                    p,
                )
            })
        })
        .collect();
    cells.sort_by(|a, b| b.1.total_cmp(&a.1));
    ui.label(format!("The most dangerous of {} cells:", cells.len()));
    for (name, p) in cells.iter().take(5) {
        ui.label(format!("{:>4.0} %  {name}", 100.0 * p));
    }
}
