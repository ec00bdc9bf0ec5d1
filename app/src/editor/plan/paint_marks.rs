use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Stroke, StrokeKind, vec2};
use glam::DVec2;

use super::{Handle, PlanCamera, PlanStyle};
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
