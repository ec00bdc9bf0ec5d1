use egui::{Align2, Color32, FontId, Painter, Shape, Stroke};
use glam::DVec2;
use quakesway_sim::contact::ContactKey;
use quakesway_sim::injury::Severity;
use quakesway_sim::runner::Frame;

use super::paint_text::screen_dir;
use super::plan_labels::{LabelRank, PlanLabels};
use super::{PlanCamera, PlanStyle};
use crate::editor::document::{Document, ItemId, LiveCheck, Selection};

/// Each operator's start (the hip particle's footprint), heading arrow,
/// and route through the waypoints to the goal; names go to `labels`.
/// `faded` draws them as unnamed ghosts behind a run being shown.
pub fn paint_design_operators(
    painter: &Painter,
    camera: &PlanCamera,
    doc: &Document,
    check: &LiveCheck,
    selection: &Selection,
    faded: bool,
    labels: &mut PlanLabels,
) {
    let alpha = if faded { 0.35 } else { 1.0 };
    let font = (0.28 * camera.points_per_m).clamp(9.0, 13.0) as f32;
    for (i, o) in doc.scenario.operators.iter().enumerate() {
        let item = ItemId::Operator(i);
        let color = PlanStyle::operator(i).gamma_multiply(alpha);
        let start = DVec2::from(o.start_m);
        // Route first, so the body is drawn over it.
        let mut route = vec![camera.to_screen(start)];
        route.extend(o.route_m().iter().map(|p| camera.to_screen(DVec2::from(*p))));
        if route.len() > 1 {
            let route_color = PlanStyle::ROUTE.gamma_multiply(0.8 * alpha);
            painter.extend(Shape::dashed_line(&route, Stroke::new(1.5, route_color), 6.0, 4.0));
            for w in &o.waypoints_m {
                painter.circle_filled(camera.to_screen(DVec2::from(*w)), 3.0, route_color);
            }
            if let Some(g) = o.goal_m {
                paint_goal(painter, camera.to_screen(DVec2::from(g)), route_color);
            }
        }
        let r = check.hip_radius_m.get(i).copied().unwrap_or(0.16);
        let centre = camera.to_screen(start);
        let radius = camera.length(r).max(3.0);
        let outline = if selection.contains(item) {
            PlanStyle::SELECTED
        } else {
            match check.severity(item) {
                2 => PlanStyle::ERROR,
                1 => PlanStyle::WARNING,
                _ => color,
            }
        };
        painter.circle(
            centre,
            radius,
            color.gamma_multiply(0.35),
            Stroke::new(if outline == color { 1.5 } else { 2.5 }, outline),
        );
        let heading = doc.yaw_deg(item).unwrap_or(0.0).to_radians();
        let arrow = screen_dir(heading) * (radius + camera.length(0.3).max(8.0));
        painter.arrow(centre, arrow, Stroke::new(2.0, color));
        if !faded {
            // Operators stand about 2 m apart at their consoles: wrap long
            // names to that width so neighbours' names do not run together.
            let wrap = camera.length(1.6).clamp(60.0, 160.0);
            let rank = if selection.contains(item) {
                LabelRank::Selected
            } else {
                LabelRank::Operator
            };
            labels.around(rank, &o.name, centre, radius, font, wrap, PlanStyle::TEXT);
        }
    }
}

fn paint_goal(painter: &Painter, at: egui::Pos2, color: Color32) {
    let s = 5.0;
    let stroke = Stroke::new(2.0, color);
    painter.line_segment([at + egui::vec2(-s, -s), at + egui::vec2(s, s)], stroke);
    painter.line_segment([at + egui::vec2(-s, s), at + egui::vec2(s, -s)], stroke);
    painter.circle_stroke(at, s + 2.0, Stroke::new(1.0, color));
}

/// The operators of a run frame: hip and head particles coloured by mode,
/// heading, the CoP reference, and every active contact with its force.
/// With `severities` (a finished run), a ring around each hip in the colour
/// of the operator's injury severity, the mode colours kept inside it.
/// Names go to `labels`.
pub fn paint_frame(
    painter: &Painter,
    camera: &PlanCamera,
    doc: &Document,
    check: &LiveCheck,
    frame: &Frame,
    severities: Option<&[Severity]>,
    labels: &mut PlanLabels,
) {
    let font = (0.28 * camera.points_per_m).clamp(9.0, 13.0) as f32;
    for (i, op) in frame.operators.iter().enumerate() {
        let color = PlanStyle::mode(op.mode);
        let r_hip = check.hip_radius_m.get(i).copied().unwrap_or(0.16);
        let hip = camera.to_screen(op.particle_m[1].truncate());
        let head = camera.to_screen(op.particle_m[0].truncate());
        let cop = camera.to_screen(op.cop_m);
        painter.circle_filled(
            camera.to_screen(op.cop_reference_m),
            2.5,
            PlanStyle::ROUTE.gamma_multiply(0.8),
        );
        painter.line_segment([cop, hip], Stroke::new(1.0, color.gamma_multiply(0.7)));
        painter.line_segment([hip, head], Stroke::new(1.5, color));
        painter.circle(
            hip,
            camera.length(r_hip).max(3.0),
            color.gamma_multiply(0.35),
            Stroke::new(2.0, color),
        );
        if let Some(severity) = severities.and_then(|s| s.get(i)) {
            painter.circle_stroke(
                hip,
                camera.length(r_hip).max(3.0) + 4.0,
                Stroke::new(3.0, PlanStyle::severity(*severity)),
            );
        }
        let r_head = doc
            .scenario
            .operators
            .get(i)
            .map_or(0.09, |o| o.effective_body().head_radius_m);
        painter.circle(
            head,
            camera.length(r_head).max(2.0),
            color.gamma_multiply(0.6),
            Stroke::new(1.0, color),
        );
        painter.arrow(
            hip,
            screen_dir(op.heading_rad) * (camera.length(r_hip) + camera.length(0.25).max(6.0)),
            Stroke::new(1.5, color),
        );
        if let Some(spec) = doc.scenario.operators.get(i) {
            let wrap = camera.length(1.6).clamp(60.0, 160.0);
            let radius = camera.length(r_hip).max(3.0);
            labels.around(
                LabelRank::Operator,
                &spec.name,
                hip,
                radius,
                font - 1.0,
                wrap,
                PlanStyle::TEXT,
            );
        }
    }
    for contact in &frame.contacts {
        let at = camera.to_screen(contact.point_m.truncate());
        let kind = matches!(contact.key, ContactKey::Floor(_));
        let color = if kind { PlanStyle::WARNING } else { PlanStyle::CONTACT };
        painter.circle_filled(at, 4.0, color);
        // A force of 1 kN draws 30 points long.
        let f = contact.force_n.truncate();
        if f.length() > 1.0 {
            let v = egui::vec2(f.x as f32, -(f.y as f32)) * 0.03;
            painter.arrow(at, v, Stroke::new(2.0, color));
        }
    }
    painter.text(
        camera.rect.right_bottom() + egui::vec2(-10.0, -10.0),
        Align2::RIGHT_BOTTOM,
        format!("t = {:.2} s", frame.time_secs),
        FontId::monospace(14.0),
        PlanStyle::TEXT,
    );
}
