use std::path::{Path, PathBuf};

use quakesway_sim::scenario::bench_workloads::{crowd, standing, standing_record};
use quakesway_sim::scenario::{ResolvedScenario, Scenario};

use super::Case;

/// One scenario to time: what it is, and how many operators it has.
pub(super) struct BenchCase {
    /// The name in the report.
    pub name: &'static str,
    /// Operators in it.
    pub operators: usize,
    /// The scenario, at the fixed step (`coarse_dt_secs: None`).
    pub scenario: Scenario,
    /// Where relative paths in it are resolved from.
    pub path: PathBuf,
}

impl BenchCase {
    /// The cases of `case`, one per operator count where it has counts.
    pub(super) fn all(case: Case, operator_counts: &[usize], secs: f64) -> anyhow::Result<Vec<Self>> {
        let steps = (secs / Scenario::DEFAULT_DT_SECS).round().max(1.0) as u64;
        let bench = || PathBuf::from("bench.ron");
        Ok(match case {
            Case::Standing | Case::Crowd => operator_counts
                .iter()
                .map(|&n| Self {
                    name: if case == Case::Crowd { "crowd" } else { "standing" },
                    operators: n,
                    scenario: if case == Case::Crowd {
                        crowd(n, steps)
                    } else {
                        standing(n, steps)
                    },
                    path: bench(),
                })
                .collect(),
            Case::CaseB => {
                let path = shipped("scenarios/case-b.ron");
                let mut scenario = Scenario::from_path(&path)
                    .map_err(|e| anyhow::anyhow!("the case-b benchmark needs {}: {e}", path.display()))?;
                scenario.coarse_dt_secs = None;
                vec![Self {
                    name: "case-b",
                    operators: scenario.operators.len(),
                    scenario,
                    path,
                }]
            }
            Case::StandingRecord => vec![Self {
                name: "standing-record",
                operators: 1,
                scenario: standing_record(),
                path: bench(),
            }],
            Case::All => {
                let mut all = Vec::new();
                for one in [Case::Standing, Case::Crowd, Case::CaseB, Case::StandingRecord] {
                    all.extend(Self::all(one, operator_counts, secs)?);
                }
                all
            }
        })
    }

    /// The scenario resolved, with step control at `coarse_dt_secs` (or the
    /// fixed step for `None`).
    pub(super) fn resolve(&self, coarse_dt_secs: Option<f64>) -> anyhow::Result<ResolvedScenario> {
        let mut scenario = self.scenario.clone();
        scenario.coarse_dt_secs = coarse_dt_secs;
        Ok(ResolvedScenario::resolve(scenario, &self.path)?)
    }
}

/// A shipped file: in the current folder, or else in the source tree.
fn shipped(name: &str) -> PathBuf {
    let here = PathBuf::from(name);
    if here.exists() {
        return here;
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(name)
}
