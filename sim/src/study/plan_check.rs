use std::path::{Path, PathBuf};

use rayon::prelude::*;

use super::{CasePlan, MotionCase, Study, StudyError, StudyMotion};
use crate::scenario::{
    GroundMotionSource, GroundMotionSpec, Issues, ResolvedScenario, Scaling, Scenario, check_scenario,
};

/// More cases than this is surely a mistake in the study (a spacing in cm).
const MAX_CASES: u64 = 100_000_000;
/// Problems reported from the per-configuration checks before the rest are counted only.
const MAX_CONFIGURATION_ERRORS: usize = 10;

impl CasePlan {
    /// Reads a study file and checks everything it names before any case
    /// runs: the base scenario, every record file at every level, regions,
    /// distributions, and every operator configuration the variations make
    /// (placements, routes, bodies). Errors name the study file and the field.
    pub fn new(study_path: &Path) -> Result<Self, StudyError> {
        let study_path = std::path::absolute(study_path).unwrap_or_else(|_| study_path.to_owned());
        let study = Study::from_path(&study_path)?;
        let dir = study_path.parent().map(Path::to_owned).unwrap_or_default();
        let mut issues = Issues::default();
        let invalid = |issues: Issues| StudyError::Invalid {
            path: study_path.clone(),
            issues: issues.errors,
        };

        // The base scenario, resolved on a still floor: its room, operators and numerics.
        let base_path = dir.join(&study.scenario);
        let base = match Scenario::from_path(&base_path) {
            Ok(base) => base,
            Err(e) => {
                issues.error("scenario", e.to_string());
                return Err(invalid(issues));
            }
        };
        let mut still = base.clone();
        still.ground_motion = GroundMotionSpec {
            source: GroundMotionSource::Still,
            scale: Scaling::None,
            axis_rotation_deg: 0.0,
            window_secs: None,
        };
        still.duration_secs = Some(1.0);
        let resolved = match ResolvedScenario::resolve(still, &base_path) {
            Ok(r) => r,
            Err(e) => {
                issues.error("scenario", e.to_string());
                return Err(invalid(issues));
            }
        };

        let motions = expand_motions(&study, &dir, &mut issues);
        study.levels.check("levels", &mut issues);
        if let Some(d) = study.duration_secs {
            issues.positive("duration_secs", d);
        }
        for (i, r) in study.axis_rotations_deg.iter().enumerate() {
            issues.finite(&format!("axis_rotations_deg[{i}]"), *r);
        }
        let variations = super::plan_variations::check(&study, &resolved, &mut issues);
        if !issues.is_ok() {
            return Err(invalid(issues));
        }
        let motion_durations_secs = check_records(&study, &motions, &mut issues);
        if !issues.is_ok() {
            return Err(invalid(issues));
        }

        let rotations_deg = if study.axis_rotations_deg.is_empty() {
            vec![base.ground_motion.axis_rotation_deg]
        } else {
            study.axis_rotations_deg.clone()
        };
        let name = if study.name.is_empty() {
            study_path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        } else {
            study.name.clone()
        };
        let plan = CasePlan {
            study_path: study_path.clone(),
            levels: study.levels.values().to_vec(),
            study,
            name,
            base_path,
            base,
            motions,
            motion_durations_secs,
            rotations_deg,
            positions: variations.positions,
            dropped_points: variations.dropped_points,
            headings: variations.headings,
            gaits: variations.gaits,
            varied: variations.varied,
            base_headings_deg: resolved.operators.iter().map(|o| o.heading_rad.to_degrees()).collect(),
        };
        let count = plan
            .dimensions()
            .iter()
            .try_fold(1u64, |n, d| n.checked_mul(*d))
            .unwrap_or(u64::MAX);
        if count > MAX_CASES {
            issues.error(
                "variations",
                format!("{count} cases is more than {MAX_CASES}; is a spacing in cm?"),
            );
            return Err(invalid(issues));
        }
        check_configurations(&plan, &resolved, &mut issues);
        if !issues.is_ok() {
            return Err(invalid(issues));
        }
        Ok(plan)
    }
}

