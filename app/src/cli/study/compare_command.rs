use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};
use quakesway_sim::study::{PairedCounts, ProbabilityChange, StudyCase, paired_change};
use rayon::prelude::*;
use serde::Serialize;

use super::fragility_report::OUTCOMES;
use super::{CaseResult, ResultDir, StudyManifest, measure_label};
use crate::output::write_atomically;

/// Arguments of `quakesway study compare`.
#[derive(Debug, clap::Args)]
pub struct CompareArgs {
    /// The output directory of the study on layout A.
    pub dir_a: PathBuf,
    /// The output directory of the same study on layout B.
    pub dir_b: PathBuf,
    /// Bootstrap resamples per interval.
    #[arg(long, default_value_t = 2000)]
    pub resamples: u32,
    /// Confidence of the intervals.
    #[arg(long, default_value_t = 0.95)]
    pub confidence: f64,
    /// Seed of the bootstrap draws: the same seed gives the same intervals.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Write the comparison as JSON to this file too.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// `--out`: the change of every probability per level, overall and per cell.
#[derive(Debug, Serialize)]
struct Comparison {
    a: PathBuf,
    b: PathBuf,
    measure: String,
    paired_cases: u64,
    only_in_a: u64,
    only_in_b: u64,
    resamples: u32,
    confidence: f64,
    seed: u64,
    changes: Vec<Change>,
}

#[derive(Debug, Serialize)]
struct Change {
    level: f64,
    outcome: &'static str,
    /// `None` over all operators; else the position-grid cell `[grid, ix, iy]`.
    cell: Option<[u32; 3]>,
    #[serde(flatten)]
    change: ProbabilityChange,
    safer: &'static str,
}

/// What makes two studies' cases the same case: everything but the id,
/// which shifts when another room drops other grid points. A record is
/// known by its own name, the last part of its label (`knet-aom003-2018`,
/// `tohoku_like seed 2011`), so two study files may spell its path apart.
fn case_key(c: &StudyCase) -> String {
    let record = c.motion.rsplit('/').next().unwrap_or(&c.motion);
    let position = c.position.as_ref().map(|p| (p.grid, p.cell, &p.operator));
    serde_json::to_string(&(
        record,
        c.level,
        c.axis_rotation_deg,
        position,
        c.heading,
        c.gait,
        c.draw,
    ))
    .unwrap_or_default()
}

fn read_all(dir: &Path) -> anyhow::Result<(StudyManifest, Vec<CaseResult>)> {
    let results = ResultDir::new(dir);
    let manifest = results.read_manifest()?;
    let cases = results.read_cases(manifest.cases)?;
    Ok((
        manifest,
        cases.into_iter().flatten().filter(|c| c.failure.is_none()).collect(),
    ))
}

/// `quakesway study compare`: the change in each probability from layout A
/// to layout B, per level, over all operators and per position cell, with
/// a paired bootstrap interval over the cases both finished.
pub fn run(args: &CompareArgs) -> anyhow::Result<()> {
    if !(args.confidence > 0.0 && args.confidence < 1.0) {
        bail!("--confidence {}: must be between 0 and 1", args.confidence);
    }
    if args.resamples < 100 {
        bail!("--resamples {}: at least 100 make an interval", args.resamples);
    }
    let (manifest_a, cases_a) = read_all(&args.dir_a)?;
    let (manifest_b, cases_b) = read_all(&args.dir_b)?;
    if manifest_a.measure != manifest_b.measure || manifest_a.levels != manifest_b.levels {
        bail!(
            "{} has levels {:?} in {}, {} has {:?} in {}: compare studies of the same levels",
            args.dir_a.display(),
            manifest_a.levels,
            manifest_a.measure.name(),
            args.dir_b.display(),
            manifest_b.levels,
            manifest_b.measure.name()
        );
    }
    let by_key: BTreeMap<String, &CaseResult> = cases_b.iter().map(|c| (case_key(&c.case), c)).collect();
    let pairs: Vec<(&CaseResult, &CaseResult)> = cases_a
        .iter()
        .filter_map(|a| by_key.get(&case_key(&a.case)).map(|b| (a, *b)))
        .collect();
    if pairs.is_empty() {
        bail!(
            "{} and {} share no finished case: are they the same study?",
            args.dir_a.display(),
            args.dir_b.display()
        );
    }
    let changes = changes_of(&pairs, args);
    let comparison = Comparison {
        a: args.dir_a.clone(),
        b: args.dir_b.clone(),
        measure: manifest_a.measure.name().to_owned(),
        paired_cases: pairs.len() as u64,
        only_in_a: (cases_a.len() - pairs.len()) as u64,
        only_in_b: (cases_b.len() - pairs.len()) as u64,
        resamples: args.resamples,
        confidence: args.confidence,
        seed: args.seed,
        changes,
    };
    report(&comparison, measure_label(manifest_a.measure));
    if let Some(out) = &args.out {
        write_atomically(out, serde_json::to_string_pretty(&comparison)?.as_bytes())
            .with_context(|| format!("cannot write {}", out.display()))?;
        println!("the comparison is in {}", out.display());
    }
    Ok(())
}

/// Every group's paired counts, then its change: each level and outcome
/// over all operators both layouts ran (by name), and per grid cell over
/// the operator placed there.
fn changes_of(pairs: &[(&CaseResult, &CaseResult)], args: &CompareArgs) -> Vec<Change> {
    type Group = (u64, usize, Option<[u32; 3]>);
    let mut groups: BTreeMap<Group, Vec<PairedCounts>> = BTreeMap::new();
    for (a, b) in pairs {
        for (o, (_, happened)) in OUTCOMES.iter().enumerate() {
            let mut whole = PairedCounts {
                operators: 0,
                events_a: 0,
                events_b: 0,
            };
            for (i, op) in a.operators.iter().enumerate() {
                let Some(j) = b.operators.iter().position(|x| x.name == op.name) else {
                    continue;
                };
                let (sa, sb) = (&a.summaries[i], &b.summaries[j]);
                let one = PairedCounts {
                    operators: 1,
                    events_a: u32::from(happened(sa)),
                    events_b: u32::from(happened(sb)),
                };
                whole.operators += 1;
                whole.events_a += one.events_a;
                whole.events_b += one.events_b;
                if let (Some(p), true) = (&a.case.position, op.cell.is_some()) {
                    let cell = [p.grid as u32, p.cell[0], p.cell[1]];
                    groups
                        .entry((a.case.level.to_bits(), o, Some(cell)))
                        .or_default()
                        .push(one);
                }
            }
            groups.entry((a.case.level.to_bits(), o, None)).or_default().push(whole);
        }
    }
    let mut changes: Vec<Change> = groups
        .into_par_iter()
        .filter_map(|((level, o, cell), counts)| {
            let change = paired_change(&counts, args.resamples, args.confidence, args.seed)?;
            Some(Change {
                level: f64::from_bits(level),
                outcome: OUTCOMES[o].0,
                cell,
                safer: change.safer(),
                change,
            })
        })
        .collect();
    changes.sort_by(|x, y| {
        (x.cell.is_some(), x.level, x.cell)
            .partial_cmp(&(y.cell.is_some(), y.level, y.cell))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    changes
}

fn report(c: &Comparison, measure: &str) {
    println!(
        "A: {}\nB: {}\n{} cases finished on both ({} only on A, {} only on B); {:.0} % intervals from {} paired bootstrap resamples",
        c.a.display(),
        c.b.display(),
        c.paired_cases,
        c.only_in_a,
        c.only_in_b,
        100.0 * c.confidence,
        c.resamples
    );
    println!(
        "{:>8}  {:<15} {:>7} {:>7} {:>8}  {:<20} safer",
        measure.split(',').next().unwrap_or(measure),
        "outcome",
        "P(A)",
        "P(B)",
        "change",
        "interval"
    );
    for ch in c.changes.iter().filter(|ch| ch.cell.is_none()) {
        let p = &ch.change;
        println!(
            "{:>8}  {:<15} {:>7.3} {:>7.3} {:>+8.3}  [{:>+7.3}, {:>+7.3}]    {}",
            ch.level, ch.outcome, p.p_a, p.p_b, p.change, p.ci_low, p.ci_high, ch.safer
        );
    }
    let cells: Vec<&Change> = c.changes.iter().filter(|ch| ch.cell.is_some()).collect();
    if !cells.is_empty() {
        let count = |who: &str| cells.iter().filter(|ch| ch.safer == who).count();
        println!(
            "per cell, level and outcome ({} in all): B safer in {}, A safer in {}, neither in {}",
            cells.len(),
            count("B"),
            count("A"),
            count("neither")
        );
    }
}
