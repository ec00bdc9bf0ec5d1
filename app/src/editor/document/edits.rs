//! Edits of the document that the plan view, the menus and the keyboard share.

use glam::DVec2;
use quakesway_sim::scenario::{Door, Furniture, OperatorSpec, Wall};

use super::snap::{normalise_deg, tidy};
use super::{Document, ItemId};

/// A copied item, pasted with a fresh name.
#[derive(Clone, Debug, PartialEq)]
pub enum ClipItem {
    /// A wall.
    Wall(Wall),
    /// A piece of furniture.
    Furniture(Furniture),
    /// A door.
    Door(Door),
    /// An operator (boxed: a body is a few hundred bytes).
    Operator(Box<OperatorSpec>),
}

impl Document {
    /// The point that stands for an item when it is moved or snapped: a
    /// furniture or door centre, a wall's midpoint, an operator's start.
    pub fn anchor_m(&self, item: ItemId) -> Option<DVec2> {
        match item {
            ItemId::Wall(i) => self
                .layout
                .walls
                .get(i)
                .map(|w| 0.5 * (DVec2::from(w.from_m) + DVec2::from(w.to_m))),
            ItemId::Furniture(i) => self.layout.furniture.get(i).map(|f| DVec2::from(f.centre_m)),
            ItemId::Door(i) => self.layout.doors.get(i).map(|d| DVec2::from(d.centre_m)),
            ItemId::Operator(i) => self.scenario.operators.get(i).map(|o| DVec2::from(o.start_m)),
        }
    }

    /// Moves an item by `delta_m`. An operator's start moves; its route stays,
    /// since several operators often share one.
    pub fn translate(&mut self, item: ItemId, delta_m: DVec2) {
        let shift = |p: &mut [f64; 2]| {
            *p = [tidy(p[0] + delta_m.x), tidy(p[1] + delta_m.y)];
        };
        match item {
            ItemId::Wall(i) => {
                if let Some(w) = self.wall_mut(i) {
                    shift(&mut w.from_m);
                    shift(&mut w.to_m);
                }
            }
            ItemId::Furniture(i) => {
                if let Some(f) = self.furniture_mut(i) {
                    shift(&mut f.centre_m);
                }
            }
            ItemId::Door(i) => {
                if let Some(d) = self.door_mut(i) {
                    shift(&mut d.centre_m);
                }
            }
            ItemId::Operator(i) => {
                if let Some(o) = self.operator_mut(i) {
                    shift(&mut o.start_m);
                }
            }
        }
    }

    /// The yaw of furniture, the heading of an operator or the direction of a
    /// wall, degrees; doors have none.
    pub fn yaw_deg(&self, item: ItemId) -> Option<f64> {
        match item {
            ItemId::Furniture(i) => self.layout.furniture.get(i).map(|f| f.yaw_deg),
            ItemId::Operator(i) => self.scenario.operators.get(i).map(|o| {
                o.heading_deg.unwrap_or_else(|| {
                    let start = DVec2::from(o.start_m);
                    o.route_m()
                        .into_iter()
                        .find_map(|q| (DVec2::from(q) - start).try_normalize())
                        .map_or(0.0, |d| d.to_angle().to_degrees())
                })
            }),
            ItemId::Wall(i) => self
                .layout
                .walls
                .get(i)
                .map(|w| (DVec2::from(w.to_m) - DVec2::from(w.from_m)).to_angle().to_degrees()),
            ItemId::Door(_) => None,
        }
    }

    /// Sets the yaw (furniture), heading (operator) or direction (a wall,
    /// turned about its midpoint).
    pub fn set_yaw_deg(&mut self, item: ItemId, deg: f64) {
        let deg = tidy(normalise_deg(deg));
        match item {
            ItemId::Furniture(i) => {
                if let Some(f) = self.furniture_mut(i) {
                    f.yaw_deg = deg;
                }
            }
            ItemId::Operator(i) => {
                if let Some(o) = self.operator_mut(i) {
                    o.heading_deg = Some(deg);
                }
            }
            ItemId::Wall(i) => {
                if let Some(w) = self.wall_mut(i) {
                    let a = DVec2::from(w.from_m);
                    let b = DVec2::from(w.to_m);
                    let mid = 0.5 * (a + b);
                    let half = 0.5 * a.distance(b) * DVec2::from_angle(deg.to_radians());
                    w.from_m = [tidy(mid.x - half.x), tidy(mid.y - half.y)];
                    w.to_m = [tidy(mid.x + half.x), tidy(mid.y + half.y)];
                }
            }
            ItemId::Door(_) => {}
        }
    }

    /// Removes items, highest index first so the others keep their indices
    /// until they are removed.
    pub fn delete(&mut self, items: &[ItemId]) {
        let mut items = items.to_vec();
        items.sort_unstable();
        items.dedup();
        for item in items.into_iter().rev() {
            match item {
                ItemId::Wall(i) if i < self.layout.walls.len() => {
                    self.layout.walls.remove(i);
                }
                ItemId::Furniture(i) if i < self.layout.furniture.len() => {
                    self.layout.furniture.remove(i);
                }
                ItemId::Door(i) if i < self.layout.doors.len() => {
                    self.layout.doors.remove(i);
                }
                ItemId::Operator(i) if i < self.scenario.operators.len() => {
                    self.scenario.operators.remove(i);
                }
                _ => {}
            }
        }
    }

