use std::sync::Arc;

use egui::epaint::TextShape;
use egui::text::LayoutJob;
use egui::{Color32, FontId, Galley, Painter, Pos2, Rect, Vec2, vec2};

/// The smallest font size labels shrink to, points: below it they are not read.
pub const MIN_LABEL_POINTS: f32 = 8.0;

/// `text` on one line at `size`, shrunk until it fits `max_width` points
/// but not below [`MIN_LABEL_POINTS`]; `None` if it does not fit even then.
pub fn fitted_galley(painter: &Painter, text: &str, size: f32, max_width: f32) -> Option<(Arc<Galley>, f32)> {
    let mut size = size.max(MIN_LABEL_POINTS);
    loop {
        let galley = painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), Color32::WHITE);
        if galley.size().x <= max_width {
            return Some((galley, size));
        }
        if size <= MIN_LABEL_POINTS {
            return None;
        }
        size = (size - 1.0).max(MIN_LABEL_POINTS);
    }
}

/// `text` shrunk to fit as [`fitted_galley`], or at the smallest readable
/// size if it does not fit: for the selected item's name, always shown.
pub fn galley_at_least_readable(painter: &Painter, text: &str, size: f32, max_width: f32) -> (Arc<Galley>, f32) {
    fitted_galley(painter, text, size, max_width).unwrap_or_else(|| {
        let galley = painter.layout_no_wrap(text.to_owned(), FontId::proportional(MIN_LABEL_POINTS), Color32::WHITE);
        (galley, MIN_LABEL_POINTS)
    })
}

/// `text` wrapped to `wrap_width` points with centred rows, which then sit
/// on either side of x = 0 of the galley.
pub fn wrapped_galley(painter: &Painter, text: &str, size: f32, wrap_width: f32) -> Arc<Galley> {
    painter.layout_job(centred_job(text, size, wrap_width, Color32::WHITE))
}

fn centred_job(text: &str, size: f32, wrap_width: f32, color: Color32) -> LayoutJob {
    let mut job = LayoutJob::simple(text.to_owned(), FontId::proportional(size), color, wrap_width);
    job.halign = egui::Align::Center;
    job
}

/// An angle turned by half a turn if needed so that text never reads upside down.
pub fn upright(angle: f32) -> f32 {
    let angle = angle.rem_euclid(std::f32::consts::TAU);
    if angle > std::f32::consts::FRAC_PI_2 && angle <= 3.0 * std::f32::consts::FRAC_PI_2 {
        angle - std::f32::consts::PI
    } else {
        angle
    }
}

/// The screen rectangle covered by text of `size` centred on `centre` and
/// turned by `angle`.
pub fn rotated_bounds(centre: Pos2, size: Vec2, angle: f32) -> Rect {
    let (s, c) = angle.sin_cos();
    let half = vec2(
        0.5 * (size.x * c.abs() + size.y * s.abs()),
        0.5 * (size.x * s.abs() + size.y * c.abs()),
    );
    Rect::from_center_size(centre, 2.0 * half)
}

/// Paints one line of `text` at font `size` centred on `centre`, turned by
/// `angle` (screen radians, clockwise, already [`upright`]), with a dark
/// halo that keeps it readable over grid lines and fills.
pub fn paint_turned(painter: &Painter, centre: Pos2, angle: f32, text: &str, size: f32, color: Color32) {
    let galley = painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), color);
    let half = galley.size() * 0.5;
    let (s, c) = angle.sin_cos();
    let rotated = vec2(half.x * c - half.y * s, half.x * s + half.y * c);
    let pos = centre - rotated;
    let halo = Color32::from_black_alpha(200);
    let shadow = painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), halo);
    for offset in halo_offsets() {
        painter.add(TextShape::new(pos + offset, shadow.clone(), halo).with_angle(angle));
    }
    painter.add(TextShape::new(pos, galley, color).with_angle(angle));
}

/// Paints `text` wrapped to `wrap_width` with centred rows, its top centre
/// at `top_centre`, with the same halo as [`paint_turned`].
pub fn paint_wrapped(painter: &Painter, top_centre: Pos2, text: &str, size: f32, wrap_width: f32, color: Color32) {
    let halo = Color32::from_black_alpha(200);
    let galley = painter.layout_job(centred_job(text, size, wrap_width, color));
    let shadow = painter.layout_job(centred_job(text, size, wrap_width, halo));
    for offset in halo_offsets() {
        painter.galley(top_centre + offset, shadow.clone(), halo);
    }
    painter.galley(top_centre, galley, color);
}

fn halo_offsets() -> [Vec2; 4] {
    [vec2(1.0, 1.0), vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0)].map(|v| v * 0.8)
}

/// The screen angle of a floor direction `yaw_rad` (counter-clockwise from
/// +x): the y axis flips, so it turns the other way on screen.
pub fn screen_angle(yaw_rad: f64) -> f32 {
    -(yaw_rad as f32)
}

/// A unit screen vector for a floor direction.
pub fn screen_dir(yaw_rad: f64) -> Vec2 {
    vec2(yaw_rad.cos() as f32, -(yaw_rad.sin() as f32))
}
