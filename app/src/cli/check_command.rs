use std::path::{Path, PathBuf};

use quakesway_sim::scenario::{
    DocumentFormat, DocumentKind, Issues, Layout, ResolvedScenario, ScenarioError, parse_document, read_text,
    validate_layout,
};

use super::InvalidInput;

/// `quakesway check`: every file is checked; the command fails if any is invalid.
pub fn run(files: &[PathBuf]) -> anyhow::Result<()> {
    let mut failed = 0;
    for path in files {
        match check_file(path) {
            Ok(report) => println!("ok: {} ({report})", path.display()),
            Err(e) => {
                failed += 1;
                eprintln!("invalid: {e}");
            }
        }
    }
    if failed > 0 {
        return Err(InvalidInput(format!("{failed} of {} files are invalid", files.len())).into());
    }
    Ok(())
}

fn check_file(path: &Path) -> Result<String, ScenarioError> {
    let text = read_text(path)?;
    let format = DocumentFormat::of_path(path);
    match DocumentKind::detect(&text, format) {
        DocumentKind::Layout => {
            let layout: Layout = parse_document(&text, format, path)?;
            let mut issues = Issues::default();
            validate_layout(&layout, "", &mut issues);
            print_warnings(&issues.warnings, path);
            if !issues.is_ok() {
                return Err(ScenarioError::Invalid {
                    path: path.to_owned(),
                    issues: issues.errors,
                });
            }
            Ok(format!(
                "layout: {} walls, {} furniture, {} doors",
                layout.walls.len(),
                layout.furniture.len(),
                layout.doors.len()
            ))
        }
        DocumentKind::Scenario => {
            let resolved = ResolvedScenario::from_path(path)?;
            print_warnings(&resolved.warnings, path);
            let intensity = resolved.ground_motion.jma_intensity();
            Ok(format!(
                "scenario: {} operators, {:.2} s in steps of {} s, ground motion JMA {:.1} ({})",
                resolved.operators.len(),
                resolved.duration_secs,
                resolved.scenario.dt_secs,
                intensity.value,
                intensity.class.label()
            ))
        }
    }
}

fn print_warnings(warnings: &[quakesway_sim::scenario::Issue], path: &Path) {
    for w in warnings {
        eprintln!("warning: {w} in {}", path.display());
    }
}
