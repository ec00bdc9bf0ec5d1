use glam::DVec2;
use quakesway_sim::scenario::{Furniture, FurnitureKind, OperatorSpec};

use super::Tool;
use crate::editor::document::{FurnitureTemplate, Snap};

/// What a click of a placing tool would put down where the pointer is:
/// drawn as a translucent outline before the click. The click builds the
/// new item with the same functions, so the outline is exactly where the
/// item lands.
#[derive(Clone, Debug, PartialEq)]
pub enum PlacementPreview {
    /// A piece from the furniture palette.
    Furniture(Furniture),
    /// An operator's start (boxed: a spec with its body is much larger
    /// than a piece of furniture).
    Operator(Box<OperatorSpec>),
}

impl PlacementPreview {
    /// New operators face +y (north, up the plan), towards where consoles
    /// usually stand in the shipped rooms, until turned.
    pub const OPERATOR_HEADING_DEG: f64 = 90.0;

    /// The preview of `tool` with the pointer at floor point `pointer_m`;
    /// `None` for tools that do not place a body (select, walls, doors, routes).
    pub fn of(tool: Tool, pointer_m: DVec2, snap: &Snap) -> Option<Self> {
        match tool {
            Tool::Furniture(kind) => Some(Self::Furniture(Self::furniture(kind, String::new(), pointer_m, snap))),
            Tool::Operator => Some(Self::Operator(Box::new(Self::operator(String::new(), pointer_m, snap)))),
            Tool::Select | Tool::Wall | Tool::Door | Tool::Waypoint | Tool::Goal => None,
        }
    }

    /// The piece of `kind` a click at `pointer_m` places: the palette's
    /// size, centred on the snapped point.
    pub fn furniture(kind: FurnitureKind, name: String, pointer_m: DVec2, snap: &Snap) -> Furniture {
        FurnitureTemplate::of_kind(kind).place(name, snap.point(pointer_m).to_array())
    }

    /// The operator a click at `pointer_m` places: standing on the snapped point.
    pub fn operator(name: String, pointer_m: DVec2, snap: &Snap) -> OperatorSpec {
        let mut op = OperatorSpec::standing(name, snap.point(pointer_m).to_array());
        op.heading_deg = Some(Self::OPERATOR_HEADING_DEG);
        op
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec2;
    use quakesway_sim::scenario::FurnitureKind;

    use super::PlacementPreview;
    use crate::editor::document::Snap;
    use crate::editor::plan::Tool;

    #[test]
    fn previews_sit_on_the_snapped_point_and_only_for_placing_tools() {
        let snap = Snap::default();
        let p = DVec2::new(3.04, 1.96);
        let Some(PlacementPreview::Furniture(f)) =
            PlacementPreview::of(Tool::Furniture(FurnitureKind::Cabinet), p, &snap)
        else {
            panic!("the cabinet tool previews a cabinet");
        };
        assert_eq!(
            (f.kind, f.centre_m, f.size_m),
            (FurnitureKind::Cabinet, [3.0, 2.0], [1.2, 0.6, 2.0])
        );
        let Some(PlacementPreview::Operator(o)) = PlacementPreview::of(Tool::Operator, p, &snap) else {
            panic!("the operator tool previews an operator");
        };
        assert_eq!((o.start_m, o.heading_deg), ([3.0, 2.0], Some(90.0)));
        for tool in [Tool::Select, Tool::Wall, Tool::Door, Tool::Waypoint, Tool::Goal] {
            assert_eq!(PlacementPreview::of(tool, p, &snap), None, "{tool:?}");
        }
    }
}
