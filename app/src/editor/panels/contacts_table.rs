use egui::{ComboBox, Grid, RichText, Role, ScrollArea, TextEdit, Ui, WidgetInfo};
use quakesway_sim::contact::PairKind;
use quakesway_sim::injury::Hit;
use quakesway_sim::operator::ParticleKind;

use crate::editor::results::{ContactColumn, ContactEpisode, ContactTable, pair_label};

/// The filters and the table of contacts, one row per contact, sorted by a
/// click on a header. Returns the index of the episode clicked, if any.
pub fn contacts_table_ui(ui: &mut Ui, table: &mut ContactTable) -> Option<usize> {
    filters_ui(ui, table);
    let rows = table.rows();
    ui.weak(format!("{} of {} contacts", rows.len(), table.episodes().len()));
    if rows.is_empty() {
        return None;
    }
    let mut clicked = None;
    let mut sort_by = None;
    ScrollArea::both()
        .id_salt("contacts table")
        .max_height(200.0)
        .auto_shrink([false, true])
        .show(ui, |ui| {
            Grid::new("contacts grid")
                .striped(true)
                .num_columns(6)
                .spacing([6.0, 2.0])
                .show(ui, |ui| {
                    let (sorted, descending) = table.sort();
                    for column in ContactColumn::ALL {
                        let arrow = match (column == sorted, descending) {
                            (false, _) => "",
                            (true, true) => " ⬇",
                            (true, false) => " ⬆",
                        };
                        let header = RichText::new(format!("{}{arrow}", column.title())).strong();
                        if ui
                            .selectable_label(column == sorted, header)
                            .on_hover_text(format!("{}; click to sort by it, again to reverse", column.hint()))
                            .clicked()
                        {
                            sort_by = Some(column);
                        }
                    }
                    ui.end_row();
                    for i in rows {
                        let episode = &table.episodes()[i];
                        if row_ui(ui, episode, table.selected_index() == Some(i)) {
                            clicked = Some(i);
                        }
                    }
                });
        });
    if let Some(column) = sort_by {
        table.sort_by(column);
    }
    clicked
}

fn filters_ui(ui: &mut Ui, table: &mut ContactTable) {
    ui.horizontal_wrapped(|ui| {
        let operators = table.operators();
        let l = ui.label("Party");
        ComboBox::from_id_salt("contact party filter")
            .selected_text(table.operator.as_deref().unwrap_or("everyone"))
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut table.operator, None, "everyone");
                for name in operators {
                    let label = name.clone();
                    ui.selectable_value(&mut table.operator, Some(name), label);
                }
            })
            .response
            .labelled_by(l.id);
        let l = ui.label("Kind");
        ComboBox::from_id_salt("contact kind filter")
            .selected_text(table.kind.map_or("all kinds", pair_label))
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut table.kind, None, "all kinds");
                for kind in [PairKind::BodyBody, PairKind::BodyObstacle, PairKind::BodyFloor] {
                    ui.selectable_value(&mut table.kind, Some(kind), pair_label(kind));
                }
            })
            .response
            .labelled_by(l.id);
    });
    ui.horizontal(|ui| {
        let l = ui.label("Find");
        ui.add(
            TextEdit::singleline(&mut table.text)
                .hint_text("operator, particle or obstacle")
                .desired_width(f32::INFINITY),
        )
        .labelled_by(l.id);
    });
}

/// Names longer than this many characters are cut short in the cells (whole
/// on hover), so that the table fits the side panel's default width while
/// the particle after the name stays in sight.
const NAME_CHARS: usize = 12;

/// One row; whether any of its cells was clicked.
fn row_ui(ui: &mut Ui, e: &ContactEpisode, selected: bool) -> bool {
    let particle = |name: &str, particle: ParticleKind| format!("{}.{}", short(name), particle.name());
    let other = match &e.other {
        Hit::Operator { operator, particle: p } => particle(operator, *p),
        Hit::Obstacle { obstacle } => short(obstacle),
        Hit::Floor => "floor".to_owned(),
    };
    let cells = [
        (format!("{:.3}", e.started_secs), None),
        (particle(&e.operator, e.particle), Some(e.party_label())),
        (other, Some(e.other_label())),
        (
            e.peak_force_n.map_or("—".to_owned(), |f| format!("{:.2}", f / 1000.0)),
            None,
        ),
        (e.duration_secs().map_or("on".to_owned(), |d| format!("{d:.3}")), None),
        (e.closing_speed_m_s.map_or("—".to_owned(), |v| format!("{v:.2}")), None),
    ];
    let mut clicked = false;
    for (k, (text, whole)) in cells.into_iter().enumerate() {
        let mut response = ui.selectable_label(selected, text.as_str());
        if let Some(whole) = whole
            && whole != text
        {
            response = response.on_hover_text(whole);
        }
        if k == 0 {
            // A screen reader (and a test) reads the whole row from its first cell.
            let description = row_description(e);
            let enabled = ui.is_enabled();
            response.widget_info(|| WidgetInfo::selected(Role::Button, enabled, selected, description.clone()));
        }
        clicked |= response.clicked();
    }
    ui.end_row();
    clicked
}

/// `reactor oper…` for a name longer than [`NAME_CHARS`].
fn short(name: &str) -> String {
    if name.chars().count() <= NAME_CHARS {
        name.to_owned()
    } else {
        let mut cut: String = name.chars().take(NAME_CHARS - 1).collect();
        cut.push('…');
        cut
    }
}

/// `Contact model-1.hip with model-2.hip, peak 1.31 kN, from 38.190 s`.
fn row_description(e: &ContactEpisode) -> String {
    let peak = e
        .peak_force_n
        .map_or("peak unknown".to_owned(), |f| format!("peak {:.2} kN", f / 1000.0));
    format!(
        "Contact {} with {}, {peak}, from {:.3} s",
        e.party_label(),
        e.other_label(),
        e.started_secs
    )
}
