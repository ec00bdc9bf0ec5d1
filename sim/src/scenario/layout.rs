use serde::{Deserialize, Serialize};

/// A room: the floor, its walls, furniture and doors (floor frame of
/// MODEL.md §1: x east, y north, origin at a corner, metres).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Layout {
    /// Name shown in reports and the editor.
    #[serde(default)]
    pub name: String,
    /// Floor extent `(x, y)` from the origin corner, m.
    pub floor_size_m: [f64; 2],
    /// Wall segments.
    #[serde(default)]
    pub walls: Vec<Wall>,
    /// Furniture boxes.
    #[serde(default)]
    pub furniture: Vec<Furniture>,
    /// Doors: openings cut into the walls they sit on.
    #[serde(default)]
    pub doors: Vec<Door>,
}

/// A straight wall: a box along the segment `from_m → to_m`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// Name for reports, e.g. `north wall`. Empty names are numbered (`wall-3`).
    #[serde(default)]
    pub name: String,
    /// One end of the wall's centre line, m.
    pub from_m: [f64; 2],
    /// The other end, m.
    pub to_m: [f64; 2],
    /// Thickness, m.
    #[serde(default = "Wall::default_thickness_m")]
    pub thickness_m: f64,
    /// Height, m.
    #[serde(default = "Wall::default_height_m")]
    pub height_m: f64,
}

impl Wall {
    fn default_thickness_m() -> f64 {
        0.2
    }
    fn default_height_m() -> f64 {
        3.0
    }

    /// A wall of default thickness and height.
    pub fn new(name: impl Into<String>, from_m: [f64; 2], to_m: [f64; 2]) -> Self {
        Self {
            name: name.into(),
            from_m,
            to_m,
            thickness_m: Self::default_thickness_m(),
            height_m: Self::default_height_m(),
        }
    }
}

/// What a piece of furniture is; it decides nothing in the physics, but the
/// editor's palette and the reports use it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FurnitureKind {
    /// An operator console.
    Console,
    /// A desk.
    Desk,
    /// A cabinet or rack.
    Cabinet,
    /// The large wall-mounted display panel.
    WallPanel,
    /// A table.
    Table,
    /// Anything else.
    #[default]
    Other,
}

impl FurnitureKind {
    /// Every kind, in palette order.
    pub const ALL: [Self; 6] = [
        Self::Console,
        Self::Desk,
        Self::Cabinet,
        Self::WallPanel,
        Self::Table,
        Self::Other,
    ];

    /// Lower-case name, as used in files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Console => "console",
            Self::Desk => "desk",
            Self::Cabinet => "cabinet",
            Self::WallPanel => "wall_panel",
            Self::Table => "table",
            Self::Other => "other",
        }
    }
}

/// A box standing on the floor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Furniture {
    /// Name for reports, e.g. `desk-3`. Empty names are numbered (`furniture-3`).
    #[serde(default)]
    pub name: String,
    /// What it is.
    #[serde(default)]
    pub kind: FurnitureKind,
    /// Centre of the footprint, m.
    pub centre_m: [f64; 2],
    /// Width (along its own x), depth (along its own y) and height, m.
    pub size_m: [f64; 3],
    /// Rotation of its own x axis from the floor's +x, counter-clockwise, degrees.
    #[serde(default)]
    pub yaw_deg: f64,
}

/// A door: an opening of `width_m` centred at `centre_m` in whichever wall
/// it lies on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Door {
    /// Name for reports, e.g. `main door`.
    #[serde(default)]
    pub name: String,
    /// Centre of the opening, on a wall's centre line, m.
    pub centre_m: [f64; 2],
    /// Clear width of the opening, m.
    #[serde(default = "Door::default_width_m")]
    pub width_m: f64,
}

impl Door {
    fn default_width_m() -> f64 {
        1.0
    }
}

impl Layout {
    /// An empty floor of the given size.
    pub fn open_floor(floor_size_m: [f64; 2]) -> Self {
        Self {
            name: String::new(),
            floor_size_m,
            walls: Vec::new(),
            furniture: Vec::new(),
            doors: Vec::new(),
        }
    }

    /// Adds four walls around the rectangle from `min_m` to `max_m`, south,
    /// east, north and west, each running anticlockwise, named `names` in
    /// that order.
    pub fn enclose(&mut self, min_m: [f64; 2], max_m: [f64; 2], names: [&str; 4]) {
        let ([x0, y0], [x1, y1]) = (min_m, max_m);
        let sides = [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]];
        for (name, ends) in names.iter().zip(sides.windows(2)) {
            self.walls.push(Wall::new(*name, ends[0], ends[1]));
        }
    }

    /// The display name of wall `index`: its own, or a numbered one.
    pub fn wall_name(&self, index: usize) -> String {
        match self.walls.get(index) {
            Some(w) if !w.name.is_empty() => w.name.clone(),
            _ => format!("wall-{}", index + 1),
        }
    }

    /// The display name of furniture `index`: its own, or a numbered one.
    pub fn furniture_name(&self, index: usize) -> String {
        match self.furniture.get(index) {
            Some(f) if !f.name.is_empty() => f.name.clone(),
            _ => format!("furniture-{}", index + 1),
        }
    }
}