/// Expands directories and seeds into records, checking that every file is there.
fn expand_motions(study: &Study, dir: &Path, issues: &mut Issues) -> Vec<MotionCase> {
    let mut out = Vec::new();
    if study.ground_motions.is_empty() {
        issues.error(
            "ground_motions",
            "name at least one record, directory or synthetic seed",
        );
    }
    let absolute = |f: &str| -> PathBuf { dir.join(f) };
    for (i, m) in study.ground_motions.iter().enumerate() {
        let field = format!("ground_motions[{i}]");
        match m {
            StudyMotion::Record {
                files,
                format,
                window_secs,
            } => {
                if files.is_empty() {
                    issues.error(format!("{field}.files"), "name at least one record file");
                }
                for (k, f) in files.iter().enumerate() {
                    if !absolute(f).is_file() {
                        issues.error(
                            format!("{field}.files[{k}]"),
                            format!("no file {}", absolute(f).display()),
                        );
                    }
                }
                out.push(MotionCase {
                    label: files.first().cloned().unwrap_or_default(),
                    source: GroundMotionSource::Record {
                        files: files
                            .iter()
                            .map(|f| absolute(f).to_string_lossy().into_owned())
                            .collect(),
                        format: *format,
                    },
                    window_secs: *window_secs,
                    field: field.clone(),
                });
            }
            StudyMotion::Directory {
                path,
                format,
                window_secs,
            } => {
                let records = match subdirectories(&absolute(path)) {
                    Ok(r) => r,
                    Err(e) => {
                        issues.error(
                            format!("{field}.path"),
                            format!("cannot list {}: {e}", absolute(path).display()),
                        );
                        continue;
                    }
                };
                if records.is_empty() {
                    issues.error(
                        format!("{field}.path"),
                        format!("{} has no record subdirectories", absolute(path).display()),
                    );
                }
                for (name, files) in records {
                    if files.is_empty() {
                        issues.error(format!("{field}.path"), format!("{path}/{name} holds no files"));
                    }
                    out.push(MotionCase {
                        label: format!("{}/{name}", path.trim_end_matches('/')),
                        source: GroundMotionSource::Record {
                            files: files.iter().map(|f| f.to_string_lossy().into_owned()).collect(),
                            format: *format,
                        },
                        window_secs: *window_secs,
                        field: field.clone(),
                    });
                }
            }
            StudyMotion::Synthetic {
                preset,
                seeds,
                window_secs,
            } => {
                if seeds.is_empty() {
                    issues.error(format!("{field}.seeds"), "name at least one seed");
                }
                for (k, seed) in seeds.iter().enumerate() {
                    if seeds[..k].contains(seed) {
                        issues.error(format!("{field}.seeds[{k}]"), format!("seed {seed} is listed twice"));
                    }
                    out.push(MotionCase {
                        label: format!("{} seed {seed}", preset.name()),
                        source: GroundMotionSource::Synthetic {
                            preset: *preset,
                            seed: *seed,
                        },
                        window_secs: *window_secs,
                        field: field.clone(),
                    });
                }
            }
        }
        let window = match m {
            StudyMotion::Record { window_secs, .. }
            | StudyMotion::Directory { window_secs, .. }
            | StudyMotion::Synthetic { window_secs, .. } => *window_secs,
        };
        if let Some([start, end]) = window {
            issues.non_negative(&format!("{field}.window_secs[0]"), start);
            if issues.finite(&format!("{field}.window_secs[1]"), end) && end <= start {
                issues.error(
                    format!("{field}.window_secs"),
                    format!("the end must be after the start, got [{start}, {end}]"),
                );
            }
        }
    }
    for (k, m) in out.iter().enumerate() {
        if out[..k].iter().any(|o| o.label == m.label) {
            issues.error(m.field.clone(), format!("the record {} is listed twice", m.label));
        }
    }
    out
}

