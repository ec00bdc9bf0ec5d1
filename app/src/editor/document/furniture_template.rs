use quakesway_sim::scenario::{Furniture, FurnitureKind};

/// A sized piece of furniture in the palette.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FurnitureTemplate {
    /// What it is.
    pub kind: FurnitureKind,
    /// The palette's label.
    pub label: &'static str,
    /// Width, depth and height, m.
    pub size_m: [f64; 3],
}

impl FurnitureTemplate {
    /// The palette, with sizes typical of a control room: a console as in
    /// `layouts/main-control-room.ron`, an office desk, a 19-inch rack
    /// cabinet, a large display panel and a meeting table.
    pub const PALETTE: [Self; 5] = [
        Self {
            kind: FurnitureKind::Console,
            label: "Console",
            size_m: [1.8, 0.9, 0.95],
        },
        Self {
            kind: FurnitureKind::Desk,
            label: "Desk",
            size_m: [1.6, 0.8, 0.75],
        },
        Self {
            kind: FurnitureKind::Cabinet,
            label: "Cabinet",
            size_m: [1.2, 0.6, 2.0],
        },
        Self {
            kind: FurnitureKind::WallPanel,
            label: "Wall panel",
            size_m: [4.0, 0.6, 2.6],
        },
        Self {
            kind: FurnitureKind::Table,
            label: "Table",
            size_m: [1.8, 1.0, 0.72],
        },
    ];

    /// The template of a kind (anything else gets the table's size).
    pub fn of_kind(kind: FurnitureKind) -> Self {
        Self::PALETTE
            .into_iter()
            .find(|t| t.kind == kind)
            .unwrap_or(Self::PALETTE[4])
    }

    /// A new piece at `centre_m`, facing +y (yaw 0).
    pub fn place(&self, name: String, centre_m: [f64; 2]) -> Furniture {
        Furniture {
            name,
            kind: self.kind,
            centre_m,
            size_m: self.size_m,
            yaw_deg: 0.0,
        }
    }
}
