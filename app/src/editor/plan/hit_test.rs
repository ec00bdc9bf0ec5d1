use glam::DVec2;

use super::PlanCamera;
use crate::editor::document::{Document, ItemId, LiveCheck, Selection};

/// What is under the pointer, most specific first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hit {
    /// A handle of the single selected item.
    Handle(Handle),
    /// An item.
    Item(ItemId),
}

/// The handles drawn on a single selected item.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Handle {
    /// Turns furniture or an operator's heading.
    Rotate(ItemId),
    /// Resizes furniture from its corner.
    Resize(usize),
    /// One end of a wall (0: `from_m`, 1: `to_m`).
    WallEnd(usize, usize),
    /// An operator's waypoint.
    Waypoint(usize, usize),
    /// An operator's goal.
    Goal(usize),
}

/// Grab radius of handles and thin things, screen points.
pub const GRAB_POINTS: f32 = 7.0;
/// How far a rotation handle sits beyond furniture or an operator, m.
pub const ROTATE_HANDLE_M: f64 = 0.45;

/// Where the handles of the single selected item are, in floor coordinates.
pub fn handles(doc: &Document, selection: &Selection, hip_radius_m: &[f64]) -> Vec<(Handle, DVec2)> {
    let Some(item) = selection.single() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    match item {
        ItemId::Furniture(i) => {
            if let Some(f) = doc.layout.furniture.get(i) {
                let u = DVec2::from_angle(f.yaw_deg.to_radians());
                let c = DVec2::from(f.centre_m);
                let (hw, hd) = (0.5 * f.size_m[0], 0.5 * f.size_m[1]);
                out.push((Handle::Resize(i), c + u * hw + u.perp() * hd));
                out.push((Handle::Rotate(item), c + u.perp() * (hd + ROTATE_HANDLE_M)));
            }
        }
        ItemId::Wall(i) => {
            if let Some(w) = doc.layout.walls.get(i) {
                out.push((Handle::WallEnd(i, 0), DVec2::from(w.from_m)));
                out.push((Handle::WallEnd(i, 1), DVec2::from(w.to_m)));
            }
        }
        ItemId::Operator(i) => {
            if let Some(o) = doc.scenario.operators.get(i) {
                let heading = doc.yaw_deg(item).unwrap_or(0.0).to_radians();
                let r = hip_radius_m.get(i).copied().unwrap_or(0.16);
                out.push((
                    Handle::Rotate(item),
                    DVec2::from(o.start_m) + DVec2::from_angle(heading) * (r + ROTATE_HANDLE_M),
                ));
                for (k, w) in o.waypoints_m.iter().enumerate() {
                    out.push((Handle::Waypoint(i, k), DVec2::from(*w)));
                }
                if let Some(g) = o.goal_m {
                    out.push((Handle::Goal(i), DVec2::from(g)));
                }
            }
        }
        ItemId::Door(_) => {}
    }
    out
}

/// The topmost thing under floor point `p`.
pub fn hit_test(
    p: DVec2,
    doc: &Document,
    check: &LiveCheck,
    selection: &Selection,
    camera: &PlanCamera,
) -> Option<Hit> {
    let grab_m = f64::from(GRAB_POINTS) / camera.points_per_m;
    for (handle, at) in handles(doc, selection, &check.hip_radius_m) {
        if at.distance(p) <= grab_m {
            return Some(Hit::Handle(handle));
        }
    }
    for (i, o) in doc.scenario.operators.iter().enumerate().rev() {
        let r = check.hip_radius_m.get(i).copied().unwrap_or(0.16);
        if DVec2::from(o.start_m).distance(p) <= r.max(grab_m) {
            return Some(Hit::Item(ItemId::Operator(i)));
        }
    }
    for (i, d) in doc.layout.doors.iter().enumerate().rev() {
        if DVec2::from(d.centre_m).distance(p) <= (0.5 * d.width_m).max(grab_m) {
            return Some(Hit::Item(ItemId::Door(i)));
        }
    }
    for (i, f) in doc.layout.furniture.iter().enumerate().rev() {
        let u = DVec2::from_angle(f.yaw_deg.to_radians());
        let d = p - DVec2::from(f.centre_m);
        if d.dot(u).abs() <= 0.5 * f.size_m[0] && d.dot(u.perp()).abs() <= 0.5 * f.size_m[1] {
            return Some(Hit::Item(ItemId::Furniture(i)));
        }
    }
    for (i, w) in doc.layout.walls.iter().enumerate().rev() {
        if distance_to_segment(p, DVec2::from(w.from_m), DVec2::from(w.to_m)) <= (0.5 * w.thickness_m).max(grab_m) {
            return Some(Hit::Item(ItemId::Wall(i)));
        }
    }
    None
}

/// The items whose anchor lies in the floor rectangle spanned by `a` and `b`.
pub fn items_in_box(doc: &Document, a: DVec2, b: DVec2) -> Vec<ItemId> {
    let (lo, hi) = (a.min(b), a.max(b));
    doc.all_items()
        .into_iter()
        .filter(|item| {
            doc.anchor_m(*item)
                .is_some_and(|p| p.x >= lo.x && p.y >= lo.y && p.x <= hi.x && p.y <= hi.y)
        })
        .collect()
}

/// Distance from `p` to the segment `a → b`, m.
pub fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    p.distance(closest_on_segment(p, a, b))
}

/// The point of segment `a → b` nearest to `p`.
pub fn closest_on_segment(p: DVec2, a: DVec2, b: DVec2) -> DVec2 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + ab * t
}