/// A directory's subdirectories, in name order, each with its files in name order.
fn subdirectories(dir: &Path) -> std::io::Result<Vec<(String, Vec<PathBuf>)>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir)? {
        let entry = entry?;
        if !entry.file_type()?.is_dir() {
            continue;
        }
        let mut files = Vec::new();
        for f in std::fs::read_dir(entry.path())? {
            let f = f?;
            if f.file_type()?.is_file() && !f.file_name().to_string_lossy().starts_with('.') {
                files.push(f.path());
            }
        }
        files.sort();
        out.push((entry.file_name().to_string_lossy().into_owned(), files));
    }
    out.sort();
    Ok(out)
}

/// Loads every record at every level, the way a case will, and returns each
/// record's simulated time.
fn check_records(study: &Study, motions: &[MotionCase], issues: &mut Issues) -> Vec<f64> {
    let levels = study.levels.values();
    let jobs: Vec<(usize, f64)> = (0..motions.len())
        .flat_map(|m| levels.iter().map(move |l| (m, *l)))
        .collect();
    let results: Vec<(usize, f64, Result<f64, String>)> = jobs
        .par_iter()
        .map(|&(m, level)| {
            let motion = &motions[m];
            let spec = GroundMotionSpec {
                source: motion.source.clone(),
                scale: study.levels.scaling(level),
                axis_rotation_deg: 0.0,
                window_secs: None,
            };
            let loaded = spec
                .load_unwindowed(Path::new(""))
                .map_err(|e| e.to_string())
                .and_then(|g| {
                    let whole = g.duration_secs();
                    match motion.window_secs {
                        Some([start, _]) if start >= whole => Err(format!(
                            "the window starts at {start} s but the record lasts {whole:.2} s"
                        )),
                        Some([start, end]) => Ok((end - start).min(whole - start)),
                        None => Ok(whole),
                    }
                });
            (m, level, loaded)
        })
        .collect();
    let mut durations = vec![0.0; motions.len()];
    for (m, level, result) in results {
        match result {
            Ok(d) => durations[m] = study.duration_secs.unwrap_or(d),
            Err(e) => issues.error(
                motions[m].field.clone(),
                format!("{} at level {level}: {e}", motions[m].label),
            ),
        }
    }
    durations
}

/// Checks the scenario of every distinct operator configuration (position,
/// heading, gait and draw; records and levels do not change it) as a run
/// would, on the first record and level.
fn check_configurations(plan: &CasePlan, resolved: &ResolvedScenario, issues: &mut Issues) {
    let [_, _, _, np, nh, ng, nd] = plan.dimensions();
    let configurations = np * nh * ng * nd;
    let found: Vec<String> = (0..configurations)
        .into_par_iter()
        .filter_map(|id| {
            let (case, scenario, _) = plan.scenario(id)?;
            let mut local = Issues::default();
            check_scenario(&scenario, &resolved.layout, &resolved.obstacles, &mut local);
            let first = local.errors.first()?;
            Some(format!("{}: {}: {}", describe(&case), first.field, first.message))
        })
        .collect();
    for message in found.iter().take(MAX_CONFIGURATION_ERRORS) {
        issues.error("variations", message.clone());
    }
    if found.len() > MAX_CONFIGURATION_ERRORS {
        issues.error(
            "variations",
            format!(
                "and {} more configurations fail",
                found.len() - MAX_CONFIGURATION_ERRORS
            ),
        );
    }
}

/// The variations of a case, for messages.
pub(super) fn describe(case: &super::StudyCase) -> String {
    let mut parts = vec![format!("case {}", case.id)];
    if let Some(p) = &case.position {
        parts.push(format!(
            "{} at ({}, {}) of positions[{}]",
            p.operator, p.point_m[0], p.point_m[1], p.grid
        ));
    }
    if let Some(h) = case.heading {
        parts.push(h.label());
    }
    if let Some(g) = case.gait {
        parts.push(g.name().to_owned());
    }
    parts.push(format!("draw {}", case.draw));
    parts.join(", ")
}
