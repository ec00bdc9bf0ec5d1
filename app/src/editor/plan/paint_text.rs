use egui::epaint::TextShape;
use egui::{Color32, FontId, Painter, Pos2, Vec2, vec2};

/// Paints `text` centred on `centre`, turned by `angle` (screen radians,
/// clockwise) and kept upright, shrunk until it fits `max_width` points
/// (but not below a readable 8 points). Returns the width painted.
pub fn paint_label(
    painter: &Painter,
    centre: Pos2,
    angle: f32,
    text: &str,
    size: f32,
    max_width: f32,
    color: Color32,
) -> f32 {
    // Upright: text never reads upside down.
    let mut angle = angle.rem_euclid(std::f32::consts::TAU);
    if angle > std::f32::consts::FRAC_PI_2 && angle <= 3.0 * std::f32::consts::FRAC_PI_2 {
        angle -= std::f32::consts::PI;
    }
    let mut size = size;
    let mut galley = painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), color);
    while galley.size().x > max_width && size > 8.0 {
        size = (size - 1.0).max(8.0);
        galley = painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), color);
    }
    let half = galley.size() * 0.5;
    let (s, c) = angle.sin_cos();
    let rotated = vec2(half.x * c - half.y * s, half.x * s + half.y * c);
    let width = galley.size().x;
    let pos = centre - rotated;
    // A dark halo keeps labels readable over grid lines and fills.
    let shadow = painter.layout_no_wrap(
        text.to_owned(),
        FontId::proportional(size),
        Color32::from_black_alpha(200),
    );
    for offset in [vec2(1.0, 1.0), vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0)] {
        painter
            .add(TextShape::new(pos + offset * 0.8, shadow.clone(), Color32::from_black_alpha(200)).with_angle(angle));
    }
    painter.add(TextShape::new(pos, galley, color).with_angle(angle));
    width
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

/// Paints `text` centred below `top_centre`, wrapped to `wrap_width` points,
/// with the same halo as [`paint_label`]: for names that would run into
/// their neighbours on one line.
pub fn paint_wrapped_label(
    painter: &Painter,
    top_centre: Pos2,
    text: &str,
    size: f32,
    wrap_width: f32,
    color: Color32,
) {
    let job = |color: Color32| {
        let mut job = egui::text::LayoutJob::simple(text.to_owned(), FontId::proportional(size), color, wrap_width);
        job.halign = egui::Align::Center;
        job
    };
    let galley = painter.layout_job(job(color));
    let shadow = painter.layout_job(job(Color32::from_black_alpha(200)));
    // With centred alignment the galley's rows are centred on x = 0.
    let pos = top_centre;
    for offset in [vec2(1.0, 1.0), vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0)] {
        painter.galley(pos + offset * 0.8, shadow.clone(), Color32::from_black_alpha(200));
    }
    painter.galley(pos, galley, color);
}
