use std::path::PathBuf;

use anyhow::Context as _;
use serde::Serialize;

use quakesway_sim::scenario::ResolvedScenario;
use quakesway_sim::study::CasePlan;

use super::{
    CaseResult, CaseRow, FragilityReport, ResultDir, RiskGrid, RiskMap, case_table, fragility_png, risk_map_png,
    write_parquet,
};
use crate::cli::InvalidInput;
use crate::output::write_atomically;

/// Arguments of `quakesway study collect`.
#[derive(Debug, clap::Args)]
pub struct CollectArgs {
    /// The study's output directory (the --out of `study run`).
    pub dir: PathBuf,
}

/// `collect.json`: which cases are there, which failed and which are missing.
#[derive(Debug, Serialize)]
struct CollectReport {
    cases: u64,
    finished: u64,
    failed: Vec<FailedCase>,
    missing: Vec<u64>,
}

#[derive(Debug, Serialize)]
struct FailedCase {
    id: u64,
    reason: String,
}

/// `quakesway study collect`: merges what every shard wrote into
/// `cases.parquet`, fits `fragility.json` (plotted as `fragility.png`), maps
/// `risk-map.json` (drawn over the room as `risk-map.png`), and reports
/// failed and missing cases.
pub fn run(args: &CollectArgs) -> anyhow::Result<()> {
    let dir = ResultDir::new(&args.dir);
    let manifest = dir.read_manifest()?;
    // The study itself, for the room under the risk map and the grids'
    // spacing: read before anything is written, so a study that moved is
    // said at once.
    let plan = CasePlan::new(&manifest.study_file).with_context(|| {
        format!(
            "cannot read the study {} that {} names",
            manifest.study_file.display(),
            dir.root().join("study.json").display()
        )
    })?;
    let room = ResolvedScenario::resolve(plan.base.clone(), &plan.base_path)?.layout;
    let found = dir.read_cases(manifest.cases)?;
    let missing: Vec<u64> = (0..manifest.cases).filter(|id| found[*id as usize].is_none()).collect();
    let results: Vec<CaseResult> = found.into_iter().flatten().collect();
    let failed: Vec<FailedCase> = results
        .iter()
        .filter_map(|r| {
            r.failure.as_ref().map(|reason| FailedCase {
                id: r.case.id,
                reason: reason.clone(),
            })
        })
        .collect();
    let finished = results.len() as u64 - failed.len() as u64;

    let rows = CaseRow::all(&results);
    let batch = case_table(&rows, manifest.measure)?;
    let parquet = dir.root().join("cases.parquet");
    write_parquet(&parquet, &batch)?;
    let report = CollectReport {
        cases: manifest.cases,
        finished,
        failed,
        missing,
    };
    write_atomically(
        &dir.root().join("collect.json"),
        serde_json::to_string_pretty(&report)?.as_bytes(),
    )?;
    println!(
        "{} cases: {} finished, {} failed, {} missing; {} rows in {}",
        report.cases,
        report.finished,
        report.failed.len(),
        report.missing.len(),
        batch.num_rows(),
        parquet.display()
    );
    for f in report.failed.iter().take(20) {
        println!("  case {} failed: {}", f.id, f.reason);
    }
    if report.failed.len() > 20 {
        println!(
            "  and {} more failed cases (all in collect.json)",
            report.failed.len() - 20
        );
    }
    if !report.missing.is_empty() {
        println!("  missing cases: {}", ranges(&report.missing));
    }

    if finished == 0 {
        return Err(InvalidInput(format!(
            "no finished case in {} to fit fragility curves to ({} failed, {} missing); fragility.json not written",
            dir.root().display(),
            report.failed.len(),
            report.missing.len()
        ))
        .into());
    }
    let fragility = FragilityReport::fit(&manifest.name, manifest.measure, &rows, finished);
    let path = dir.root().join("fragility.json");
    write_atomically(&path, serde_json::to_string_pretty(&fragility)?.as_bytes())
        .with_context(|| format!("cannot write {}", path.display()))?;
    let plot = dir.root().join("fragility.png");
    write_atomically(&plot, &fragility_png(&fragility)?)?;
    let grids = plan
        .study
        .variations
        .positions
        .iter()
        .map(|g| RiskGrid {
            operator: g.operator.clone(),
            spacing_m: g.spacing_m,
        })
        .collect();
    let risk_map = RiskMap::of(manifest.measure, grids, &rows);
    if !risk_map.cells.is_empty() {
        let path = dir.root().join("risk-map.json");
        write_atomically(&path, serde_json::to_string_pretty(&risk_map)?.as_bytes())?;
        let png = dir.root().join("risk-map.png");
        write_atomically(&png, &risk_map_png(&risk_map, &room)?)?;
        println!(
            "risk map of {} cells in {} and {}",
            risk_map.cells.len(),
            path.display(),
            png.display()
        );
    }
    let fitted = fragility.curves.iter().filter(|c| c.fit.is_some()).count();
    println!(
        "{fitted} of {} fragility curves fitted in {}, plotted in {}",
        fragility.curves.len(),
        path.display(),
        plot.display()
    );
    for c in fragility.curves.iter().filter(|c| c.group != "cell") {
        match (&c.fit, &c.problem) {
            (Some(f), _) => println!(
                "  {} {}: median {:.3} {}, β {:.3}",
                c.name,
                c.outcome,
                f.median,
                manifest.measure.name(),
                f.beta
            ),
            (None, Some(p)) => println!("  {} {}: no curve: {p}", c.name, c.outcome),
            (None, None) => {}
        }
    }
    Ok(())
}

/// `0-4, 7, 9-12`.
fn ranges(ids: &[u64]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < ids.len() {
        let start = ids[i];
        let mut end = start;
        while i + 1 < ids.len() && ids[i + 1] == end + 1 {
            i += 1;
            end = ids[i];
        }
        parts.push(if start == end {
            start.to_string()
        } else {
            format!("{start}-{end}")
        });
        i += 1;
        if parts.len() == 50 {
            parts.push("…".to_owned());
            break;
        }
    }
    parts.join(", ")
}
