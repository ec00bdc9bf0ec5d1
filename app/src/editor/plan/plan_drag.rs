use glam::DVec2;

use super::Handle;
use crate::editor::document::{Document, ItemId, Selection, Snap, items_label, normalise_deg, tidy};

/// A drag in progress in the plan view. The document is rebuilt from
/// `before` on every frame, so snapping never accumulates error and the
/// whole drag is one undoable edit.
#[derive(Clone, Debug)]
pub struct PlanDrag {
    /// What is dragged.
    pub kind: DragKind,
    /// The document when the drag began.
    pub before: Document,
    /// The selection when the drag began.
    pub selection_before: Selection,
    /// Floor point where it began, m.
    pub start_m: DVec2,
}

/// What a drag moves.
#[derive(Clone, Debug, PartialEq)]
pub enum DragKind {
    /// The selection, led by the item grabbed.
    Move {
        /// The item under the pointer, whose anchor snaps to the grid.
        lead: ItemId,
        /// Everything that moves.
        items: Vec<ItemId>,
    },
    /// A handle.
    Handle(Handle),
    /// A selection rectangle.
    Marquee,
}

impl PlanDrag {
    /// The document with the drag applied at floor point `now_m`.
    pub fn apply(&self, now_m: DVec2, snap: &Snap) -> Document {
        let mut doc = self.before.clone();
        match &self.kind {
            DragKind::Move { lead, items } => {
                let Some(anchor) = self.before.anchor_m(*lead) else {
                    return doc;
                };
                let target = snap.point(anchor + (now_m - self.start_m));
                let delta = target - anchor;
                for item in items {
                    doc.translate(*item, delta);
                }
            }
            DragKind::Handle(handle) => apply_handle(&mut doc, *handle, now_m, snap),
            DragKind::Marquee => {}
        }
        doc
    }

    /// The history label of the finished drag.
    pub fn label(&self) -> String {
        match &self.kind {
            DragKind::Move { items, .. } => items_label("Move", &self.before, items),
            DragKind::Handle(Handle::Rotate(item)) => format!("Rotate {}", self.before.item_name(*item)),
            DragKind::Handle(Handle::Resize(i)) => {
                format!("Resize {}", self.before.item_name(ItemId::Furniture(*i)))
            }
            DragKind::Handle(Handle::WallEnd(i, _)) => {
                format!("Move end of {}", self.before.item_name(ItemId::Wall(*i)))
            }
            DragKind::Handle(Handle::Waypoint(i, k)) => {
                format!(
                    "Move waypoint {} of {}",
                    k + 1,
                    self.before.item_name(ItemId::Operator(*i))
                )
            }
            DragKind::Handle(Handle::Goal(i)) => {
                format!("Move goal of {}", self.before.item_name(ItemId::Operator(*i)))
            }
            DragKind::Marquee => "Select".to_owned(),
        }
    }
}

fn apply_handle(doc: &mut Document, handle: Handle, now_m: DVec2, snap: &Snap) {
    match handle {
        Handle::Rotate(item) => {
            let Some(centre) = doc.anchor_m(item) else {
                return;
            };
            let Some(dir) = (now_m - centre).try_normalize() else {
                return;
            };
            let mut deg = dir.to_angle().to_degrees();
            if matches!(item, ItemId::Furniture(_)) {
                // The furniture's handle sits on its +y side (its front).
                deg -= 90.0;
            }
            doc.set_yaw_deg(item, snap.angle_deg(normalise_deg(deg)));
        }
        Handle::Resize(i) => {
            if let Some(f) = doc.furniture_mut(i) {
                // Opposite corner fixed: the centre moves by half the change.
                let u = DVec2::from_angle(f.yaw_deg.to_radians());
                let v = u.perp();
                let c = DVec2::from(f.centre_m);
                let fixed = c - u * (0.5 * f.size_m[0]) - v * (0.5 * f.size_m[1]);
                let d = now_m - fixed;
                let w = snap.size(d.dot(u));
                let depth = snap.size(d.dot(v));
                let centre = fixed + u * (0.5 * w) + v * (0.5 * depth);
                f.size_m[0] = w;
                f.size_m[1] = depth;
                f.centre_m = [tidy(centre.x), tidy(centre.y)];
            }
        }
        Handle::WallEnd(i, end) => {
            let p = snap.point(now_m).to_array();
            if let Some(w) = doc.wall_mut(i) {
                if end == 0 {
                    w.from_m = p;
                } else {
                    w.to_m = p;
                }
            }
        }
        Handle::Waypoint(i, k) => {
            let p = snap.point(now_m).to_array();
            if let Some(w) = doc.operator_mut(i).and_then(|o| o.waypoints_m.get_mut(k)) {
                *w = p;
            }
        }
        Handle::Goal(i) => {
            let p = snap.point(now_m).to_array();
            if let Some(o) = doc.operator_mut(i) {
                o.goal_m = Some(p);
            }
        }
    }
}
