use std::panic::AssertUnwindSafe;
use std::sync::Arc;

use quakesway_sim::runner::{NullSink, OperatorSummary, Summary};
use quakesway_sim::scenario::ResolvedScenario;
use quakesway_sim::study::CasePlan;

use super::CaseResult;
use crate::cli::scenario_run::simulate;

/// Runs case `id` of `plan` on this thread through the same path as
/// `quakesway run`, and never fails: a case that cannot be resolved, whose
/// numbers diverge, or that panics is a failed result with the reason, and
/// the study goes on.
///
/// An error only for an id past the end of the study.
pub fn run_case(plan: &CasePlan, id: u64) -> anyhow::Result<CaseResult> {
    let Some((case, scenario, mut operators)) = plan.scenario(id) else {
        anyhow::bail!("case {id} is past the end of the study ({} cases)", plan.len());
    };
    let outcome = std::panic::catch_unwind(AssertUnwindSafe(|| -> Result<(Summary, Vec<f64>), String> {
        let resolved = ResolvedScenario::resolve(scenario, &plan.base_path).map_err(|e| e.to_string())?;
        let headings = resolved.operators.iter().map(|o| o.heading_rad.to_degrees()).collect();
        let summary = simulate(Arc::new(resolved), &mut NullSink, None, |_| true).map_err(|e| format!("{e:#}"))?;
        diverged(&summary.operators).map_or(Ok(()), Err)?;
        Ok((summary, headings))
    }));
    let outcome = outcome.unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
            .unwrap_or_default();
        Err(format!("the simulation panicked: {what}"))
    });
    Ok(match outcome {
        Ok((summary, headings)) => {
            for (op, heading) in operators.iter_mut().zip(headings) {
                op.heading_deg = Some(heading);
            }
            CaseResult {
                case,
                operators,
                failure: None,
                ground_motion: Some(summary.ground_motion),
                summaries: summary.operators,
            }
        }
        Err(reason) => CaseResult {
            case,
            operators,
            failure: Some(reason),
            ground_motion: None,
            summaries: Vec::new(),
        },
    })
}

/// A diverged integration shows as non-finite peaks (MODEL.md §6 promises
/// finite, reproducible numbers); names the first.
fn diverged(summaries: &[OperatorSummary]) -> Option<String> {
    for s in summaries {
        let mut values = vec![("peak head displacement".to_owned(), s.peak_head_displacement_m)];
        for (what, peaks) in [("contact", &s.peak_contact_force_n), ("floor", &s.peak_floor_impact_n)] {
            for (particle, p) in ["head", "hip", "foot"].iter().zip(peaks.all()) {
                values.push((format!("peak {particle} {what} force"), p.magnitude));
            }
        }
        if let Some((what, v)) = values.into_iter().find(|(_, v)| !v.is_finite()) {
            return Some(format!("diverged: {}'s {what} is {v}", s.name));
        }
    }
    None
}
