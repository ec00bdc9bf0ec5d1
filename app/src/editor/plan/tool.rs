use quakesway_sim::scenario::FurnitureKind;

/// What a click in the plan view does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tool {
    /// Select, move, rotate and resize.
    #[default]
    Select,
    /// Draw walls as a polyline: click point after point, Enter or a
    /// double click ends it.
    Wall,
    /// Cut a door into the wall under the click.
    Door,
    /// Place a piece of furniture from the palette.
    Furniture(FurnitureKind),
    /// Place an operator's start.
    Operator,
    /// Append waypoints to the selected operator's route.
    Waypoint,
    /// Set the selected operator's goal.
    Goal,
}

impl Tool {
    /// What the status bar says about the tool.
    pub fn hint(self) -> &'static str {
        match self {
            Self::Select => {
                "click to select (Shift/Ctrl adds), drag to move or box-select, handles rotate and resize; right-drag pans, wheel zooms"
            }
            Self::Wall => "click the wall's corners; Enter, a double click or Esc ends the polyline",
            Self::Door => "click on a wall to cut a door into it",
            Self::Furniture(_) => "click to place it",
            Self::Operator => "click to place an operator's start",
            Self::Waypoint => "click to add waypoints to the selected operator's route; Esc ends",
            Self::Goal => "click to set the selected operator's goal",
        }
    }
}
