use egui::{Grid, Label, RichText, Ui};
use quakesway_sim::injury::Hit;
use quakesway_sim::runner::Summary;

use crate::editor::results::{ContactEpisode, contact_injuries, pair_label};

/// What the user asked of the contact shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InspectorAction {
    /// Move the time cursor to this time, s.
    ShowAt(f64),
    /// Open the recording in Rerun at the contact.
    OpenInRerun,
}

/// The details of one contact: both parties, its times, peak force, closing
/// speed and the injury findings it caused. `has_rrd` enables the Rerun button.
pub fn contact_inspector_ui(
    ui: &mut Ui,
    episode: &ContactEpisode,
    summary: &Summary,
    has_rrd: bool,
) -> Option<InspectorAction> {
    let mut action = None;
    ui.label(RichText::new("Contact").strong());
    Grid::new("contact inspector")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            let row = |ui: &mut Ui, key: &str, value: String| {
                ui.weak(key);
                ui.add(Label::new(value).wrap());
                ui.end_row();
            };
            row(
                ui,
                "Between",
                format!("{}'s {}", episode.operator, episode.particle.name()),
            );
            row(ui, "and", other_text(&episode.other));
            row(ui, "Kind", pair_label(episode.pair).to_owned());
            row(ui, "Started", format!("{:.3} s", episode.started_secs));
            row(
                ui,
                "Peak",
                match (episode.peak_force_n, episode.peak_secs) {
                    (Some(f), Some(t)) => format!("{:.2} kN ({f:.0} N) at {t:.3} s", f / 1000.0),
                    _ => "not known: the contact was still on at the end".to_owned(),
                },
            );
            row(
                ui,
                "Ended",
                match (episode.ended_secs, episode.duration_secs()) {
                    (Some(t), Some(d)) => format!("{t:.3} s, after {:.1} ms", 1000.0 * d),
                    _ => "still on at the end of the run".to_owned(),
                },
            );
            row(
                ui,
                "Closing speed",
                episode.closing_speed_m_s.map_or_else(
                    || "in the curve below, from the recording".to_owned(),
                    |v| format!("{v:.2} m/s"),
                ),
            );
        });
    let injuries = contact_injuries(episode, summary);
    ui.label(RichText::new("Injury findings from this contact").weak());
    if injuries.is_empty() {
        ui.indent("no contact injuries", |ui| ui.label("none"));
    }
    ui.indent("contact injuries", |ui| {
        for line in injuries {
            ui.add(Label::new(line).wrap());
        }
    });
    ui.horizontal_wrapped(|ui| {
        let peak = episode.focus_secs();
        if ui.button("Show the peak").clicked() {
            action = Some(InspectorAction::ShowAt(peak));
        }
        if ui
            .add_enabled(has_rrd, egui::Button::new("Open in Rerun at this contact"))
            .on_hover_text(format!(
                "a viewer of its own, at {peak:.3} s, framing {}",
                episode.operator
            ))
            .on_disabled_hover_text("this run has no .rrd recording; the Runs tab says why")
            .clicked()
        {
            action = Some(InspectorAction::OpenInRerun);
        }
    });
    action
}

fn other_text(other: &Hit) -> String {
    match other {
        Hit::Operator { operator, particle } => format!("{operator}'s {}", particle.name()),
        Hit::Obstacle { obstacle } => format!("obstacle \"{obstacle}\""),
        Hit::Floor => "the floor".to_owned(),
    }
}
