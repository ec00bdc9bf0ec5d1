use std::path::Path;

use crate::cli::study::{RiskCell, RiskMap, RiskOutcome, StudyResults};

/// A study's results as the Studies tab shows them: what `study collect`
/// wrote, and which level and outcome the plan's risk map shows. Runtime
/// state only; nothing of it is saved with the scenario.
#[derive(Debug)]
pub struct StudyView {
    /// What was read from the folder.
    pub results: StudyResults,
    /// The level shown, an index into the risk map's levels.
    pub level: usize,
    /// The outcome shown.
    pub outcome: RiskOutcome,
    /// Whether the plan view overlays the risk map.
    pub overlay: bool,
}

impl StudyView {
    /// Opens a study's output folder; the risk map is overlaid, at the
    /// level where its cells' P(fall) differ most (where it says most about
    /// the room), the lowest such level on a tie.
    pub fn open(dir: &Path) -> anyhow::Result<Self> {
        let results = StudyResults::open(dir)?;
        let level = results.risk_map.as_ref().map_or(0, most_telling_level);
        Ok(Self {
            results,
            level,
            outcome: RiskOutcome::Fall,
            overlay: true,
        })
    }

    /// The risk map, when the study has one.
    pub fn risk_map(&self) -> Option<&RiskMap> {
        self.results.risk_map.as_ref()
    }

    /// The level shown, when there is a risk map.
    pub fn level_value(&self) -> Option<f64> {
        self.risk_map().and_then(|m| m.levels.get(self.level).copied())
    }

    /// Every cell with the shown outcome's fraction at the shown level
    /// (`None` where the cell had no case at it).
    pub fn cells(&self) -> Vec<(&RiskCell, f64, Option<f64>)> {
        let Some(map) = self.risk_map() else {
            return Vec::new();
        };
        map.cells
            .iter()
            .map(|c| {
                let p = c
                    .by_level
                    .get(self.level)
                    .filter(|at| at.cases > 0)
                    .map(|at| self.outcome.of(at));
                (c, map.cell_side_m(c), p)
            })
            .collect()
    }
}

/// The level whose cells' P(fall) have the largest variance.
fn most_telling_level(map: &RiskMap) -> usize {
    let variance = |l: usize| {
        let ps: Vec<f64> = map
            .cells
            .iter()
            .filter_map(|c| c.by_level.get(l).filter(|at| at.cases > 0).map(|at| at.p_fall))
            .collect();
        let n = ps.len().max(1) as f64;
        let mean = ps.iter().sum::<f64>() / n;
        ps.iter().map(|p| (p - mean).powi(2)).sum::<f64>() / n
    };
    (0..map.levels.len()).fold(0, |best, l| if variance(l) > variance(best) { l } else { best })
}
