use std::collections::BTreeMap;

use quakesway_sim::study::LevelMeasure;
use serde::{Deserialize, Serialize};

use super::CaseRow;
use super::fragility_report::OUTCOMES;

/// `risk-map.json`: for the operators a study places on position grids, the
/// fraction who fell and the fractions hurt at each severity (MODEL.md §8),
/// per grid cell and level: where in the room it is dangerous to stand.
#[derive(Debug, Serialize, Deserialize)]
pub struct RiskMap {
    /// What the levels measure.
    pub measure: LevelMeasure,
    /// The levels, ascending.
    pub levels: Vec<f64>,
    /// The study's position grids, `variations.positions` in order.
    #[serde(default)]
    pub grids: Vec<RiskGrid>,
    /// Every cell with finished cases, by grid, then row, then column.
    pub cells: Vec<RiskCell>,
}

/// A position grid: who it places, and how far apart its points are (each
/// cell is the square of that side around its point).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RiskGrid {
    /// The operator placed.
    pub operator: String,
    /// The spacing of the points, m.
    pub spacing_m: f64,
}

/// One cell of a position grid.
#[derive(Debug, Serialize, Deserialize)]
pub struct RiskCell {
    /// `variations.positions[grid]`.
    pub grid: usize,
    /// The operator placed there.
    pub operator: String,
    /// `[ix, iy]`.
    pub cell: [u32; 2],
    /// The start point, m.
    pub point_m: [f64; 2],
    /// Per level, in [`RiskMap::levels`] order.
    pub by_level: Vec<RiskAtLevel>,
}

/// Outcomes in one cell at one level.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct RiskAtLevel {
    /// Finished cases.
    pub cases: u64,
    /// Fraction that fell.
    pub p_fall: f64,
    /// Fraction hurt at least `minor`.
    pub p_minor_or_worse: f64,
    /// Fraction hurt `serious`.
    pub p_serious: f64,
}

impl RiskMap {
    /// The side of a cell's square, m: its grid's spacing.
    pub fn cell_side_m(&self, cell: &RiskCell) -> f64 {
        self.grids.get(cell.grid).map_or(1.0, |g| g.spacing_m)
    }

    /// The map of the rows of finished cases.
    pub fn of(measure: LevelMeasure, grids: Vec<RiskGrid>, rows: &[CaseRow]) -> Self {
        let mut levels: Vec<f64> = rows.iter().map(|r| r.result.case.level).collect();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        // (grid, iy, ix) → (operator, point, per level [cases, then each of
        // OUTCOMES in order: fell, minor or worse, serious]).
        type Tally = (String, [f64; 2], Vec<[u64; 4]>);
        let mut cells: BTreeMap<(usize, u32, u32), Tally> = BTreeMap::new();
        for r in rows {
            let (Some(s), Some(p), true) = (r.summary(), r.result.case.position.as_ref(), r.moved()) else {
                continue;
            };
            let Some(l) = levels.iter().position(|x| *x == r.result.case.level) else {
                continue;
            };
            let entry = cells
                .entry((p.grid, p.cell[1], p.cell[0]))
                .or_insert_with(|| (p.operator.clone(), p.point_m, vec![[0; 4]; levels.len()]));
            let t = &mut entry.2[l];
            t[0] += 1;
            for (k, (_, happened)) in OUTCOMES.iter().enumerate() {
                t[k + 1] += u64::from(happened(s));
            }
        }
        let cells = cells
            .into_iter()
            .map(|((grid, iy, ix), (operator, point_m, tallies))| RiskCell {
                grid,
                operator,
                cell: [ix, iy],
                point_m,
                by_level: tallies
                    .iter()
                    .map(|t| {
                        let n = t[0].max(1) as f64;
                        RiskAtLevel {
                            cases: t[0],
                            p_fall: t[1] as f64 / n,
                            p_minor_or_worse: t[2] as f64 / n,
                            p_serious: t[3] as f64 / n,
                        }
                    })
                    .collect(),
            })
            .collect();
        Self {
            measure,
            levels,
            grids,
            cells,
        }
    }
}
