use egui::epaint::PathStroke;
use egui::{Color32, Painter, Shape, Stroke};
use glam::DVec2;
use quakesway_sim::obstacle::{ObstacleBox, ObstacleKind};

use super::paint_text::screen_angle;
use super::plan_labels::{LabelRank, PlanLabels};
use super::{PlanCamera, PlanStyle};
use crate::editor::document::{Document, ItemId, LiveCheck, Selection};

/// Walls (as the simulation cuts them at doors), furniture and doors, to
/// scale; their names go to `labels`.
pub fn paint_layout(
    painter: &Painter,
    camera: &PlanCamera,
    doc: &Document,
    check: &LiveCheck,
    selection: &Selection,
    labels: &mut PlanLabels,
) {
    let font = (0.28 * camera.points_per_m).clamp(9.0, 14.0) as f32;
    for b in &check.boxes {
        let item = match b.kind {
            ObstacleKind::Wall => ItemId::Wall(b.source_index),
            ObstacleKind::Furniture(_) => ItemId::Furniture(b.source_index),
        };
        let fill = match b.kind {
            ObstacleKind::Wall => PlanStyle::WALL,
            ObstacleKind::Furniture(kind) => PlanStyle::furniture_fill(kind),
        };
        let outline = outline_colour(item, check, selection, fill.gamma_multiply(1.6));
        let width = if selection.contains(item) || check.severity(item) > 0 {
            2.0
        } else {
            1.0
        };
        let points: Vec<_> = b.footprint_m().iter().map(|p| camera.to_screen(*p)).collect();
        painter.add(Shape::convex_polygon(points, fill, Stroke::new(width, outline)));
        if let ObstacleKind::Furniture(_) = b.kind {
            box_label(labels, camera, b, font, selection.contains(item));
        }
    }
    for (i, w) in doc.layout.walls.iter().enumerate() {
        let a = DVec2::from(w.from_m);
        let b = DVec2::from(w.to_m);
        let Some(u) = (b - a).try_normalize() else {
            continue;
        };
        // Walls are named on their outer side (away from the floor's
        // centre), where furniture standing against them does not cover the name.
        let mid = 0.5 * (a + b);
        let centre = 0.5 * DVec2::from(doc.layout.floor_size_m);
        let mut n = u.perp();
        if n.dot(centre - mid) > 0.0 {
            n = -n;
        }
        let at = mid + n * (0.5 * w.thickness_m + 11.0 / camera.points_per_m);
        let (rank, color) = if selection.contains(ItemId::Wall(i)) {
            (LabelRank::Selected, PlanStyle::SELECTED)
        } else {
            (LabelRank::Wall, PlanStyle::TEXT_WEAK)
        };
        labels.along(
            rank,
            &doc.layout.wall_name(i),
            camera.to_screen(at),
            screen_angle(u.to_angle()),
            font - 1.0,
            camera.length(a.distance(b)),
            color,
        );
    }
    for (i, d) in doc.layout.doors.iter().enumerate() {
        let rank = if selection.contains(ItemId::Door(i)) {
            LabelRank::Selected
        } else {
            LabelRank::Door
        };
        let color = outline_colour(ItemId::Door(i), check, selection, PlanStyle::DOOR);
        paint_door(painter, camera, doc, i, d, color, |text, at, angle| {
            labels.along(rank, text, at, angle, font - 1.0, 200.0, color);
        });
    }
}

/// Furniture narrower than this on screen, points, is not named: its name
/// would be smaller than can be read, or spill over its neighbours.
const MIN_BOX_POINTS: f32 = 10.0;

fn outline_colour(item: ItemId, check: &LiveCheck, selection: &Selection, normal: Color32) -> Color32 {
    if selection.contains(item) {
        PlanStyle::SELECTED
    } else {
        match check.severity(item) {
            2 => PlanStyle::ERROR,
            1 => PlanStyle::WARNING,
            _ => normal,
        }
    }
}

/// The name along a box's long side, as large as fits within it. A box
/// too small on screen for its name (zoomed out) goes unnamed unless it is
/// selected: a name spilling over its neighbours is what piled labels up.
fn box_label(labels: &mut PlanLabels, camera: &PlanCamera, b: &ObstacleBox, font: f32, selected: bool) {
    let (w, d) = (b.half_extents_m.x, b.half_extents_m.y);
    let (yaw, long) = if w >= d {
        (b.yaw_rad, 2.0 * w)
    } else {
        (b.yaw_rad + std::f64::consts::FRAC_PI_2, 2.0 * d)
    };
    let short = camera.length(2.0 * w.min(d));
    if !selected && short < MIN_BOX_POINTS {
        return;
    }
    let rank = if selected {
        LabelRank::Selected
    } else {
        LabelRank::Furniture
    };
    labels.along(
        rank,
        &b.name,
        camera.to_screen(b.centre_m.truncate()),
        screen_angle(yaw),
        font,
        camera.length(long),
        PlanStyle::TEXT,
    );
}

/// A door: the opening's jambs, a swing arc and the leaf; its name, where
/// and at what screen angle, goes to `label`.
fn paint_door(
    painter: &Painter,
    camera: &PlanCamera,
    doc: &Document,
    index: usize,
    door: &quakesway_sim::scenario::Door,
    color: Color32,
    label: impl FnOnce(&str, egui::Pos2, f32),
) {
    let c = DVec2::from(door.centre_m);
    // The wall it cuts, for its direction; a door on no wall is drawn flat.
    let wall = doc.layout.walls.iter().min_by(|a, b| {
        let da = super::hit_test::distance_to_segment(c, DVec2::from(a.from_m), DVec2::from(a.to_m));
        let db = super::hit_test::distance_to_segment(c, DVec2::from(b.from_m), DVec2::from(b.to_m));
        da.total_cmp(&db)
    });
    let (u, t) = wall
        .and_then(|w| {
            (DVec2::from(w.to_m) - DVec2::from(w.from_m))
                .try_normalize()
                .map(|u| (u, w.thickness_m))
        })
        .unwrap_or((DVec2::X, 0.2));
    let centre = 0.5 * DVec2::from(doc.layout.floor_size_m);
    let mut n = u.perp();
    if n.dot(centre - c) < 0.0 {
        n = -n;
    }
    let half = 0.5 * door.width_m;
    let hinge = c - u * half;
    let stroke = Stroke::new(2.0, color);
    for end in [c - u * half, c + u * half] {
        painter.line_segment(
            [
                camera.to_screen(end - n * (0.5 * t)),
                camera.to_screen(end + n * (0.5 * t)),
            ],
            stroke,
        );
    }
    // The leaf opens into the room: a quarter circle from the far jamb.
    let arc: Vec<_> = (0..=16)
        .map(|k| {
            let a = f64::from(k) / 16.0 * std::f64::consts::FRAC_PI_2;
            camera.to_screen(hinge + (u * a.cos() + n * a.sin()) * door.width_m)
        })
        .collect();
    painter.add(Shape::line(arc, PathStroke::new(1.0, color.gamma_multiply(0.8))));
    painter.line_segment(
        [camera.to_screen(hinge), camera.to_screen(hinge + n * door.width_m)],
        stroke,
    );
    // Named outside the room, along its wall like the wall's own name.
    let name = doc.item_name(ItemId::Door(index));
    let at = c - n * (0.5 * t + 9.0 / camera.points_per_m);
    label(&name, camera.to_screen(at), screen_angle(u.to_angle()));
}
