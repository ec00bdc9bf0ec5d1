use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::GridPoint;
use crate::obstacle::{ObstacleBox, ObstacleSet};
use crate::scenario::Issues;

/// Start positions for one operator: the points of a square grid over a
/// floor region. Each case places that operator at one point; the others
/// keep their scenario starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PositionGrid {
    /// The operator placed, by name.
    pub operator: String,
    /// The region, `[(x_min, y_min), (x_max, y_max)]`, m.
    pub region_m: [[f64; 2]; 2],
    /// Grid spacing, m; the first point is the region's minimum corner.
    pub spacing_m: f64,
    /// Points closer than this to a wall or a piece of furniture (their
    /// footprints) are left out, m.
    #[serde(default = "PositionGrid::default_clearance_m")]
    pub furniture_clearance_m: f64,
}

impl PositionGrid {
    /// A little over the default hip radius (0.16 m, MODEL.md §2.4), so that
    /// an upright body at a kept point touches nothing.
    pub const DEFAULT_CLEARANCE_M: f64 = 0.25;
    /// More points than this in one grid is surely a unit mistake.
    pub const MAX_POINTS: usize = 1_000_000;

    fn default_clearance_m() -> f64 {
        Self::DEFAULT_CLEARANCE_M
    }

    /// Checks the numbers; `floor_m` is the layout's floor size.
    pub fn check(&self, field: &str, floor_m: [f64; 2], issues: &mut Issues) {
        let before = issues.errors.len();
        let [lo, hi] = self.region_m;
        for (k, corner) in [lo, hi].iter().enumerate() {
            for (axis, v) in corner.iter().enumerate() {
                let f = format!("{field}.region_m[{k}][{axis}]");
                issues.within(&f, *v, 0.0, floor_m[axis], "m, within the floor");
            }
        }
        if issues.errors.len() == before && (hi[0] < lo[0] || hi[1] < lo[1]) {
            issues.error(
                format!("{field}.region_m"),
                format!(
                    "the second corner ({}, {}) must be north-east of the first ({}, {})",
                    hi[0], hi[1], lo[0], lo[1]
                ),
            );
        }
        issues.positive(&format!("{field}.spacing_m"), self.spacing_m);
        issues.non_negative(&format!("{field}.furniture_clearance_m"), self.furniture_clearance_m);
        if issues.errors.len() == before {
            let n = self.counts();
            if n[0].saturating_mul(n[1]) > Self::MAX_POINTS {
                issues.error(
                    format!("{field}.spacing_m"),
                    format!("{} m makes {} × {} points; is it in m?", self.spacing_m, n[0], n[1]),
                );
            }
        }
    }

    /// Points per axis.
    fn counts(&self) -> [usize; 2] {
        let [lo, hi] = self.region_m;
        [0, 1].map(|a| ((hi[a] - lo[a]) / self.spacing_m + 1e-9).floor() as usize + 1)
    }

    /// The kept points of grid number `grid`, x fastest, and how many were
    /// left out for being too near an obstacle. Call after [`Self::check`].
    pub fn points(&self, grid: usize, obstacles: &ObstacleSet) -> (Vec<GridPoint>, usize) {
        let [nx, ny] = self.counts();
        let [lo, _] = self.region_m;
        let mut kept = Vec::new();
        let mut dropped = 0;
        for iy in 0..ny {
            for ix in 0..nx {
                // Multiplying, not accumulating, keeps the points exact on every machine.
                let p = [lo[0] + ix as f64 * self.spacing_m, lo[1] + iy as f64 * self.spacing_m];
                let near = obstacles
                    .boxes()
                    .iter()
                    .any(|b| footprint_distance_m(b, DVec2::from(p)) < self.furniture_clearance_m);
                if near {
                    dropped += 1;
                } else {
                    kept.push(GridPoint {
                        grid,
                        operator: self.operator.clone(),
                        cell: [ix as u32, iy as u32],
                        point_m: p,
                    });
                }
            }
        }
        (kept, dropped)
    }
}

/// Distance from `p` to a box's footprint, m; 0 inside it.
fn footprint_distance_m(b: &ObstacleBox, p: DVec2) -> f64 {
    let d = p - b.centre_m.truncate();
    let local = DVec2::from_angle(-b.yaw_rad).rotate(d);
    let q = local.abs() - b.half_extents_m.truncate();
    q.max(DVec2::ZERO).length()
}
