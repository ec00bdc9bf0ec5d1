use std::collections::BTreeMap;

use quakesway_sim::injury::Severity;
use quakesway_sim::runner::OperatorSummary;
use quakesway_sim::study::{LevelCount, LevelMeasure, LognormalFragility, fit_lognormal};
use serde::{Deserialize, Serialize};

use super::CaseRow;

/// `fragility.json`: lognormal fragility curves in the study's level
/// measure, fitted by maximum likelihood (Baker 2015), for each outcome,
/// over all operators, per operator and per position-grid cell.
#[derive(Debug, Serialize, Deserialize)]
pub struct FragilityReport {
    /// The study's name.
    pub study: String,
    /// What the levels measure: the curves' x axis.
    pub measure: LevelMeasure,
    /// Finished cases the curves are fitted to.
    pub finished_cases: u64,
    /// Every curve, fitted or not.
    pub curves: Vec<FragilityCurve>,
}

/// One curve: the outcome counts per level and the fit, or why there is none.
#[derive(Debug, Serialize, Deserialize)]
pub struct FragilityCurve {
    /// `overall`, `operator` or `cell`.
    pub group: String,
    /// Which operator or cell; `all operators` overall.
    pub name: String,
    /// `fell`, `minor_or_worse` or `serious`.
    pub outcome: String,
    /// For a cell: the grid index, the cell and its start point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cell: Option<CellKey>,
    /// Per level: operators that ran and those with the outcome.
    pub counts: Vec<LevelCount>,
    /// The fitted curve.
    pub fit: Option<LognormalFragility>,
    /// Why no curve was fitted.
    pub problem: Option<String>,
}

/// A position-grid cell.
#[derive(Clone, Debug, PartialEq, PartialOrd, Serialize, Deserialize)]
pub struct CellKey {
    /// `variations.positions[grid]`.
    pub grid: usize,
    /// `[ix, iy]`.
    pub cell: [u32; 2],
    /// The start point, m.
    pub point_m: [f64; 2],
}

/// An outcome: its name in the reports, and whether an operator had it.
pub type Outcome = (&'static str, fn(&OperatorSummary) -> bool);

fn fell(s: &OperatorSummary) -> bool {
    s.fell
}
fn minor_or_worse(s: &OperatorSummary) -> bool {
    s.injury.severity >= Severity::Minor
}
fn serious(s: &OperatorSummary) -> bool {
    s.injury.severity >= Severity::Serious
}

/// The outcomes: falling, and each severity of MODEL.md §8 or worse.
pub const OUTCOMES: [Outcome; 3] = [("fell", fell), ("minor_or_worse", minor_or_worse), ("serious", serious)];

/// The curves of one group of rows, one per outcome.
fn group_curves(group: &str, name: &str, cell: Option<&CellKey>, members: &[&CaseRow]) -> Vec<FragilityCurve> {
    let mut curves = Vec::new();
    for (outcome, happened) in OUTCOMES {
        let mut per_level: BTreeMap<u64, LevelCount> = BTreeMap::new();
        for r in members {
            let Some(s) = r.summary() else {
                continue;
            };
            let level = r.result.case.level;
            let count = per_level.entry(level.to_bits()).or_insert(LevelCount {
                level,
                trials: 0,
                events: 0,
            });
            count.trials += 1;
            count.events += u64::from(happened(s));
        }
        let mut counts: Vec<LevelCount> = per_level.into_values().collect();
        counts.sort_by(|a, b| a.level.total_cmp(&b.level));
        let (fit, problem) = match fit_lognormal(&counts) {
            Ok(fit) => (Some(fit), None),
            Err(e) => (None, Some(e.to_string())),
        };
        curves.push(FragilityCurve {
            group: group.to_owned(),
            name: name.to_owned(),
            outcome: outcome.to_owned(),
            cell: cell.cloned(),
            counts,
            fit,
            problem,
        });
    }
    curves
}

impl FragilityReport {
    /// Fits every curve to the rows of finished cases.
    pub fn fit(study: &str, measure: LevelMeasure, rows: &[CaseRow], finished_cases: u64) -> Self {
        let finished: Vec<&CaseRow> = rows.iter().filter(|r| r.summary().is_some()).collect();
        let mut curves = Vec::new();
        curves.extend(group_curves("overall", "all operators", None, &finished));
        let mut operators: Vec<&str> = Vec::new();
        for r in &finished {
            let name = r.operator().name.as_str();
            if !operators.contains(&name) {
                operators.push(name);
            }
        }
        for name in operators {
            let members: Vec<&CaseRow> = finished.iter().copied().filter(|r| r.operator().name == name).collect();
            curves.extend(group_curves("operator", name, None, &members));
        }
        let mut cells: Vec<CellKey> = Vec::new();
        for r in &finished {
            if let (Some(p), true) = (&r.result.case.position, r.moved()) {
                let key = CellKey {
                    grid: p.grid,
                    cell: p.cell,
                    point_m: p.point_m,
                };
                if !cells.contains(&key) {
                    cells.push(key);
                }
            }
        }
        cells.sort_by(|a, b| (a.grid, a.cell[1], a.cell[0]).cmp(&(b.grid, b.cell[1], b.cell[0])));
        for key in cells {
            let members: Vec<&CaseRow> = finished
                .iter()
                .copied()
                .filter(|r| {
                    r.moved()
                        && r.result
                            .case
                            .position
                            .as_ref()
                            .is_some_and(|p| p.grid == key.grid && p.cell == key.cell)
                })
                .collect();
            let name = format!(
                "positions[{}] cell ({}, {}) at ({}, {})",
                key.grid, key.cell[0], key.cell[1], key.point_m[0], key.point_m[1]
            );
            curves.extend(group_curves("cell", &name, Some(&key), &members));
        }
        Self {
            study: study.to_owned(),
            measure,
            finished_cases,
            curves,
        }
    }
}
