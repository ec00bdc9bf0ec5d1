use egui::{CollapsingHeader, Grid, Ui};
use quakesway_sim::operator::Stature;

use super::fields::{number_row, point_row, set_label, text_row};
use crate::editor::document::Document;

/// An operator's exact values: name, start, heading, route, walking speed,
/// reaction delay, stature and body.
pub fn operator_ui(ui: &mut Ui, doc: &mut Document, i: usize, name: &str) -> Option<String> {
    let o = doc.operator_mut(i)?;
    let mut changed = None;
    let mut set = |field: &str| changed = Some(set_label(field, name));
    Grid::new("operator grid").num_columns(2).striped(true).show(ui, |ui| {
        if text_row(ui, "Name", &mut o.name) {
            set("name");
        }
        if point_row(ui, "Start", &mut o.start_m, 0.05) {
            set("start");
        }
        let l = ui.label("Heading");
        ui.horizontal(|ui| {
            let mut fixed = o.heading_deg.is_some();
            if ui.checkbox(&mut fixed, "fixed").labelled_by(l.id).changed() {
                o.heading_deg = fixed.then_some(90.0);
                set("heading");
            }
            match &mut o.heading_deg {
                Some(h) => {
                    if ui
                        .add(egui::DragValue::new(h).speed(1.0).range(-360.0..=360.0).suffix("°"))
                        .labelled_by(l.id)
                        .changed()
                    {
                        set("heading");
                    }
                }
                None => {
                    ui.weak("towards the route");
                }
            }
        });
        ui.end_row();
        if number_row(ui, "Walking speed", &mut o.walking_speed_m_s, 0.01, 0.0..=3.0, " m/s") {
            set("walking speed");
        }
        if number_row(
            ui,
            "Reaction delay",
            &mut o.reaction_delay_secs,
            0.1,
            0.0..=3600.0,
            " s",
        ) {
            set("reaction delay");
        }
    });
    ui.separator();
    ui.label("Route (start → waypoints → goal)");
    let mut remove = None;
    Grid::new("route grid").num_columns(3).show(ui, |ui| {
        for (k, w) in o.waypoints_m.iter_mut().enumerate() {
            let label = format!("Waypoint {}", k + 1);
            let l = ui.label(&label);
            ui.horizontal(|ui| {
                for axis in 0..2 {
                    if ui
                        .add(
                            egui::DragValue::new(&mut w[axis])
                                .speed(0.05)
                                .suffix(" m")
                                .max_decimals(4),
                        )
                        .labelled_by(l.id)
                        .changed()
                    {
                        changed = Some(set_label(&label.to_lowercase(), name));
                    }
                }
            });
            if ui.button("Remove").on_hover_text(format!("Remove {label}")).clicked() {
                remove = Some(k);
            }
            ui.end_row();
        }
    });
    if let Some(k) = remove {
        o.waypoints_m.remove(k);
        changed = Some(format!("Remove waypoint {} of {name}", k + 1));
    }
    Grid::new("goal grid").num_columns(2).show(ui, |ui| {
        let l = ui.label("Goal");
        ui.horizontal(|ui| {
            let mut has = o.goal_m.is_some();
            if ui.checkbox(&mut has, "walks to").labelled_by(l.id).changed() {
                o.goal_m = has.then_some(o.start_m);
                changed = Some(set_label("goal", name));
            }
            if let Some(g) = &mut o.goal_m {
                for axis in 0..2 {
                    if ui
                        .add(
                            egui::DragValue::new(&mut g[axis])
                                .speed(0.05)
                                .suffix(" m")
                                .max_decimals(4),
                        )
                        .labelled_by(l.id)
                        .changed()
                    {
                        changed = Some(set_label("goal", name));
                    }
                }
            } else {
                ui.weak("stands");
            }
        });
        ui.end_row();
        let l = ui.label("Stature");
        ui.horizontal(|ui| {
            let mut has = o.stature.is_some();
            if ui.checkbox(&mut has, "scaled").labelled_by(l.id).changed() {
                o.stature = has.then_some(Stature::DEFAULT);
                changed = Some(set_label("stature", name));
            }
            if let Some(s) = &mut o.stature {
                let h = ui
                    .add(
                        egui::DragValue::new(&mut s.height_m)
                            .speed(0.01)
                            .range(0.5..=2.5)
                            .suffix(" m"),
                    )
                    .labelled_by(l.id);
                let m = ui
                    .add(
                        egui::DragValue::new(&mut s.mass_kg)
                            .speed(0.5)
                            .range(10.0..=300.0)
                            .suffix(" kg"),
                    )
                    .labelled_by(l.id);
                if h.changed() || m.changed() {
                    changed = Some(set_label("stature", name));
                }
            } else {
                ui.weak("1.70 m, 65 kg");
            }
        });
        ui.end_row();
    });
    CollapsingHeader::new("Body (MODEL.md §2.4)").show(ui, |ui| {
        let b = &mut o.body;
        let rows: [(&str, &mut f64, f64, &str); 20] = [
            ("Feet (cart) mass", &mut b.cart_mass_kg, 0.1, " kg"),
            ("Leg mass", &mut b.leg_mass_kg, 0.1, " kg"),
            ("Ankle to leg CoM", &mut b.leg_com_m, 0.005, " m"),
            ("Leg length", &mut b.leg_length_m, 0.005, " m"),
            ("Leg inertia", &mut b.leg_inertia_kg_m2, 0.01, " kg·m²"),
            ("Pelvis mass", &mut b.hip_mass_kg, 0.1, " kg"),
            ("Trunk mass", &mut b.trunk_mass_kg, 0.1, " kg"),
            ("Hip to trunk CoM", &mut b.trunk_com_m, 0.005, " m"),
            ("Trunk length", &mut b.trunk_length_m, 0.005, " m"),
            ("Trunk inertia", &mut b.trunk_inertia_kg_m2, 0.01, " kg·m²"),
            ("Head mass", &mut b.head_mass_kg, 0.1, " kg"),
            ("Head radius", &mut b.head_radius_m, 0.005, " m"),
            ("Hip radius", &mut b.hip_radius_m, 0.005, " m"),
            ("Foot radius", &mut b.foot_radius_m, 0.005, " m"),
            ("Gravity", &mut b.gravity_m_s2, 0.01, " m/s²"),
            ("Fall angle", &mut b.fall_angle_deg, 0.5, "°"),
            ("Fall head height", &mut b.fall_head_height_fraction, 0.01, " of L1+L2"),
            ("Turn rate", &mut b.max_turn_rate_deg_per_s, 1.0, " °/s"),
            ("Step-out forward", &mut b.sagittal.step_out_m, 0.01, " m"),
            ("Step-out sideways", &mut b.frontal.step_out_m, 0.01, " m"),
        ];
        Grid::new("body grid").num_columns(2).striped(true).show(ui, |ui| {
            for (label, value, speed, suffix) in rows {
                if number_row(ui, label, value, speed, f64::MIN..=f64::MAX, suffix) {
                    changed = Some(set_label(&label.to_lowercase(), name));
                }
            }
        });
        if ui.button("Reset body to default").clicked() {
            *b = quakesway_sim::operator::Body::default();
            changed = Some(format!("Reset body of {name}"));
        }
    });
    changed
}
