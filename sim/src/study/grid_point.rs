use serde::{Deserialize, Serialize};

/// One point of a position grid: where a case places an operator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridPoint {
    /// Which grid of the study, `variations.positions[grid]`.
    pub grid: usize,
    /// The operator placed.
    pub operator: String,
    /// The cell, `[ix, iy]` from the region's minimum corner: the risk map's cell.
    pub cell: [u32; 2],
    /// The start, m.
    pub point_m: [f64; 2],
}
