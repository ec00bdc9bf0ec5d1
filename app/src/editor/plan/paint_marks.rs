use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Shape, Stroke, StrokeKind, vec2};
use glam::DVec2;

use super::paint_text::screen_dir;
use super::{Handle, PlacementPreview, PlanCamera, PlanStyle};
use crate::editor::document::LiveCheck;

/// A marker at every located issue: a red ring for errors, amber for
/// warnings. Returns the message of the one under `hover`, if any.
pub fn paint_issue_markers(
    painter: &Painter,
    camera: &PlanCamera,
    check: &LiveCheck,
    hover: Option<Pos2>,
) -> Option<String> {
    let mut hovered = None;
    for (issue, is_error) in check.all() {
        let Some(at) = issue.at_m else {
            continue;
        };
        let p = camera.to_screen(DVec2::from(at));
        let color = if is_error { PlanStyle::ERROR } else { PlanStyle::WARNING };
        painter.circle_stroke(p, 11.0, Stroke::new(2.5, color));
        let badge = p + vec2(10.0, -10.0);
        painter.circle_filled(badge, 7.0, color);
        painter.text(
            badge,
            Align2::CENTER_CENTER,
            "!",
            FontId::proportional(11.0),
            Color32::BLACK,
        );
        if hover.is_some_and(|h| h.distance(p) < 14.0) {
            hovered = Some(issue.to_string());
        }
    }
    hovered
}

/// Handles of the selected item: squares for resize and ends, a circle for rotation.
pub fn paint_handles(painter: &Painter, camera: &PlanCamera, handles: &[(Handle, DVec2)], anchor: Option<DVec2>) {
    for (handle, at) in handles {
        let p = camera.to_screen(*at);
        let stroke = Stroke::new(1.5, Color32::BLACK);
        match handle {
            Handle::Rotate(_) => {
                if let Some(a) = anchor {
                    painter.line_segment(
                        [camera.to_screen(a), p],
                        Stroke::new(1.0, PlanStyle::SELECTED.gamma_multiply(0.7)),
                    );
                }
                painter.circle(p, 5.5, PlanStyle::SELECTED, stroke);
            }
            Handle::Resize(_) | Handle::WallEnd(..) => {
                painter.rect(
                    Rect::from_center_size(p, vec2(9.0, 9.0)),
                    1.0,
                    PlanStyle::SELECTED,
                    stroke,
                    StrokeKind::Middle,
                );
            }
            Handle::Waypoint(..) | Handle::Goal(_) => {
                painter.circle(p, 5.0, PlanStyle::ROUTE, stroke);
            }
        }
    }
}

/// The selection rectangle of a box-select drag.
pub fn paint_marquee(painter: &Painter, a: Pos2, b: Pos2) {
    let rect = Rect::from_two_pos(a, b);
    painter.rect(
        rect,
        0.0,
        PlanStyle::SELECTED.gamma_multiply(0.08),
        Stroke::new(1.0, PlanStyle::SELECTED),
        StrokeKind::Middle,
    );
}

/// A short text box next to the pointer.
pub fn paint_hover_note(painter: &Painter, at: Pos2, text: &str) {
    let galley = painter.layout(text.to_owned(), FontId::proportional(12.0), PlanStyle::TEXT, 360.0);
    let rect = Rect::from_min_size(at + vec2(14.0, 14.0), galley.size() + vec2(10.0, 6.0));
    painter.rect_filled(rect, 4.0, Color32::from_black_alpha(230));
    painter.galley(rect.min + vec2(5.0, 3.0), galley, PlanStyle::TEXT);
}

/// The outline of what a click would place: translucent, so that the room
/// under it stays visible while the pointer looks for a spot.
pub fn paint_placement_preview(painter: &Painter, camera: &PlanCamera, preview: &PlacementPreview) {
    let fill = PlanStyle::SELECTED.gamma_multiply(0.18);
    let stroke = Stroke::new(1.5, PlanStyle::SELECTED.gamma_multiply(0.8));
    match preview {
        PlacementPreview::Furniture(f) => {
            let u = DVec2::from_angle(f.yaw_deg.to_radians());
            let c = DVec2::from(f.centre_m);
            let (hw, hd) = (0.5 * f.size_m[0] * u, 0.5 * f.size_m[1] * u.perp());
            let corners = [c - hw - hd, c + hw - hd, c + hw + hd, c - hw + hd];
            let points = corners.iter().map(|p| camera.to_screen(*p)).collect();
            painter.add(Shape::convex_polygon(points, fill, stroke));
            painter.circle_filled(camera.to_screen(c), 2.5, stroke.color);
        }
        PlacementPreview::Operator(o) => {
            let centre = camera.to_screen(DVec2::from(o.start_m));
            let radius = camera.length(o.effective_body().hip_radius_m).max(3.0);
            painter.circle(centre, radius, fill, stroke);
            let heading = o
                .heading_deg
                .unwrap_or(PlacementPreview::OPERATOR_HEADING_DEG)
                .to_radians();
            let arrow = screen_dir(heading) * (radius + camera.length(0.3).max(8.0));
            painter.arrow(centre, arrow, stroke);
        }
    }
}
