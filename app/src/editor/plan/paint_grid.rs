use egui::{Align2, FontId, Painter, Rect, Stroke, pos2, vec2};
use glam::DVec2;

use super::{PlanCamera, PlanStyle};

/// The floor, the grid, rulers along the top and left edges, and a scale bar.
pub fn paint_floor_and_grid(painter: &Painter, camera: &PlanCamera, floor_size_m: [f64; 2]) {
    let rect = camera.rect;
    painter.rect_filled(rect, 0.0, PlanStyle::BACKGROUND);
    let floor = Rect::from_two_pos(
        camera.to_screen(DVec2::ZERO),
        camera.to_screen(DVec2::from(floor_size_m)),
    );
    painter.rect_filled(floor, 0.0, PlanStyle::FLOOR);
    let step = grid_step_m(camera.points_per_m);
    let major = step * 5.0;
    let lo = camera.to_floor(rect.left_bottom());
    let hi = camera.to_floor(rect.right_top());
    let lines = |from: f64, to: f64| {
        let first = (from / step).floor() as i64;
        let last = (to / step).ceil() as i64;
        (first..=last).map(move |k| k as f64 * step)
    };
    for x in lines(lo.x, hi.x) {
        let is_major = ((x / major).round() * major - x).abs() < 1e-9;
        let color = if is_major {
            PlanStyle::GRID_MAJOR
        } else {
            PlanStyle::GRID_MINOR
        };
        let sx = camera.to_screen(DVec2::new(x, 0.0)).x;
        painter.vline(sx, rect.y_range(), Stroke::new(1.0, color));
    }
    for y in lines(lo.y, hi.y) {
        let is_major = ((y / major).round() * major - y).abs() < 1e-9;
        let color = if is_major {
            PlanStyle::GRID_MAJOR
        } else {
            PlanStyle::GRID_MINOR
        };
        let sy = camera.to_screen(DVec2::new(0.0, y)).y;
        painter.hline(rect.x_range(), sy, Stroke::new(1.0, color));
    }
}

/// Rulers with metre labels along the top and left edges, and a scale bar
/// in the bottom-left corner.
pub fn paint_rulers(painter: &Painter, camera: &PlanCamera) {
    let rect = camera.rect;
    let band = 18.0;
    let fill = PlanStyle::BACKGROUND.gamma_multiply(0.92);
    painter.rect_filled(Rect::from_min_size(rect.min, vec2(rect.width(), band)), 0.0, fill);
    painter.rect_filled(Rect::from_min_size(rect.min, vec2(band, rect.height())), 0.0, fill);
    let step = label_step_m(camera.points_per_m);
    let font = FontId::proportional(10.0);
    let lo = camera.to_floor(rect.left_bottom());
    let hi = camera.to_floor(rect.right_top());
    let stroke = Stroke::new(1.0, PlanStyle::TEXT_WEAK);
    for k in (lo.x / step).floor() as i64..=(hi.x / step).ceil() as i64 {
        let x = k as f64 * step;
        let sx = camera.to_screen(DVec2::new(x, 0.0)).x;
        if sx < rect.left() + band {
            continue;
        }
        painter.vline(sx, rect.top() + band - 5.0..=rect.top() + band, stroke);
        painter.text(
            pos2(sx + 2.0, rect.top() + 1.0),
            Align2::LEFT_TOP,
            format_m(x),
            font.clone(),
            PlanStyle::TEXT_WEAK,
        );
    }
    for k in (lo.y / step).floor() as i64..=(hi.y / step).ceil() as i64 {
        let y = k as f64 * step;
        let sy = camera.to_screen(DVec2::new(0.0, y)).y;
        if sy < rect.top() + band {
            continue;
        }
        painter.hline(rect.left() + band - 5.0..=rect.left() + band, sy, stroke);
        painter.text(
            pos2(rect.left() + 1.0, sy - 1.0),
            Align2::LEFT_BOTTOM,
            format_m(y),
            font.clone(),
            PlanStyle::TEXT_WEAK,
        );
    }
    // Scale bar: the largest round length up to 150 points.
    let bar_m = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0]
        .into_iter()
        .rev()
        .find(|m| camera.length(*m) <= 150.0)
        .unwrap_or(0.1);
    let len = camera.length(bar_m);
    let origin = pos2(rect.left() + band + 12.0, rect.bottom() - 14.0);
    let bar = Stroke::new(2.0, PlanStyle::TEXT);
    painter.hline(origin.x..=origin.x + len, origin.y, bar);
    painter.vline(origin.x, origin.y - 5.0..=origin.y + 1.0, bar);
    painter.vline(origin.x + len, origin.y - 5.0..=origin.y + 1.0, bar);
    painter.text(
        pos2(origin.x + 0.5 * len, origin.y - 4.0),
        Align2::CENTER_BOTTOM,
        format!("{} m", format_m(bar_m)),
        FontId::proportional(11.0),
        PlanStyle::TEXT,
    );
}

/// Grid spacing: the smallest of 0.1, 0.5, 1, 5, 10 … m at least 12 points apart.
pub fn grid_step_m(points_per_m: f64) -> f64 {
    [0.1, 0.5, 1.0, 5.0, 10.0, 50.0, 100.0]
        .into_iter()
        .find(|s| s * points_per_m >= 12.0)
        .unwrap_or(100.0)
}

fn label_step_m(points_per_m: f64) -> f64 {
    [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0]
        .into_iter()
        .find(|s| s * points_per_m >= 45.0)
        .unwrap_or(500.0)
}

fn format_m(v: f64) -> String {
    let s = format!("{v:.1}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}