    /// Copies of items for the clipboard.
    pub fn copy_items(&self, items: impl IntoIterator<Item = ItemId>) -> Vec<ClipItem> {
        items
            .into_iter()
            .filter_map(|item| match item {
                ItemId::Wall(i) => self.layout.walls.get(i).cloned().map(ClipItem::Wall),
                ItemId::Furniture(i) => self.layout.furniture.get(i).cloned().map(ClipItem::Furniture),
                ItemId::Door(i) => self.layout.doors.get(i).cloned().map(ClipItem::Door),
                ItemId::Operator(i) => self
                    .scenario
                    .operators
                    .get(i)
                    .map(|o| ClipItem::Operator(Box::new(o.clone()))),
            })
            .collect()
    }

    /// Inserts copies `offset_m` away from the originals, with fresh names,
    /// and returns them.
    pub fn paste(&mut self, clips: &[ClipItem], offset_m: DVec2) -> Vec<ItemId> {
        let mut pasted = Vec::new();
        for clip in clips {
            let item = match clip.clone() {
                ClipItem::Wall(mut w) => {
                    w.name = if w.name.is_empty() {
                        String::new()
                    } else {
                        self.unique_wall_name(&w.name)
                    };
                    self.layout.walls.push(w);
                    ItemId::Wall(self.layout.walls.len() - 1)
                }
                ClipItem::Furniture(mut f) => {
                    f.name = self.unique_furniture_name(if f.name.is_empty() { f.kind.name() } else { &f.name });
                    self.layout.furniture.push(f);
                    ItemId::Furniture(self.layout.furniture.len() - 1)
                }
                ClipItem::Door(mut d) => {
                    d.name = self.unique_door_name(if d.name.is_empty() { "door" } else { &d.name });
                    self.layout.doors.push(d);
                    ItemId::Door(self.layout.doors.len() - 1)
                }
                ClipItem::Operator(mut o) => {
                    o.name = self.unique_operator_name(&o.name);
                    self.scenario.operators.push(*o);
                    ItemId::Operator(self.scenario.operators.len() - 1)
                }
            };
            self.translate(item, offset_m);
            pasted.push(item);
        }
        pasted
    }
}

/// The label of an edit of several items: `Move console-1` or `Move 3 items`.
pub fn items_label(verb: &str, doc: &Document, items: &[ItemId]) -> String {
    match items {
        [one] => format!("{verb} {}", doc.item_name(*one)),
        many => format!("{verb} {} items", many.len()),
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec2;
    use quakesway_sim::scenario::{
        FurnitureKind, GroundMotionSource, GroundMotionSpec, Layout, LayoutSource, OperatorSpec, Scaling, Scenario,
    };

    use super::super::FurnitureTemplate;
    use super::{Document, ItemId};

    fn doc() -> Document {
        let scenario = Scenario::new(
            LayoutSource::Inline(Layout::open_floor([1.0, 1.0])),
            vec![OperatorSpec::standing("op-1", [1.0, 1.0])],
            GroundMotionSpec {
                source: GroundMotionSource::Still,
                scale: Scaling::None,
                axis_rotation_deg: 0.0,
                window_secs: None,
            },
        );
        let mut layout = Layout::open_floor([10.0, 10.0]);
        layout
            .furniture
            .push(FurnitureTemplate::of_kind(FurnitureKind::Console).place("console-1".into(), [2.0, 2.0]));
        Document::new(scenario, layout)
    }

    #[test]
    fn paste_offsets_and_renames() {
        let mut d = doc();
        let clips = d.copy_items([ItemId::Furniture(0), ItemId::Operator(0)]);
        let pasted = d.paste(&clips, DVec2::new(0.5, 0.5));
        assert_eq!(pasted, [ItemId::Furniture(1), ItemId::Operator(1)]);
        assert_eq!(d.layout.furniture[1].name, "console-2");
        assert_eq!(d.layout.furniture[1].centre_m, [2.5, 2.5]);
        assert_eq!(d.scenario.operators[1].name, "op-2");
        d.delete(&pasted);
        assert_eq!((d.layout.furniture.len(), d.scenario.operators.len()), (1, 1));
    }

    #[test]
    fn walls_turn_about_their_midpoint() {
        let mut d = doc();
        d.layout
            .walls
            .push(quakesway_sim::scenario::Wall::new("w", [0.0, 0.0], [2.0, 0.0]));
        d.set_yaw_deg(ItemId::Wall(0), 90.0);
        assert_eq!(d.layout.walls[0].from_m, [1.0, -1.0]);
        assert_eq!(d.layout.walls[0].to_m, [1.0, 1.0]);
    }
}
