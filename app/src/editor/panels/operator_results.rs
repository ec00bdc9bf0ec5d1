use egui::{CollapsingHeader, Grid, Label, RichText, Ui};
use quakesway_sim::runner::{OperatorSummary, Summary};

use crate::editor::plan::PlanStyle;

/// Up to this many operators show their details open: more would push the
/// contacts out of sight.
const OPEN_UP_TO: usize = 3;

/// One collapsing row per operator: the header says who, whether and when
/// they fell and how badly they were hurt; the body the peak forces, the
/// worst obstacle and the walk. Label and value stack in two narrow columns
/// so the side panel needs no horizontal scrolling at its default width.
pub fn operator_results_ui(ui: &mut Ui, summary: &Summary) {
    let open = summary.operators.len() <= OPEN_UP_TO;
    for op in &summary.operators {
        let header = format!("{}: {}, {}", op.name, fell_text(op), op.injury.severity.name());
        CollapsingHeader::new(RichText::new(header).color(PlanStyle::severity(op.injury.severity)))
            .id_salt(("operator result", &op.name))
            .default_open(open)
            .show(ui, |ui| operator_details_ui(ui, op));
    }
}

fn operator_details_ui(ui: &mut Ui, op: &OperatorSummary) {
    Grid::new(("operator details", &op.name))
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            let row = |ui: &mut Ui, key: &str, value: String| {
                ui.weak(key);
                ui.add(Label::new(value).wrap());
                ui.end_row();
            };
            let p = &op.peak_contact_force_n;
            row(
                ui,
                "Peak force",
                format!(
                    "head {:.2} · hip {:.2} · foot {:.2} kN",
                    p.head.magnitude / 1000.0,
                    p.hip.magnitude / 1000.0,
                    p.foot.magnitude / 1000.0
                ),
            );
            row(
                ui,
                "Worst obstacle",
                op.worst_obstacle.as_ref().map_or("—".to_owned(), |hit| {
                    format!(
                        "{} ({}, {:.2} kN at {:.2} s)",
                        hit.obstacle,
                        hit.particle.name(),
                        hit.peak_force_n / 1000.0,
                        hit.secs
                    )
                }),
            );
            row(ui, "Fell", fell_text(op));
            if let Some(t) = op.down_secs {
                row(ui, "Down", format!("at rest on the floor from {t:.2} s"));
            }
            if let Some(floor) = floor_impact_text(op) {
                row(ui, "Floor impact", floor);
            }
            ui.weak("Injury");
            ui.label(
                RichText::new(op.injury.severity.name())
                    .color(PlanStyle::severity(op.injury.severity))
                    .strong(),
            );
            ui.end_row();
            row(
                ui,
                "Walking from",
                op.walking_started_secs
                    .map_or("stood".to_owned(), |t| format!("{t:.2} s")),
            );
            row(
                ui,
                "Goal reached",
                op.reached_goal_secs.map_or("—".to_owned(), |t| format!("{t:.2} s")),
            );
        });
}

/// `fell forward at 62.41 s`, or `did not fall`.
fn fell_text(op: &OperatorSummary) -> String {
    match (op.fell, op.fall_secs, op.fall_direction) {
        (true, Some(t), Some(d)) => format!("fell {} at {t:.2} s", format!("{d:?}").to_lowercase()),
        (true, Some(t), None) => format!("fell at {t:.2} s"),
        (true, None, _) => "fell".to_owned(),
        (false, ..) => "did not fall".to_owned(),
    }
}

/// `head 3.1 m/s · hip 2.2 m/s`: how fast head and hip met the floor.
fn floor_impact_text(op: &OperatorSummary) -> Option<String> {
    let parts: Vec<String> = [("head", op.head_impact_speed_m_s), ("hip", op.hip_impact_speed_m_s)]
        .into_iter()
        .filter_map(|(name, speed)| speed.map(|v| format!("{name} {v:.1} m/s")))
        .collect();
    (!parts.is_empty()).then(|| parts.join(" · "))
}
