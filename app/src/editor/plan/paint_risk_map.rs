use egui::{Align2, Color32, FontId, Painter, Rect, Stroke, pos2, vec2};
use glam::DVec2;

use super::PlanCamera;
use crate::cli::study::{measure_label, risk_colour};
use crate::editor::study::StudyView;

/// How opaque the cells are: the room stays readable through them.
const CELL_ALPHA: u8 = 190;

/// Text on the light cells and the legend's white box.
const INK: Color32 = Color32::from_gray(30);

/// The study's risk map under the room: each position-grid cell a square of
/// the grid's spacing, in the colour of its fraction at the chosen level
/// (the scale of `risk-map.png`), with the percentage when it fits; and a
/// legend in the bottom-right corner. Returns the legend's title, when it
/// drew a map.
pub fn paint_risk_map(painter: &Painter, camera: &PlanCamera, view: &StudyView) -> Option<String> {
    let (map, level) = (view.risk_map()?, view.level_value()?);
    for (cell, spacing_m, p) in view.cells() {
        let centre = DVec2::from(cell.point_m);
        let half = DVec2::splat(0.5 * spacing_m);
        let rect = Rect::from_two_pos(camera.to_screen(centre - half), camera.to_screen(centre + half));
        let fill = match p {
            Some(p) => {
                let [r, g, b] = risk_colour(p);
                Color32::from_rgba_unmultiplied(r, g, b, CELL_ALPHA)
            }
            None => Color32::from_rgba_unmultiplied(200, 200, 200, 120),
        };
        painter.rect_filled(rect, 0.0, fill);
        painter.rect_stroke(
            rect,
            0.0,
            Stroke::new(0.5, Color32::from_gray(150)),
            egui::StrokeKind::Inside,
        );
        if let Some(p) = p
            && rect.width() > 34.0
        {
            let text = if p > 0.999 {
                "100".to_owned()
            } else {
                format!("{:.0}", 100.0 * p)
            };
            let colour = if p > 0.6 { Color32::WHITE } else { INK };
            painter.text(
                rect.center(),
                Align2::CENTER_CENTER,
                text,
                FontId::proportional(11.0),
                colour,
            );
        }
    }
    let title = format!("{} at {} {level}", view.outcome.label(), measure_label(map.measure));
    legend(painter, camera, view, &title);
    Some(title)
}

/// The legend, in the plan's bottom-right corner: the study, what the
/// colours show, and their scale.
fn legend(painter: &Painter, camera: &PlanCamera, view: &StudyView, title: &str) {
    let font = FontId::proportional(11.0);
    let lines = [view.results.manifest.name.clone(), title.to_owned()];
    let text_w = lines
        .iter()
        .map(|l| painter.layout_no_wrap(l.clone(), font.clone(), INK).size().x)
        .fold(160.0, f32::max);
    let size = vec2(text_w + 16.0, 74.0);
    let origin = camera.rect.right_bottom() - size - vec2(12.0, 12.0);
    let frame = Rect::from_min_size(origin, size);
    painter.rect_filled(frame, 4.0, Color32::from_white_alpha(230));
    painter.rect_stroke(
        frame,
        4.0,
        Stroke::new(1.0, Color32::from_gray(160)),
        egui::StrokeKind::Inside,
    );
    for (i, line) in lines.iter().enumerate() {
        painter.text(
            origin + vec2(8.0, 6.0 + 15.0 * i as f32),
            Align2::LEFT_TOP,
            line,
            font.clone(),
            INK,
        );
    }
    let bar = Rect::from_min_size(origin + vec2(8.0, 40.0), vec2(size.x - 16.0, 12.0));
    let steps = 40;
    for k in 0..steps {
        let p = (f64::from(k) + 0.5) / f64::from(steps);
        let [r, g, b] = risk_colour(p);
        let w = bar.width() / steps as f32;
        let x = bar.left() + k as f32 * w;
        painter.rect_filled(
            Rect::from_min_size(pos2(x, bar.top()), vec2(w + 0.5, bar.height())),
            0.0,
            Color32::from_rgb(r, g, b),
        );
    }
    painter.rect_stroke(
        bar,
        0.0,
        Stroke::new(1.0, Color32::from_gray(120)),
        egui::StrokeKind::Outside,
    );
    for (p, align) in [
        (0.0, Align2::LEFT_TOP),
        (0.5, Align2::CENTER_TOP),
        (1.0, Align2::RIGHT_TOP),
    ] {
        painter.text(
            pos2(bar.left() + p * bar.width(), bar.bottom() + 2.0),
            align,
            format!("{:.0} %", 100.0 * p),
            FontId::proportional(10.0),
            INK,
        );
    }
}
